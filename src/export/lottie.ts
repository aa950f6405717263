// Export to Lottie (Bodymovin JSON): one shape layer whose shape groups hold the contours as path
// keyframes of cubic vertices, as lottie-web (and other Lottie players) play them.
// Reference: the Lottie format (lottie-web's bodymovin schema; LottieFiles, "Lottie JSON format"):
// a shape `sh` with keyframes `ks.k` [{ t, s: [{ c, v, i, o }], i, o, h }], vertices `v` with
// in and out tangents `i`, `o` relative to their vertex; fill `fl` (r: 1 nonzero, 2 even-odd),
// stroke `st` (lc, lj: 1 butt/miter, 2 round, 3 square/bevel), group transform `tr`.

import type { BlendDocumentJson, BlendDocumentV1 } from '../player/index.js';
import type { BlendSequenceV1 } from '../format/types.js';
import { ExportError } from './export-error.js';
import { type ExportOptions } from './options.js';
import { sampleInput } from './sample-sequence.js';
import { strokeStyle } from './paint.js';
import { type Sampling } from './sample.js';
import { cycleKeys, fixed, heldVisibility, hiddenOnCycle, type CycleKey } from './timeline.js';

/** A Lottie shape value: closed flag, vertices, in and out tangents (relative to the vertex). */
export interface LottieShape {
  c: boolean;
  v: Array<[number, number]>;
  i: Array<[number, number]>;
  o: Array<[number, number]>;
}

/** What toLottie makes. */
export interface LottieExport {
  /** The animation, ready for JSON.stringify (lottie-web's loadAnimation({ animationData })). */
  readonly animation: Record<string, unknown>;
  /** The animation as JSON text. */
  readonly json: string;
  /** How document coordinates map to the Lottie canvas: X = (x − x0)·scale, Y = (y − y0)·scale (both y down). */
  readonly mapping: { readonly x0: number; readonly y0: number; readonly scale: number };
  /** Keyframes and what they were measured to achieve. */
  readonly sampling: Sampling;
}

/** #rgb or #rrggbb as Lottie's [r, g, b, 1] in 0 … 1. */
function lottieColor(color: string | undefined): [number, number, number, number] {
  if (color === undefined) return [0, 0, 0, 1];
  const m = /^#([0-9a-fA-F]{3}|[0-9a-fA-F]{6})$/.exec(color);
  if (!m) throw new ExportError('bad-option', 'options.color', `Lottie needs a colour as #rgb or #rrggbb, got ${JSON.stringify(color)}`);
  const h = m[1].length === 3 ? [...m[1]].map((x) => x + x).join('') : m[1];
  return [0, 2, 4].map((k) => Number((parseInt(h.slice(k, k + 2), 16) / 255).toFixed(4))).concat(1) as [number, number, number, number];
}

const still = (k: number | number[]) => ({ a: 0, k });

/**
 * A Lottie animation of the blend: a shape layer, one group with every contour's path and the
 * fill (fill rule as `r`) for a fill document, one group per contour with its stroke (width
 * keyframed; hidden by hold keyframes of the group's opacity where the player draws nothing of
 * it) for a stroke document. Every segment is a cubic (v, i, o); a closed contour whose last
 * segment does not end exactly at its start gets its closing line as a vertex with zero tangents.
 * The document's view box is mapped onto the canvas w × h (both y down; see `mapping`). Lottie
 * has no alternate direction or repeat count (the player loops): with `alternate` one cycle (ip …
 * op) runs there and back.
 * @throws FormatError for a document that cannot be drawn; ExportError for bad options (a colour that is not hex) or an empty document
 */
export function toLottie(input: BlendDocumentV1 | BlendDocumentJson | BlendSequenceV1, options?: ExportOptions): LottieExport {
  const { sampling, o } = sampleInput(input, options);
  const color = lottieColor(o.color);
  // Checked by the sampling: from here on the strict type (a sequence's layout of slots).
  const doc = sampling.doc;
  const { keyframes, closed, viewBox, scale, digits } = sampling;
  const f = 10 ** digits;
  const r = (x: number) => Math.round(x * f) / f;
  const X = (x: number) => r((x - viewBox[0]) * scale);
  const Y = (y: number) => r((y - viewBox[1]) * scale);
  const keys = cycleKeys(sampling, o.alternate);
  const op = (o.duration / 1000) * o.frameRate * (o.alternate ? 2 : 1);
  const at = (k: number) => Number((k * op).toFixed(6));

  // Whether each closed contour ends exactly at its start in every keyframe (then the closing
  // segment is the last cubic; else a straight closing line from an extra vertex).
  const closesExactly = doc.contours.map((_, i) => closed[i] && keyframes.every((k) => {
    const c = k.contours[i];
    return c[c.length - 2] === c[0] && c[c.length - 1] === c[1];
  }));
  const shapeOf = (i: number, frame: number): LottieShape => {
    const c = keyframes[frame].contours[i];
    const v: Array<[number, number]> = [];
    const vi: Array<[number, number]> = [];
    const vo: Array<[number, number]> = [];
    const n = (c.length - 2) / 6; // segments
    const count = closesExactly[i] ? n : n + 1;
    // Vertex k is the start (k = 0) or the end of segment k − 1: c[6k], c[6k + 1].
    for (let k = 0; k < count; k++) {
      v.push([X(c[6 * k]), Y(c[6 * k + 1])]);
      vi.push([0, 0]);
      vo.push([0, 0]);
    }
    for (let s = 0; s < n; s++) {
      const b = 2 + 6 * s;
      const end = (s + 1) % count;
      vo[s] = [r(X(c[b]) - v[s][0]), r(Y(c[b + 1]) - v[s][1])];
      vi[end] = [r(X(c[b + 2]) - v[end][0]), r(Y(c[b + 3]) - v[end][1])];
    }
    return { c: closed[i], v, i: vi, o: vo };
  };
  const animated = <T>(value: (key: CycleKey) => T) => ({
    a: 1,
    k: keys.map((key, j) => (j === keys.length - 1
      ? { t: at(key.k), s: [value(key)].flat() }
      : { t: at(key.k), s: [value(key)].flat(), i: { x: 1, y: 1 }, o: { x: 0, y: 0 } })),
  });
  const path = (i: number) => ({ ty: 'sh', nm: `contour ${i}`, ind: i, ks: animated((key) => shapeOf(i, key.frame)) });
  const transform = (opacity: { a: number; k: unknown }) => ({
    ty: 'tr', nm: 'Transform', p: still([0, 0]), a: still([0, 0]), s: still([100, 100]), r: still(0), o: opacity, sk: still(0), sa: still(0),
  });
  const groups: unknown[] = [];
  const s = doc.stroke;
  if (!s) {
    groups.push({
      ty: 'gr', nm: o.name, it: [
        ...doc.contours.map((_, i) => path(i)),
        { ty: 'fl', nm: 'Fill', c: still(color), o: still(100), r: doc.fillRule === 'evenodd' ? 2 : 1 },
        transform(still(100)),
      ],
    });
  } else {
    // Lottie's codes: 1 butt / miter, 2 round, 3 square / bevel (strokeStyle's index + 1).
    const style = strokeStyle(s);
    doc.contours.forEach((_, i) => {
      const hidden = hiddenOnCycle(sampling.hidden[i], o.alternate);
      const opacity = hidden.length === 0 ? still(100) : {
        a: 1, k: heldVisibility(hidden, 1e-7).map((v) => ({ t: at(v.k), s: [v.visible ? 100 : 0], h: 1 })),
      };
      groups.push({
        ty: 'gr', nm: `${o.name}-${i}`, it: [
          path(i),
          {
            ty: 'st', nm: 'Stroke', c: still(color), o: still(100), lc: style.cap + 1, lj: style.join + 1, ml: 4,
            w: animated((key) => r(keyframes[key.frame].strokeWidth! * scale)),
          },
          transform(opacity),
        ],
      });
    });
  }
  const w = Math.max(1, Math.round(sampling.width)), h = Math.max(1, Math.round(sampling.height));
  const animation = {
    v: '5.7.4', fr: o.frameRate, ip: 0, op, w, h, nm: o.name, ddd: 0, assets: [],
    layers: [{
      // A layer shows for ip ≤ frame < op: it lasts one frame past the end, so that the last frame (op) shows too.
      ddd: 0, ind: 1, ty: 4, nm: o.name, sr: 1, ao: 0, bm: 0, ip: 0, op: op + 1, st: 0,
      ks: { o: still(100), r: still(0), p: still([0, 0, 0]), a: still([0, 0, 0]), s: still([100, 100, 100]) },
      shapes: groups,
    }],
    meta: { g: `shapeblend export: ${keyframes.length} keyframes, at most ${fixed(sampling.maxDeviationPx, 3)} px from the true frames` },
  };
  // JSON writes Infinity and NaN as null, which a Lottie player reads as 0 or fails on: refuse.
  const bad = nonFinite(animation, 'animation');
  if (bad) throw new ExportError('not-finite', bad, 'the Lottie value would not be a finite number (the options width or viewBox scale the document past what numbers hold)');
  return { animation, json: `${JSON.stringify(animation)}\n`, mapping: { x0: viewBox[0], y0: viewBox[1], scale }, sampling };
}

/** The path of the first number in `v` that is not finite, or null. */
function nonFinite(v: unknown, path: string): string | null {
  if (typeof v === 'number') return Number.isFinite(v) ? null : path;
  if (Array.isArray(v)) {
    for (let i = 0; i < v.length; i++) {
      const p = nonFinite(v[i], `${path}[${i}]`);
      if (p) return p;
    }
  } else if (typeof v === 'object' && v !== null) {
    for (const [k, x] of Object.entries(v)) {
      const p = nonFinite(x, `${path}.${k}`);
      if (p) return p;
    }
  }
  return null;
}
