// Runs the Khronos glTF-Validator on one file and prints its JSON report.
// usage: node gltf_validate.js VALIDATOR_PACKAGE_DIR FILE.glb|FILE.gltf
// External resources (buffers, images) are read relative to the file, so a
// missing one is reported as the validator reports it.
'use strict';
const fs = require('fs');
const path = require('path');

const [validatorDir, file] = process.argv.slice(2);
const validator = require(path.resolve(validatorDir));
const dir = path.dirname(file);

validator
  .validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(dir, decodeURIComponent(uri)), (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
      }),
  })
  .then((report) => process.stdout.write(JSON.stringify(report, null, 1)))
  .catch((error) => {
    process.stderr.write(String(error) + '\n');
    process.exit(2);
  });
