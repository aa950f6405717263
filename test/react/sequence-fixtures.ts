// Blend sequences for the component and element tests of sequences (issue 22 item 3): real
// ones made with blendSequence from Material Design icons, and one whose second step needs the
// intrinsic vertex path (the Carbon lock of issue 26 after a square → circle step).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { blendSequence } from '../../src/blend/blend-sequence.js';
import type { BlendSequenceV1 } from '../../src/format/types.js';
import { carbonLock } from '../helpers/intrinsic-docs.js';
import { load } from '../helpers/player-doubles.js';

const mdi = (name: string) => /\sd="([^"]+)"/.exec(readFileSync(resolve(import.meta.dirname, `../../node_modules/@mdi/svg/svg/${name}.svg`), 'utf8'))![1];

/** circle → square → heart → circle: three steps. */
export const iconLoop = (): BlendSequenceV1 => blendSequence([mdi('checkbox-blank-circle'), mdi('checkbox-blank'), mdi('heart')], { loop: true });

/** square → circle, then the lock (its shackle on the intrinsic path). */
export const intrinsicSequence = (): BlendSequenceV1 => ({ format: 'shapeblend-sequence', version: 1, loop: false, steps: [load('square-to-circle.json'), carbonLock] });

/** A copy of `seq` whose step `i` has an unclamped knot vector in contour 0's `from` (not drawable). */
export function brokenStep(seq: BlendSequenceV1, i: number): BlendSequenceV1 {
  const copy = JSON.parse(JSON.stringify(seq)) as BlendSequenceV1;
  const k = copy.steps[i].contours[0].from.knots;
  k[1] = k[0] - 1;
  return copy;
}
