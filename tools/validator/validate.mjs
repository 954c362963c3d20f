#!/usr/bin/env node
// Validates .glb / .gltf files with the Khronos glTF-Validator and fails on
// ANY reported message: errors, warnings, infos and hints alike, because the
// project's converters promise a clean report (issue 3).
//
//   node validate.mjs [--json] FILE...
// Prints one summary line per file (and each message); with --json, prints
// the validator's full reports as a JSON array instead. Exit codes:
//   0  every file validated with no message at all
//   1  at least one file had a message (of any severity)
//   2  usage error, or a file could not be read or was not glTF at all
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

const severities = ['error', 'warning', 'info', 'hint'];

async function validateFile(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const dir = path.dirname(path.resolve(file));
  return validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // unlimited: a test must see everything
    writeTimestamp: false,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        const target = path.resolve(dir, decodeURIComponent(uri));
        fs.readFile(target, (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
      }),
  });
}

async function main(argv) {
  const json = argv.includes('--json');
  const files = argv.filter((a) => a !== '--json');
  if (files.length === 0) {
    console.error('usage: validate.mjs [--json] FILE.glb|FILE.gltf ...');
    return 2;
  }
  let status = 0;
  const reports = [];
  for (const file of files) {
    let report;
    try {
      report = await validateFile(file);
    } catch (e) {
      console.error(`${file}: cannot validate: ${e}`);
      status = 2;
      continue;
    }
    reports.push(report);
    const i = report.issues;
    const total = i.numErrors + i.numWarnings + i.numInfos + i.numHints;
    if (total > 0 && status === 0) status = 1;
    if (!json) {
      console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
      for (const m of i.messages) {
        console.log(`  ${severities[m.severity] ?? m.severity}: ${m.code} at ${m.pointer ?? '-'}: ${m.message}`);
      }
    }
  }
  if (json) console.log(JSON.stringify(reports, null, 2));
  return status;
}

process.exitCode = await main(process.argv.slice(2));
