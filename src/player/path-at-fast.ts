// SVG path data of a frame, written as bytes: the same text as pathAt (path-at.ts), faster
// where String() of a double is slow (bench/player.bench.ts: about 4× in Node 20; 1.5 to 2× in
// Chromium 156, where the string writer's frames are already about twice as fast as in Node 20).
// Not in the player yet: as its pathAt it makes shapeblend/player 2,252 bytes gzipped, over the
// 2,048 budget (test/player/size.test.ts), so adopting it is a decision about that budget.
// test/player/path-at-fast.test.ts holds it to pathAt's output byte for byte.

import type { BlendDocumentV1 } from '../format/types.js';
import { drawAt } from './draw-at.js';
import { prepare } from './prepare.js';
import type { VertexPathOptions } from './vertex-path.js';

// Turning each number into a string of its own (String() of a non-integer runs the shortest
// round-trip algorithm) was nearly all of pathAt's cost. Here a frame's text goes as ASCII
// into one buffer shared by every frame, and is decoded once at the end (TextDecoder: in Node 20
// and in Chromium far faster than String.fromCharCode over the bytes).
let buf = new Uint8Array(4096);
const ascii = new TextDecoder();

/**
 * pathAt(doc, t, o), byte for byte: SVG path data of the blend at t ∈ [0, 1] (clamped), numbers
 * rounded to the document's precision.
 * @throws FormatError if the document cannot be drawn (see drawAt)
 */
export function pathAtFast(doc: BlendDocumentV1, t: number, o?: VertexPathOptions): string {
  const f = 10 ** prepare(doc).digits;
  let i = 0;
  /** Writes the byte c (a command letter or a space), then the text of Math.round(x·f) / f. */
  const w = (c: number, x: number) => {
    // Locals rather than the closure's i and the module's buf: measurably faster in both engines.
    const b = buf;
    let j = i;
    b[j++] = c;
    let r = Math.round(x * f);
    let p = f | 0;
    // String(-v) is "-" + String(v), so the sign goes first and the rest is |r|'s.
    if (r < 0) (b[j++] = 45), (r = -r);
    // r / f is the double nearest r·10⁻ᵈ (d = digits, f = 10ᵈ), and a decimal of at most 15
    // significant digits is the shortest text that reads back as its nearest double: so
    // String(r / f) is r's digits with a point d places from the right, trailing zeros dropped
    // (no point if none are left), "0." and zeros in front when r < f. That holds while String()
    // keeps to plain notation, that is from 10⁻⁶ up (below it writes "1e-7"). The digits are
    // taken with 32-bit integer arithmetic, so r < 2³¹ and f < 2³¹ (precision ≤ 9; without the
    // second bound p would reach 0 below and the loop would not end). Everything else, zero
    // (String gives "0" for −0 too), precisions 10 to 15, NaN and ±∞ (which a frame never
    // holds), is String() itself.
    if (r < 2 ** 31 && r / f >= 1e-6 && p === f) {
      r |= 0;
      // p: the place of the first digit, the units (f) at least, so that "0." comes first below 1.
      while (p * 10 <= r) p *= 10;
      do {
        if (p * 10 === f) b[j++] = 46;
        const g = (r / p) | 0;
        b[j++] = 48 + g;
        r -= g * p;
        p = (p / 10) | 0;
        // Down to the units digit, then only while digits other than zero are left.
      } while (p >= f || r);
    } else for (const ch of String(r / f)) b[j++] = ch.charCodeAt(0);
    i = j;
  };
  drawAt(
    {
      moveTo: (x, y) => (w(77, x), w(32, y)),
      bezierCurveTo: (a, b, c, e, x, y) => (w(67, a), w(32, b), w(32, c), w(32, e), w(32, x), w(32, y)),
      closePath: () => (buf[i++] = 90),
    },
    doc,
    t,
    o,
  );
  // A typed array ignores writes past its end, so a frame longer than the buffer still counts
  // its length in i: grow to twice that and draw the frame again (once per larger frame seen).
  return i > buf.length ? ((buf = new Uint8Array(2 * i)), pathAtFast(doc, t, o)) : ascii.decode(buf.subarray(0, i));
}
