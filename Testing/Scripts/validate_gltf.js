// Runs the Khronos glTF validator on each file named on the command line (.glb, or .gltf with
// its .bin beside it) and prints, for each, its counts of errors, warnings, infos and hints and
// every error and warning. Exit status 1 when a file has an error or a warning (or cannot be
// read), 2 when the validator is not installed (.ci/build.sh installs it into build/tools;
// run with NODE_PATH=build/tools/node_modules).
//
//   NODE_PATH=build/tools/node_modules node Testing/Scripts/validate_gltf.js OUT.glb ...
"use strict";
const fs = require("fs");
const path = require("path");

let validator;
try {
  validator = require("gltf-validator");
} catch (e) {
  console.error("validate_gltf: the gltf-validator package is not installed (NODE_PATH=" +
    (process.env.NODE_PATH || "") + "); .ci/build.sh installs it into build/tools");
  process.exit(2);
}

async function validate(file) {
  const data = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(data, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      Promise.resolve(new Uint8Array(fs.readFileSync(path.join(path.dirname(file), decodeURI(uri))))),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
    `${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const m of issues.messages) {
    if (m.severity <= 1) {
      console.log(`  ${m.severity === 0 ? "error" : "warning"} ${m.code} at ${m.pointer || "/"}: ${m.message}`);
    }
  }
  return issues.numErrors + issues.numWarnings;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error("usage: validate_gltf.js FILE.glb|FILE.gltf ...");
    process.exit(2);
  }
  let bad = 0;
  for (const file of files) {
    try {
      bad += await validate(file);
    } catch (e) {
      console.log(`${file}: cannot be validated: ${e.message || e}`);
      bad += 1;
    }
  }
  process.exit(bad > 0 ? 1 : 0);
})();
