// Runs the Khronos glTF validator (npm gltf-validator, installed by scripts/setup.sh
// into tests/tools) on each file named on the command line.
//   node validate_gltf.js FILE.gltf FILE.glb ...
// Prints one line per file: "FILE: errors E warnings W infos I", then each error.
// Exit status: 0 when no file has an error, 1 when one has, 2 when the validator or a
// file cannot be loaded at all.
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require(process.env.TOPMOD_GLTF_VALIDATOR ||
                      path.join(__dirname, '..', 'tools', 'node_modules', 'gltf-validator'));
} catch (e) {
  console.error('validate_gltf: cannot load gltf-validator (run scripts/setup.sh): ' + e.message);
  process.exit(2);
}

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 1000,
    // Buffers and images named by a relative uri live beside the file.
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) => {
        if (err) reject(err.toString()); else resolve(new Uint8Array(data));
      });
    }),
  });
  const n = report.issues;
  console.log(`${file}: errors ${n.numErrors} warnings ${n.numWarnings} infos ${n.numInfos}`);
  for (const m of n.messages) {
    if (m.severity === 0) console.log(`  error ${m.code} at ${m.pointer || '-'}: ${m.message}`);
    else if (m.severity === 1) console.log(`  warning ${m.code} at ${m.pointer || '-'}: ${m.message}`);
  }
  return n.numErrors;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: node validate_gltf.js FILE...');
    process.exit(2);
  }
  let errors = 0;
  for (const f of files) {
    try {
      errors += await validate(f);
    } catch (e) {
      console.error(`${f}: cannot validate: ${e}`);
      process.exit(2);
    }
  }
  process.exit(errors > 0 ? 1 : 0);
})();
