// @vitest-environment happy-dom
// Real view boxes (issue 26 item 5): a morph sat larger and offset next to the icons it replaces,
// because the players and exports fitted the control points (`1.28 2 29.439999999999998 28` for a
// 32 × 32 Carbon icon). Now the document records the box its inputs are drawn in (blend()'s
// option viewBox; the CLI and the Vite plugin pass the SVG's viewBox or the glyph's em box and
// advance), the decoder checks it, and the components, the element and the exports show it.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { cleanup, render } from '@testing-library/react';
import { afterEach, beforeAll, describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { toSmil } from '../../src/export/index.js';
import { decodeDocument } from '../../src/format/decode.js';
import { FormatError } from '../../src/format/format-error.js';
import { viewBoxOf } from '../../src/player/attach-blend.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { ShapeBlend } from '../../src/react/index.js';
import { BlendInputError } from '../../src/shape/blend-input-error.js';
import { cli, ensureBuilt, root } from '../cli/run-cli.js';
import { thrown } from '../helpers/thrown.js';

afterEach(cleanup);

const carbon = (n: string) => join(root, 'node_modules/@carbon/icons/svg/32', `${n}.svg`);
const dOf = (file: string) => [...readFileSync(file, 'utf8').matchAll(/ d="([^"]+)"/g)].map((m) => m[1]).join(' ');
const box: [number, number, number, number] = [0, 0, 32, 32];

describe('the document records the box its inputs are drawn in', () => {
  test('blend(…, { viewBox }) records a copy; without it there is none; the frames are the same', () => {
    const a = dOf(carbon('add')), b = dOf(carbon('subtract'));
    const given = [0, 0, 32, 32] as const;
    const doc = blend(a, b, { viewBox: given });
    expect(doc.viewBox).toEqual(box);
    expect(doc.viewBox).not.toBe(given);
    const plain = blend(a, b);
    expect('viewBox' in plain).toBe(false);
    expect(JSON.stringify({ ...doc, viewBox: undefined })).toBe(JSON.stringify(plain));
  });

  test.each([
    [[0, 0, 32], 'options.viewBox'], [[0, 0, 0, 32], 'options.viewBox'], [[0, 0, 32, Number.NaN], 'options.viewBox'], ['0 0 32 32', 'options.viewBox'],
  ])('a bad viewBox option is a BlendInputError naming it: %j', (v, path) => {
    const e = thrown(() => blend('M0 0H1V1Z', 'M0 0H2V2Z', { viewBox: v as unknown as [number, number, number, number] }));
    expect(e).toBeInstanceOf(BlendInputError);
    expect((e as BlendInputError).path).toBe(path);
  });

  test.each([
    [[0, 0, 32], 'bad-structure', '$.viewBox'], [[0, 0, -1, 32], 'bad-value', '$.viewBox'], [[0, 'x', 32, 32], 'bad-value', '$.viewBox[1]'], [[0, 0, 1e300, 32], 'bad-value', '$.viewBox[2]'],
  ])('the decoder refuses a bad viewBox: %j → %s at %s', (v, code, path) => {
    const doc = JSON.parse(JSON.stringify(blend('M0 0H1V1Z', 'M0 0H2V2Z')));
    const e = thrown(() => decodeDocument({ ...doc, viewBox: v }));
    expect(e).toBeInstanceOf(FormatError);
    expect((e as FormatError).code).toBe(code);
    expect((e as FormatError).path).toBe(path);
  });
});

describe('the CLI records the inputs\' boxes', () => {
  beforeAll(ensureBuilt, 120_000);

  test('two 32 × 32 Carbon icons: 0 0 32 32 (the players fitted a smaller, offset box to the control points before)', () => {
    const r = cli(['blend', carbon('add'), carbon('subtract')]);
    expect(r.status, r.stderr).toBe(0);
    const doc = JSON.parse(r.stdout);
    expect(doc.viewBox).toEqual(box);
    // What the players fitted without it: a smaller box, offset.
    expect(viewBoxOf({ ...doc, viewBox: undefined })).not.toEqual(box);
  });

  test('an mdi icon (24 units) and a Font Awesome one (512): the second is mapped into the first\'s 24-unit box', () => {
    const r = cli(['blend', join(root, 'node_modules/@mdi/svg/svg/bell.svg'), join(root, 'node_modules/@fortawesome/fontawesome-free/svgs/solid/bell.svg')]);
    expect(r.status, r.stderr).toBe(0);
    expect(JSON.parse(r.stdout).viewBox).toEqual([0, 0, 24, 24]);
  });

  test('two glyphs: the em box, as wide as the wider advance', () => {
    const font = join(root, 'node_modules/@fontsource/tinos/files/tinos-latin-400-normal.woff');
    const one = (g: string) => JSON.parse(cli(['blend', `${font}:${g}`, `${font}:${g}`]).stdout).viewBox as number[];
    const [i, w] = [one('i'), one('W')];
    expect(i[3]).toBe(1000);
    expect(w[2]).toBeGreaterThan(i[2]);
    const r = cli(['blend', `${font}:i`, `${font}:W`]);
    expect(JSON.parse(r.stdout).viewBox).toEqual([0, 0, w[2], 1000]);
  });
});

describe('players and exports show it', () => {
  const doc = blend(dOf(carbon('add')), dOf(carbon('subtract')), { viewBox: box });

  test('<ShapeBlend> and viewBoxOf: the recorded box, unless a viewBox prop says otherwise', () => {
    expect(viewBoxOf(doc)).toEqual(box);
    expect(viewBoxOf([doc, { ...doc, viewBox: [-8, 0, 16, 40] as [number, number, number, number] }])).toEqual([-8, 0, 40, 40]);
    const { container } = render(<ShapeBlend data={doc} progress={0.5} intrinsic={intrinsic} />);
    expect(container.querySelector('svg')!.getAttribute('viewBox')).toBe('0 0 32 32');
    cleanup();
    const r = render(<ShapeBlend data={doc} progress={0.5} viewBox="0 0 64 64" />);
    expect(r.container.querySelector('svg')!.getAttribute('viewBox')).toBe('0 0 64 64');
  });

  test('an export shows the recorded box at one pixel per unit, or at the width asked', () => {
    expect(toSmil(doc).svg).toMatch(/^<svg [^>]*viewBox="0 0 32 32" width="32" height="32">/);
    expect(toSmil(doc, { width: 96 }).svg).toMatch(/^<svg [^>]*viewBox="0 0 32 32" width="96" height="96">/);
    expect(toSmil(doc, { viewBox: [0, 0, 16, 16] }).svg).toMatch(/viewBox="0 0 16 16"/);
  });
});
