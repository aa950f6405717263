// Server rendering of a sequence in <ShapeBlend> under plain Node (no DOM, no
// requestAnimationFrame): the sequence chunk is never loaded for it, and the frame is step 0 at
// t = 0 (progress 0 or absent), the last step's end at progress 1, the nearer of the two between.
import { renderToString } from 'react-dom/server';
import { beforeAll, expect, test } from 'vitest';
import type { BlendSequenceV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { loadedSequence } from '../../src/player/load-sequence.js';
import { ShapeBlend } from '../../src/react/index.js';
import { clock } from '../helpers/player-doubles.js';
import { brokenStep, iconLoop, intrinsicSequence } from './sequence-fixtures.js';

let seq: BlendSequenceV1;
beforeAll(() => {
  seq = iconLoop();
});

test('the environment has no DOM and no requestAnimationFrame', () => {
  expect(typeof document).toBe('undefined');
  expect(typeof requestAnimationFrame).toBe('undefined');
});

test('renderToString of a sequence draws step 0 at t = 0, schedules nothing and loads no chunk', () => {
  const c = clock();
  const html = renderToString(<ShapeBlend data={seq} duration={400} loop steps={[{ duration: 100 }, {}, {}]} scheduler={c.sch} aria-label="shapes" />);
  expect(html).toContain(`d="${pathAt(seq.steps[0], 0)}"`);
  expect(html).toContain('fill-rule="nonzero"');
  expect(html).toContain('role="img"');
  expect(c.stats.requests).toBe(0);
  expect(loadedSequence()).toBeUndefined();
  // A JSON import of it too.
  expect(renderToString(<ShapeBlend data={JSON.parse(JSON.stringify(seq))} />)).toContain(`d="${pathAt(seq.steps[0], 0)}"`);
});

test('with progress: exact at 0 and 1, the nearer end in between', () => {
  const end = pathAt(seq.steps[2], 1);
  for (const [p, d] of [[0, pathAt(seq.steps[0], 0)], [1, end], [0.3, pathAt(seq.steps[0], 0)], [0.7, end]] as const) {
    expect(renderToString(<ShapeBlend data={seq} progress={p} />), `progress ${p}`).toContain(`d="${d}"`);
  }
});

test('a sequence whose steps need the intrinsic path, and the canvas renderer, render on the server', () => {
  const iseq = intrinsicSequence();
  expect(renderToString(<ShapeBlend data={iseq} />)).toContain(`d="${pathAt(iseq.steps[0], 0)}"`);
  expect(renderToString(<ShapeBlend data={iseq} progress={1} />)).toContain(`d="${pathAt(iseq.steps[1], 1, { intrinsic })}"`);
  expect(renderToString(<ShapeBlend data={seq} renderer="canvas" width={100} />)).toMatch(/^<canvas width="100" height="100"/);
});

test('a step that cannot be drawn fails the server render with a FormatError rooted in its step', () => {
  expect(() => renderToString(<ShapeBlend data={brokenStep(seq, 2)} />)).toThrow(/^\$\.steps\[2\]\.contours\[0\]\.from\.knots/);
});
