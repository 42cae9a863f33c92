// Runs the Khronos glTF validator (npm package `gltf-validator`) on a .gltf and the files it
// refers to, prints every message (severity code pointer: message) and a summary line, and
// exits 1 when there is any error or warning (infos and hints are printed, not counted).
// usage: node gltf_validate.mjs VALIDATOR_PACKAGE_DIR FILE.gltf
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const [validatorDir, gltfPath] = process.argv.slice(2);
if (!validatorDir || !gltfPath) {
  console.error('usage: node gltf_validate.mjs VALIDATOR_PACKAGE_DIR FILE.gltf');
  process.exit(2);
}
const validator = createRequire(import.meta.url)(path.resolve(validatorDir));
const severities = ['error', 'warning', 'info', 'hint'];

const bytes = await readFile(gltfPath);
const doc = JSON.parse(bytes.toString('utf8'));
const report = await validator.validateBytes(new Uint8Array(bytes), {
  uri: path.basename(gltfPath),
  format: 'gltf',
  maxIssues: 0,
  writeTimestamp: false,
  externalResourceFunction: async (uri) =>
    new Uint8Array(await readFile(path.resolve(path.dirname(gltfPath), decodeURIComponent(uri)))),
});
for (const m of report.issues.messages)
  console.log(`${severities[m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
const i = report.issues;
const channels = (doc.animations ?? []).reduce((n, a) => n + a.channels.length, 0);
console.log(`validator ${report.validatorVersion} errors ${i.numErrors} warnings ${i.numWarnings}` +
            ` infos ${i.numInfos} hints ${i.numHints} nodes ${(doc.nodes ?? []).length}` +
            ` meshes ${(doc.meshes ?? []).length} channels ${channels}` +
            ` triangles ${report.info?.totalTriangleCount}`);
process.exit(i.numErrors > 0 || i.numWarnings > 0 ? 1 : 0);
