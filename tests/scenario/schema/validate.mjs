// Validates scenario files against the JSON Schema of the format (docs/scenario.schema.json) with
// ajv, the way an editor's YAML support checks them.
//   node validate.mjs SCHEMA FILE...   exit 0 when every file is valid, 1 otherwise
//   node validate.mjs --expect-invalid SCHEMA FILE...   exit 0 when every file is invalid
import fs from 'node:fs';
import Ajv from 'ajv';
import yaml from 'js-yaml';

const args = process.argv.slice(2);
const expectInvalid = args[0] === '--expect-invalid';
if (expectInvalid) args.shift();
const [schemaPath, ...files] = args;
const ajv = new Ajv({ allErrors: true, strict: true });
const validate = ajv.compile(JSON.parse(fs.readFileSync(schemaPath, 'utf8')));
let bad = 0;
for (const file of files) {
  // The JSON schema of YAML 1.2 (the core schema reads "19.4 in" as a string, 0.455 as a number).
  const doc = yaml.load(fs.readFileSync(file, 'utf8'), { schema: yaml.CORE_SCHEMA });
  const ok = validate(doc);
  if (ok === expectInvalid) {
    bad++;
    console.error(`${file}: ${ok ? 'valid, expected invalid' : ajv.errorsText(validate.errors)}`);
  } else {
    console.log(`${file}: ${ok ? 'valid' : 'invalid as expected: ' + ajv.errorsText(validate.errors)}`);
  }
}
process.exit(bad ? 1 : 0);
