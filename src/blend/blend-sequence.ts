// blendSequence([K₀, K₁, …, Kₙ]): one animation through several shapes, as a blend per step
// (Kᵢ → Kᵢ₊₁, and Kₙ → K₀ for a loop), each solved by blend() with the same options.

import type { BlendDocumentV1, BlendSequenceV1 } from '../format/types.js';
import { MAX_SEQUENCE_STEPS } from '../format/decode-sequence.js';
import { SEQUENCE_FORMAT_NAME, SEQUENCE_FORMAT_VERSION } from '../format/version.js';
import { BlendInputError } from '../shape/blend-input-error.js';
import { SvgPathError } from '../svg/svg-path-error.js';
import { parsePath } from '../svg/parse-path.js';
import type { Shape } from '../shape/types.js';
import { blend } from './blend.js';
import type { BlendOptions } from './blend-options.js';

/** Options of {@link blendSequence}: blend()'s, for every step, and whether the sequence returns to its first shape. */
export interface SequenceOptions extends BlendOptions {
  /** Add a last step from the last shape back to the first [false]. */
  readonly loop?: boolean;
}

/**
 * Blends shapes one after the other: step i is blend(shapes[i], shapes[i + 1], options), and
 * with `loop` a last step from the last shape to the first. Step i ends exactly where step i + 1
 * starts (the same shape, its contours as the inputs paint them), so a player of sequences
 * shows one continuous animation. The same pair of shapes is solved once, even when it comes
 * back (a loop of two shapes has two steps, B → A solved on its own: least work is not
 * symmetric in general).
 *
 * @param shapes 2 … MAX_SEQUENCE_STEPS shapes (path data or Shapes, as blend() takes)
 * @param options blend()'s options for every step, and `loop`
 * @throws BlendInputError for fewer than 2 or too many shapes, or a bad `loop`; blend()'s
 *   errors re-rooted at the shape they are about (`shapes[2]`, `shapes[2].contours[0]…`)
 */
export function blendSequence(shapes: readonly (string | Shape)[], options: SequenceOptions = {}): BlendSequenceV1 {
  if (!Array.isArray(shapes)) throw new BlendInputError('not-a-shape', 'shapes', 'expected an array of shapes (path data or Shapes)');
  const loop = options.loop ?? false;
  if (typeof loop !== 'boolean') throw new BlendInputError('bad-option', 'options.loop', `expected true or false, got ${typeof loop}`);
  const n = shapes.length;
  if (n < 2) throw new BlendInputError('too-small', 'shapes', `a sequence needs at least 2 shapes, got ${n}`);
  const steps = loop ? n : n - 1;
  if (steps > MAX_SEQUENCE_STEPS) throw new BlendInputError('too-large', 'shapes', `${n} shapes make ${steps} steps, more than a sequence may hold (${MAX_SEQUENCE_STEPS})`);
  const { loop: _loop, ...blendOptions } = options;
  const out: BlendSequenceV1['steps'] = [];
  const solved = new Map<string, BlendSequenceV1['steps'][number]>();
  for (let i = 0; i < steps; i++) {
    const a = i, b = (i + 1) % n;
    // The same two inputs (the same strings, or the same Shape objects) are solved once.
    const key = typeof shapes[a] === 'string' && typeof shapes[b] === 'string' ? JSON.stringify([shapes[a], shapes[b]]) : null;
    const hit = key === null ? undefined : solved.get(key);
    if (hit) {
      out.push(hit);
      continue;
    }
    let doc;
    try {
      doc = blend(shapes[a], shapes[b], blendOptions);
    } catch (e) {
      throw reRooted(e, shapes, a, b);
    }
      if (key !== null) solved.set(key, doc);
    out.push(doc);
  }
  // Every step is painted alike (the sequence format's rule): where the guard blended some steps
  // of filled line icons by their centre lines (stroke documents) but not all, those steps are
  // blended again as fills.
  if (out.some((d) => d.stroke) && out.some((d) => !d.stroke) && (blendOptions.paint ?? 'fill') === 'fill') {
    const again = new Map<BlendDocumentV1, BlendDocumentV1>();
    for (let i = 0; i < out.length; i++) {
      if (!out[i].stroke) continue;
      const a = i, b = (i + 1) % n;
      let doc = again.get(out[i]);
      if (!doc) {
        try {
          doc = blend(shapes[a], shapes[b], { ...blendOptions, centreLines: false });
        } catch (e) {
          throw reRooted(e, shapes, a, b);
        }
        again.set(out[i], doc);
      }
      out[i] = doc;
    }
  }
  return { format: SEQUENCE_FORMAT_NAME, version: SEQUENCE_FORMAT_VERSION, loop, steps: out };
}

/** Whether path data fails to parse on its own (a Shape does not). */
function failsAlone(x: string | Shape): boolean {
  if (typeof x !== 'string') return false;
  try {
    parsePath(x);
    return false;
  } catch {
    return true;
  }
}

/** blend()'s error about `from` or `to`, named by the shape's index in the sequence. */
function reRooted(e: unknown, shapes: readonly (string | Shape)[], a: number, b: number): unknown {
  if (e instanceof BlendInputError) {
    const m = /^(from|to)(.*)$/.exec(e.path);
    if (!m) return e;
    const path = `shapes[${m[1] === 'from' ? a : b}]${m[2]}`;
    return new BlendInputError(e.code, path, e.message.slice(e.path.length + 2), { cause: e });
  }
  if (e instanceof SvgPathError) {
    // The error carries its offset; the shape it is in is the one whose path data fails alone.
    return new BlendInputError('not-a-shape', `shapes[${failsAlone(shapes[a]) ? a : b}]`, `bad path data: ${e.message}`, { cause: e });
  }
  return e;
}
