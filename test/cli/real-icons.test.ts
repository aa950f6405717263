// The built CLI on the icon sets' own SVG files: `shapeblend outline FILE.svg` must give the
// outline that scripts/extract-icons.mjs put in test/fixtures/icons/icons.json (every <path>
// joined, every subpath closed as SVG fill closes it), for all 32 icons.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, test } from 'vitest';
import { parsePath } from '../../src/svg/parse-path.js';
import { cliAsync, ensureBuilt, root } from './run-cli.js';

beforeAll(ensureBuilt, 120_000);

interface IconRecord { name: string; source: string; file: string; viewBox: number[]; d: string }
const icons = (JSON.parse(readFileSync(join(root, 'test/fixtures/icons/icons.json'), 'utf8')) as { icons: IconRecord[] }).icons;

describe('shapeblend outline on real icon files', () => {
  test(`all ${icons.length} icons read as the fixture's outlines`, async () => {
    const results: string[] = [];
    const queue = [...icons];
    const worker = async () => {
      for (let icon = queue.shift(); icon; icon = queue.shift()) {
        const file = join(root, 'node_modules', icon.source.replace(/@[^@]*$/, ''), icon.file);
        const r = await cliAsync(['outline', file]);
        if (r.status !== 0 || r.stderr !== '') {
          results.push(`${icon.name}: exit ${r.status}: ${r.stderr}`);
          continue;
        }
        const got = parsePath(r.stdout);
        const want = parsePath(icon.d);
        const same = got.length === want.length && got.every((c, i) => c.closed === want[i].closed
          && c.points.length === want[i].points.length && c.points.every((v, k) => Math.abs(v - want[i].points[k]) <= 1e-9));
        if (!same) results.push(`${icon.name}: outline differs from the fixture`);
      }
    };
    await Promise.all([worker(), worker()]);
    expect(results).toEqual([]);
  }, 120_000);
});
