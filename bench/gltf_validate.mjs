// Validates .glb files with the Khronos glTF validator (the npm package `gltf-validator`, installed by
// bench/gltf_check.sh into bench/node_modules) and prints one JSON report per file: the counts of errors,
// warnings, infos and hints, and every message. Exits 1 when a file has an error, 2 on bad usage.
//
//     node bench/gltf_validate.mjs runs/bunny/asset/model.glb

import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';

// Resolved beside this script, so it works from any working directory.
const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node bench/gltf_validate.mjs FILE.glb...');
  process.exit(2);
}
let failed = false;
for (const file of files) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, { uri: file, maxIssues: 1000 });
  const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
  console.log(JSON.stringify({
    file,
    validator: report.validatorVersion,
    errors: numErrors,
    warnings: numWarnings,
    infos: numInfos,
    hints: numHints,
    triangles: report.info?.totalTriangleCount,
    vertices: report.info?.totalVertexCount,
    extensionsUsed: report.info?.extensionsUsed ?? [],
    messages,
  }, null, 2));
  failed ||= numErrors > 0;
}
process.exit(failed ? 1 : 0);
