// The Khronos glTF validator on a file kouxing exported: exit 1 on any error, or on a warning
// that is not explained below (kouxing's files have none; a new one must be understood first).
//   node validate.mjs FILE.glb|FILE.gltf
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

// Warning codes kouxing's exports may carry, each with why it is harmless.
const explained = {
  // --armature rpm: TalkingHead looks for an avatar's meshes under its `Armature` node, so the
  // skinned head is a child of it; kouxing gives that node no transform, so the parent transform
  // the warning says would be ignored is the identity.
  NODE_SKINNED_MESH_NON_ROOT: 'the skinned head is under Armature, as TalkingHead wants, and Armature has no transform',
};

const file = process.argv[2];
const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
  uri: path.basename(file),
  maxIssues: 1000,
  externalResourceFunction: () => Promise.reject(new Error('kouxing exports name no external files')),
});
const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos, ${numHints} hints`);
let failed = numErrors > 0;
for (const m of messages) {
  const kind = ['error', 'warning', 'info', 'hint'][m.severity];
  const why = explained[m.code];
  console.log(`  ${kind} ${m.code} at ${m.pointer}: ${m.message}${why ? ` (explained: ${why})` : ''}`);
  if (m.severity === 1 && !why) failed = true;
}
const info = report.info;
console.log(`  ${info.drawCallCount} primitives, ${info.totalVertexCount} vertices, ${info.animationCount} animation, morph targets: ${info.hasMorphTargets}`);
process.exit(failed ? 1 : 0);
