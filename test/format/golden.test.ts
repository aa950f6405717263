// Golden documents of format version 1: they validate against the published schema, decode,
// and are exactly what blend() writes today (regenerate with scripts/make-format-fixtures.mjs
// when a change of output is intended, and say why in the commit).
import { readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { Ajv2020 } from 'ajv/dist/2020.js';
import { describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { decodeDocument } from '../../src/format/decode.js';
import { GENERATOR } from '../../src/format/generator.js';

const root = resolve(import.meta.dirname, '../..');
const dir = resolve(root, 'test/fixtures/format/v1');
const schema = JSON.parse(readFileSync(resolve(root, 'schema/blend-v1.schema.json'), 'utf8'));
const validate = new Ajv2020({ allErrors: true, strict: true }).compile(schema);
const cases: Array<{ name: string; from: string; to: string; options?: object }> = JSON.parse(readFileSync(resolve(dir, 'cases.json'), 'utf8')).cases;

describe('golden format-v1 documents', () => {
  test('there is a golden document for every case and no stray one', () => {
    const files = readdirSync(dir).filter((f) => f.endsWith('.json') && f !== 'cases.json').sort();
    expect(files).toEqual(cases.map((c) => `${c.name}.json`).sort());
  });
  for (const c of cases) {
    const text = readFileSync(resolve(dir, `${c.name}.json`), 'utf8');
    const doc = JSON.parse(text);
    test(`${c.name}: valid against schema/blend-v1.schema.json`, () => {
      const ok = validate(doc);
      expect(validate.errors ?? []).toEqual([]);
      expect(ok).toBe(true);
    });
    test(`${c.name}: decodes`, () => {
      expect(decodeDocument(text)).toEqual(doc);
    });
    test(`${c.name}: blend() still writes exactly this document`, () => {
      expect(`${JSON.stringify(blend(c.from, c.to, c.options ?? {}))}\n`).toBe(text);
    });
  }
  test('documents written now validate too (options, anchors, intrinsic path, precision)', () => {
    const doc = blend('M0 0H10V10H0Z', 'M0 0H20V5H0Z', { path: 'intrinsic', precision: 2, anchors: [{ from: [0, 0], to: [0, 0] }], band: 0.4 });
    expect(validate(doc), JSON.stringify(validate.errors)).toBe(true);
  });
});

test('the generator field names this package at its package.json version', () => {
  const pkg = JSON.parse(readFileSync(resolve(root, 'package.json'), 'utf8'));
  expect(GENERATOR).toBe(`${pkg.name} ${pkg.version}`);
});
