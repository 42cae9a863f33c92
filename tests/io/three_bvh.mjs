// Loads a BVH file with three.js's BVHLoader under Node and prints what three read, one fact a
// line, for io_three_test to compare with our own reading:
//   bones N | joints N | frames N | q JOINT FRAME x y z w | p JOINT FRAME x y z
// usage: node three_bvh.mjs THREE_PACKAGE_DIR FILE.bvh
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

const [threeDir, bvhPath] = process.argv.slice(2);
const url = pathToFileURL(`${threeDir}/examples/jsm/loaders/BVHLoader.js`).href;
const { BVHLoader } = await import(url);
const result = new BVHLoader().parse(readFileSync(bvhPath, 'utf8'));
const bones = result.skeleton.bones;
const lines = [`bones ${bones.length}`,
               `joints ${bones.filter((b) => b.name !== 'ENDSITE').length}`];
const quats = result.clip.tracks.filter((t) => t.name.endsWith('.quaternion'));
lines.push(`frames ${quats[0].times.length}`);
for (const t of result.clip.tracks) {
  const [name, what] = t.name.split('.');
  const n = what === 'quaternion' ? 4 : 3;
  if (what === 'position' && name !== bones[0].name) continue;  // only the root moves
  for (let f = 0; f < t.times.length; f++) {
    const v = Array.from(t.values.slice(n * f, n * f + n));
    lines.push(`${what === 'quaternion' ? 'q' : 'p'} ${name} ${f} ${v.join(' ')}`);
  }
}
console.log(lines.join('\n'));
