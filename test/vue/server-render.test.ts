// Server rendering of the Vue ShapeBlend under plain Node (no DOM, no requestAnimationFrame):
// the static frame, no effects.
import { createSSRApp, h } from 'vue';
import { renderToString } from 'vue/server-renderer';
import { expect, test } from 'vitest';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { ShapeBlend } from '../../src/vue/index.js';
import { clock, load } from '../helpers/player-doubles.js';

const doc = load('glyph-B-to-D.json');
const wave = load('open-wave.json');
const ssr = (props: Record<string, unknown>) => renderToString(createSSRApp({ render: () => h(ShapeBlend, props as never) }));

test('the environment has no DOM and no requestAnimationFrame', () => {
  expect(typeof document).toBe('undefined');
  expect(typeof requestAnimationFrame).toBe('undefined');
});

test('renderToString emits the static frame pathAt(doc, progress) with the fill rule and fallthrough attributes', async () => {
  const html = await ssr({ data: doc, progress: 0.37, role: 'img', 'aria-label': 'B to D', class: 'm' });
  expect(html).toContain(`d="${pathAt(doc, 0.37)}"`);
  expect(html).toContain('fill-rule="nonzero"');
  expect(html).toContain('role="img"');
  expect(html).toContain('aria-label="B to D"');
  expect(html).toContain('class="m"');
});

test('without progress the server shows frame 0 and schedules nothing', async () => {
  const c = clock();
  expect(await ssr({ data: doc, duration: 500, loop: true, scheduler: c.sch })).toContain(`d="${pathAt(doc, 0)}"`);
  expect(c.stats.requests).toBe(0);
  expect(await ssr({ data: doc })).toContain(`d="${pathAt(doc, 0)}"`);
});

test('intrinsic documents and the canvas renderer render on the server too', async () => {
  expect(await ssr({ data: wave, progress: 0.5, intrinsic })).toContain(`d="${pathAt(wave, 0.5, { intrinsic })}"`);
  expect(await ssr({ data: doc, renderer: 'canvas', width: 100, height: 50 })).toMatch(/^<canvas width="100" height="50" style="width:100px;height:50px;?"/);
});

test('the server markup carries the accessibility attributes: decorative hidden, a title labels it', async () => {
  const plain = await ssr({ data: doc, progress: 0.5 });
  expect(plain).toMatch(/^<svg [^>]*aria-hidden="true"/);
  expect(plain).toMatch(/^<svg [^>]*focusable="false"/);
  const titled = await ssr({ data: doc, progress: 0.5, title: 'B to D' });
  expect(titled).toMatch(/^<svg [^>]*role="img"[^>]*><title>B to D<\/title>(<!---->)?<path /);
  expect(titled).not.toContain('aria-hidden');
  const labelled = await ssr({ data: doc, progress: 0.5, 'aria-labelledby': 'cap' });
  expect(labelled).toMatch(/^<svg [^>]*role="img"/);
  expect(labelled).not.toContain('aria-hidden');
});
