// Validating decoder of blend sequences (BlendSequenceV1): untrusted JSON in, every step a
// document the player can draw, or a FormatError naming what is wrong and where
// ($.steps[2].contours[0].to.knots[7]).

import { FormatError } from './format-error.js';
import { decodeDocument, parsedJson } from './decode.js';
import type { DocumentLimits } from './check-size.js';
import type { BlendSequenceV1 } from './types.js';
import { SEQUENCE_FORMAT_NAME, SEQUENCE_FORMAT_VERSION } from './version.js';

/**
 * Most steps a sequence holds: a cycle through 64 shapes. Each step is held to the document
 * limits on its own, so a sequence draws any frame as fast as one document does.
 */
export const MAX_SEQUENCE_STEPS = 64;

/**
 * Checks a parsed (or string) blend sequence and returns it typed: the format and version, a
 * boolean `loop`, 1 … MAX_SEQUENCE_STEPS steps, each a blend document that decodeDocument
 * accepts (its errors re-rooted at `$.steps[i]`), all painted alike (fill or stroke).
 *
 * @param input a JSON string or the value JSON.parse returned
 * @param limits size limits of each step (DEFAULT_DOCUMENT_LIMITS)
 * @throws FormatError with `code` and a JSON `path`
 */
export function decodeSequence(input: unknown, limits: DocumentLimits = {}): BlendSequenceV1 {
  const seq = parsedJson(input);
  if (typeof seq !== 'object' || seq === null || Array.isArray(seq)) throw new FormatError('not-a-document', '$', 'a blend sequence is a JSON object');
  const s = seq as Record<string, unknown>;
  if (s.format !== SEQUENCE_FORMAT_NAME) throw new FormatError('not-a-document', '$.format', `expected "${SEQUENCE_FORMAT_NAME}", got ${show(s.format)}`);
  if (s.version !== SEQUENCE_FORMAT_VERSION) throw new FormatError('unsupported-version', '$.version', `this reader knows sequence version ${SEQUENCE_FORMAT_VERSION}, got ${show(s.version)}`);
  if (typeof s.loop !== 'boolean') throw new FormatError('bad-value', '$.loop', `expected true or false, got ${show(s.loop)}`);
  const steps = s.steps;
  if (!Array.isArray(steps) || steps.length === 0) throw new FormatError('bad-structure', '$.steps', 'expected a non-empty array of blend documents');
  if (steps.length > MAX_SEQUENCE_STEPS) throw new FormatError('too-large', '$.steps', `${steps.length} steps, more than a sequence may hold (${MAX_SEQUENCE_STEPS})`);
  const out = steps.map((step, i) => {
    try {
      return decodeDocument(step, limits);
    } catch (e) {
      if (e instanceof FormatError) throw new FormatError(e.code, e.path.replace(/^\$/, `$.steps[${i}]`), e.message.slice(e.path.length + 2));
      throw e;
    }
  });
  const paint = (d: (typeof out)[number]) => (d.stroke ? 'stroke' : 'fill');
  out.forEach((d, i) => {
    if (paint(d) !== paint(out[0])) throw new FormatError('bad-value', `$.steps[${i}]`, `a ${paint(d)} document in a sequence of ${paint(out[0])} documents (every step is painted alike)`);
  });
  return { format: SEQUENCE_FORMAT_NAME, version: SEQUENCE_FORMAT_VERSION, loop: s.loop, steps: out };
}

/** A value for a message. */
function show(v: unknown): string {
  if (typeof v === 'string') return v.length > 40 ? `a string of ${v.length} characters` : JSON.stringify(v);
  if (v === null || typeof v !== 'object') return String(v);
  return Array.isArray(v) ? 'an array' : 'an object';
}
