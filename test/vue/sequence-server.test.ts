// Server rendering of a sequence in the Vue ShapeBlend under plain Node: step 0 at t = 0 (the
// sequence chunk is not loaded for it), the last step's end at progress 1.
import { createSSRApp, h } from 'vue';
import { renderToString } from 'vue/server-renderer';
import { beforeAll, expect, test } from 'vitest';
import type { BlendSequenceV1 } from '../../src/format/types.js';
import { pathAt } from '../../src/player/index.js';
import { loadedSequence } from '../../src/player/load-sequence.js';
import { ShapeBlend } from '../../src/vue/index.js';
import { clock } from '../helpers/player-doubles.js';
import { iconLoop } from '../react/sequence-fixtures.js';

let seq: BlendSequenceV1;
beforeAll(() => {
  seq = iconLoop();
});
const ssr = (props: Record<string, unknown>) => renderToString(createSSRApp({ render: () => h(ShapeBlend, props as never) }));

test('renderToString of a sequence: step 0 at t = 0, nothing scheduled, no chunk loaded; progress 1 the last step’s end', async () => {
  expect(typeof document).toBe('undefined');
  const c = clock();
  expect(await ssr({ data: seq, duration: 300, loop: true, scheduler: c.sch })).toContain(`d="${pathAt(seq.steps[0], 0)}"`);
  expect(c.stats.requests).toBe(0);
  expect(loadedSequence()).toBeUndefined();
  expect(await ssr({ data: JSON.parse(JSON.stringify(seq)), progress: 1 })).toContain(`d="${pathAt(seq.steps[2], 1)}"`);
  expect(await ssr({ data: seq, progress: 0.2, steps: [{ duration: 1 }, {}, {}] })).toContain(`d="${pathAt(seq.steps[0], 0)}"`);
});
