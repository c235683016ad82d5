// Runs the Khronos glTF-Validator (npm `gltf-validator`) on one file and
// prints {"ms": validation time without Node start-up and file read,
// "errors": N} as JSON. Used by `cel-bench lint` as the rival.
const fs = require('fs');
const path = require('path');
const validator = require(process.env.GLTF_VALIDATOR || 'gltf-validator');

const file = process.argv[2];
const bytes = new Uint8Array(fs.readFileSync(file));
const dir = path.dirname(file);
const start = process.hrtime.bigint();
validator
  .validateBytes(bytes, {
    uri: file,
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) =>
        fs.readFile(path.resolve(dir, decodeURIComponent(uri)), (e, d) =>
          e ? reject(e) : resolve(new Uint8Array(d)))),
  })
  .then((report) => {
    const ms = Number(process.hrtime.bigint() - start) / 1e6;
    console.log(JSON.stringify({ ms, errors: report.issues.numErrors }));
  })
  .catch((e) => {
    console.error(String(e));
    process.exit(2);
  });
