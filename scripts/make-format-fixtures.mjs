// Regenerates the golden blend documents in test/fixtures/format/v1/ from cases.json with the
// built package (run `npm run build` first). The golden test fails when blend() output changes;
// if the change is intended, run this script and commit the new documents with the reason.
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { blend } from '../dist/index.js';

const dir = resolve(import.meta.dirname, '../test/fixtures/format/v1');
const cases = JSON.parse(readFileSync(resolve(dir, 'cases.json'), 'utf8')).cases;
for (const c of cases) {
  const doc = blend(c.from, c.to, c.options ?? {});
  writeFileSync(resolve(dir, `${c.name}.json`), `${JSON.stringify(doc)}\n`);
  console.log(`${c.name}.json: ${doc.contours.length} contours, work ${doc.work.total}`);
}
