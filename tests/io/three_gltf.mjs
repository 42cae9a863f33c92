// Loads our glTF export with three.js's GLTFLoader under Node, plays its animation with an
// AnimationMixer to time T and prints what three shows, one fact a line, for io_three_gltf_test
// to compare with forward kinematics:
//   nodes N | meshes N | tracks N | duration D | world NODE x y z   (each node's origin at T)
// usage: node three_gltf.mjs THREE_PACKAGE_DIR FILE.gltf T
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [threeDir, gltfPath, time] = process.argv.slice(2);
const THREE = await import(pathToFileURL(`${threeDir}/build/three.module.js`).href);
const { GLTFLoader } =
    await import(pathToFileURL(`${threeDir}/examples/jsm/loaders/GLTFLoader.js`).href);

// The .bin is handed over as a data: URL (Node's fetch reads those, not files); FileLoader
// reports progress with the browser's ProgressEvent, which Node lacks.
globalThis.ProgressEvent ??= class extends Event {
  constructor(type, init) { super(type); Object.assign(this, init); }
};
const manager = new THREE.LoadingManager();
manager.setURLModifier((url) => {
  const bytes = readFileSync(path.join(path.dirname(gltfPath), path.basename(url)));
  return `data:application/octet-stream;base64,${bytes.toString('base64')}`;
});
const gltf = await new Promise((resolve, reject) =>
  new GLTFLoader(manager).parse(readFileSync(gltfPath, 'utf8'), '', resolve, reject));

// A node of one single-primitive mesh is a Mesh object of its own in three.
const nodes = [];
gltf.scene.traverse((o) => { if (o !== gltf.scene) nodes.push(o); });
const meshes = nodes.filter((o) => o.isMesh).length;
const lines = [];
const clip = gltf.animations[0];
lines.push(`nodes ${nodes.length}`, `meshes ${meshes}`, `tracks ${clip ? clip.tracks.length : 0}`,
           `duration ${clip ? clip.duration : 0}`);
if (clip) {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  mixer.clipAction(clip).play();
  mixer.setTime(Number(time));
}
gltf.scene.updateMatrixWorld(true);
const p = new THREE.Vector3();
for (const o of nodes) {
  o.getWorldPosition(p);
  lines.push(`world ${o.userData.name ?? o.name} ${p.x} ${p.y} ${p.z}`);
}
console.log(lines.join('\n'));
