#!/usr/bin/env node
// Validates a .glb/.gltf with the Khronos glTF validator; prints the issue summary as JSON and
// exits 1 when the validator reports any error.
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');
const file = process.argv[2];
if (!file) { console.error('usage: validate_gltf.js FILE'); process.exit(2); }
const data = new Uint8Array(fs.readFileSync(file));
validator.validateBytes(data, {
  uri: path.basename(file),
  externalResourceFunction: (uri) => new Promise((resolve, reject) => {
    fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)),
                (err, d) => err ? reject(err.toString()) : resolve(new Uint8Array(d)));
  }),
}).then((report) => {
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  const warnings = report.issues.messages.filter((m) => m.severity === 1);
  console.log(JSON.stringify({numErrors: report.issues.numErrors, numWarnings: report.issues.numWarnings,
                              errors: errors.slice(0, 20), warnings: warnings.slice(0, 20)}));
  process.exit(report.issues.numErrors > 0 ? 1 : 0);
}, (err) => { console.error(String(err)); process.exit(2); });
