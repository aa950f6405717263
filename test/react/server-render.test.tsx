// Server rendering of <ShapeBlend> under plain Node (no DOM, no requestAnimationFrame): the
// static frame, no effects.
import { renderToString } from 'react-dom/server';
import { expect, test } from 'vitest';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { ShapeBlend } from '../../src/react/index.js';
import { clock, load } from '../helpers/player-doubles.js';

const doc = load('glyph-B-to-D.json');
const wave = load('open-wave.json');

test('the environment has no DOM and no requestAnimationFrame', () => {
  expect(typeof document).toBe('undefined');
  expect(typeof requestAnimationFrame).toBe('undefined');
});

test('renderToString emits the static frame pathAt(doc, progress) with the fill rule and passed-through attributes', () => {
  const html = renderToString(<ShapeBlend data={doc} progress={0.37} role="img" aria-label="B to D" className="m" />);
  expect(html).toContain(`d="${pathAt(doc, 0.37)}"`);
  expect(html).toContain('fill-rule="nonzero"');
  expect(html).toContain('role="img"');
  expect(html).toContain('aria-label="B to D"');
  expect(html).toContain('class="m"');
  expect(html).toMatch(/^<svg [^>]*viewBox="[-\d. ]+"/);
});

test('without progress the server shows frame 0 and runs no effects (nothing is scheduled)', () => {
  const c = clock();
  const html = renderToString(<ShapeBlend data={doc} duration={500} loop scheduler={c.sch} />);
  expect(html).toContain(`d="${pathAt(doc, 0)}"`);
  expect(c.stats.requests).toBe(0);
  expect(renderToString(<ShapeBlend data={doc} />)).toContain(`d="${pathAt(doc, 0)}"`);
});

test('intrinsic documents and the canvas renderer render on the server too', () => {
  expect(renderToString(<ShapeBlend data={wave} progress={0.5} intrinsic={intrinsic} />)).toContain(`d="${pathAt(wave, 0.5, { intrinsic })}"`);
  expect(renderToString(<ShapeBlend data={doc} renderer="canvas" width={100} height={50} />)).toMatch(/^<canvas width="100" height="50" style="width:100px;height:50px"/);
});

test('the server markup carries the accessibility attributes: decorative hidden, a title labels it', () => {
  const plain = renderToString(<ShapeBlend data={doc} progress={0.5} />);
  expect(plain).toMatch(/^<svg [^>]*aria-hidden="true"/);
  expect(plain).toMatch(/^<svg [^>]*focusable="false"/);
  const titled = renderToString(<ShapeBlend data={doc} progress={0.5} title="B to D" />);
  expect(titled).toMatch(/^<svg [^>]*role="img"[^>]*><title>B to D<\/title><path /);
  expect(titled).not.toContain('aria-hidden');
});
