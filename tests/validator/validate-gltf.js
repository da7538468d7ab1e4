// Runs the Khronos glTF validator on each file named on the command line and fails
// (exit 1) on any error or warning. Infos and hints are printed but do not fail.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    // Resources are embedded in every file orchidc writes; anything external is a failure.
    externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
  });
  const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
  for (const m of messages) {
    const severity = ['error', 'warning', 'info', 'hint'][m.severity] || 'issue';
    console.log(`${file}: ${severity}: ${m.code} ${m.pointer || ''} ${m.message}`);
  }
  const ok = numErrors === 0 && numWarnings === 0;
  console.log(`${file}: ${ok ? 'valid' : 'INVALID'} (${numErrors} errors, ${numWarnings} warnings, ` +
              `${numInfos} infos, ${numHints} hints)`);
  return ok;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: validate-gltf.js FILE.gltf|FILE.glb...');
    process.exit(64);
  }
  let ok = true;
  for (const f of files) {
    try {
      ok = (await validate(f)) && ok;
    } catch (e) {
      console.log(`${f}: INVALID (${e.message || e})`);
      ok = false;
    }
  }
  process.exit(ok ? 0 : 1);
})();
