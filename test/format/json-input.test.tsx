// @vitest-environment happy-dom
// Issue 26, item 3: a document imported from a .json file the CLI wrote (resolveJsonModule) is
// typed with `string` where the strict BlendDocumentV1 has "shapeblend", number[] for its tuples:
// `<ShapeBlend data={doc}>` failed Next's type check. This file is type-checked with the project
// (npx tsc -p tsconfig.json, part of npm test): every drawing entry takes the import as it is,
// while the strict type still refuses it (@ts-expect-error below, so the reproduction stays
// real). At run time the same values are checked with the decoders' FormatErrors.
import { render } from '@testing-library/react';
import { h } from 'vue';
import { renderToString as vueToString } from 'vue/server-renderer';
import { createSSRApp } from 'vue';
import { expect, test, vi } from 'vitest';
import carbon from '../fixtures/intrinsic/carbon-locked-unlocked.json' with { type: 'json' };
import stroked from '../fixtures/format/v1/stroke-x-to-check.json' with { type: 'json' };
import type { BlendDocumentJson } from '../../src/index.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { createPlayer, drawAt, FormatError, pathAt, type BlendDocument } from '../../src/player/index.js';
import { decodeDrawable } from '../../src/player/decode.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { ShapeBlend } from '../../src/react/index.js';
import { ShapeBlend as VueShapeBlend } from '../../src/vue/index.js';
import { defineShapeBlend } from '../../src/element/index.js';
import { sampleBlend, resolveOptions, toCssKeyframes, toLottie, toSmil } from '../../src/export/index.js';
import { clock } from '../helpers/player-doubles.js';

// The reproduction: the JSON import is not the strict type…
// @ts-expect-error Type 'string' is not assignable to type '"shapeblend"'
const strict: BlendDocumentV1 = carbon;
// …and every strict document is a BlendDocumentJson.
const loose: BlendDocumentJson = strict as BlendDocument;

test('the JSON import draws with the player as the parsed document does', () => {
  const parsed = decodeDrawable(JSON.stringify(carbon));
  expect(loose).toBe(carbon);
  expect(pathAt(carbon, 0.3, { intrinsic })).toBe(pathAt(parsed, 0.3, { intrinsic }));
  const calls: string[] = [];
  drawAt({ moveTo: () => calls.push('M'), bezierCurveTo: () => calls.push('C'), closePath: () => calls.push('Z') }, carbon, 0.5, { intrinsic });
  expect(calls.join('')).toBe(pathAt(parsed, 0.5, { intrinsic }).replace(/[^MCZ]/g, ''));
  const frames: string[] = [];
  const c = clock();
  createPlayer([carbon, stroked], (d) => frames.push(d), { intrinsic, scheduler: c.sch, autoplay: false, easing: 'linear' }).seek(0.75);
  expect(frames.at(-1)).toBe(pathAt(stroked, 0.5));
});

test('the exporters take it', () => {
  expect(toCssKeyframes(stroked).css).toContain('@keyframes');
  expect(toSmil(carbon).svg).toContain('<animate');
  expect(JSON.parse(toLottie(carbon).json).layers.length).toBeGreaterThan(0);
  expect(sampleBlend(carbon, resolveOptions()).keyframes.length).toBeGreaterThan(1);
});

test('React, Vue and the element take it', async () => {
  const { container } = render(<ShapeBlend data={carbon} progress={1} />);
  expect(container.querySelector('path')!.getAttribute('d')).toBe(pathAt(carbon, 1, { intrinsic }));
  render(<ShapeBlend data={[carbon, stroked]} progress={0.5} />);
  expect(await vueToString(createSSRApp({ render: () => h(VueShapeBlend, { data: carbon, progress: 0 }) }))).toContain(`d="${pathAt(carbon, 0, { intrinsic })}"`);
  defineShapeBlend();
  const el = document.createElement('shape-blend');
  el.data = carbon;
  el.data = [carbon, stroked];
  expect(el.data).toEqual([carbon, stroked]);
});

test('what the loose type admits but drawing cannot use is a FormatError with its JSON path', () => {
  vi.spyOn(console, 'error').mockImplementation(() => {});
  const cases: Array<[BlendDocumentJson, string]> = [
    [{ ...carbon, format: 'shapeblender' }, '$'],
    [{ ...carbon, version: 2 }, '$.version'],
    [{ ...carbon, fillRule: 'even-odd' }, '$.fillRule'],
    [{ ...carbon, contours: carbon.contours.map((c, i) => (i === 2 ? { ...c, path: 'curved' } : c)) }, '$.contours[2].path'],
    [{ ...stroked, stroke: { ...stroked.stroke, cap: 'flat' } }, '$.stroke'],
    [{ ...stroked, stroke: { width: [1], cap: 'round', join: 'round' } }, '$.stroke'],
  ];
  for (const [doc, path] of cases) {
    for (const use of [() => decodeDrawable(doc), () => render(<ShapeBlend data={doc} progress={0.5} />), () => toSmil(doc)]) {
      let error: unknown;
      try {
        use();
      } catch (e) {
        error = e;
      }
      expect(error, path).toBeInstanceOf(FormatError);
      expect((error as FormatError).path).toBe(path);
    }
  }
});
