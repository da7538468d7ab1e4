// Validates JSON documents against a JSON Schema (draft 2020-12) with ajv.
// usage: node validate-schema.js SCHEMA.json DOC.json...   (exit 1 if any document fails)
'use strict';
const fs = require('fs');
const Ajv2020 = require('ajv/dist/2020');

const [schemaFile, ...docs] = process.argv.slice(2);
if (!schemaFile || docs.length === 0) {
  console.error('usage: validate-schema.js SCHEMA.json DOC.json...');
  process.exit(64);
}
const ajv = new Ajv2020({ allErrors: true, strict: true });
const validate = ajv.compile(JSON.parse(fs.readFileSync(schemaFile, 'utf8')));

let ok = true;
for (const doc of docs) {
  const value = JSON.parse(fs.readFileSync(doc, 'utf8'));
  if (validate(value)) {
    console.log(`${doc}: valid ${value.format}`);
  } else {
    ok = false;
    for (const e of validate.errors) console.log(`${doc}: ${e.instancePath || '/'} ${e.message}`);
  }
}
process.exit(ok ? 0 : 1);
