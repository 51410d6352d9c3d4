// Validates each glTF/GLB file named on the command line with the Khronos
// glTF-Validator and prints one summary line per file (and every error).
// Exit status: 0 when no file has an error, 1 otherwise, 2 on bad usage.
import { readFile } from "node:fs/promises";
import path from "node:path";
import validator from "gltf-validator";

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error("usage: validate.mjs FILE.glb|FILE.gltf...");
  process.exit(2);
}

let failed = 0;
for (const file of files) {
  let report;
  try {
    const bytes = new Uint8Array(await readFile(file));
    const dir = path.dirname(file);
    report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 200,
      externalResourceFunction: (uri) =>
        readFile(path.join(dir, decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
  } catch (e) {
    console.error(`${file}: could not be validated: ${e}`);
    failed++;
    continue;
  }
  const n = report.issues;
  console.log(
    `${file}: ${n.numErrors} errors, ${n.numWarnings} warnings, ${n.numInfos} infos, ${n.numHints} hints`,
  );
  for (const m of n.messages) {
    if (m.severity <= 1) {
      const kind = m.severity === 0 ? "error" : "warning";
      console.log(`  ${kind} ${m.code} at ${m.pointer ?? "-"}: ${m.message}`);
    }
  }
  if (n.numErrors > 0) failed++;
}
process.exit(failed > 0 ? 1 : 0);
