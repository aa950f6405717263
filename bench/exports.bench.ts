// The exports over whole corpora (npm run bench exports; issue 22's "done when"): every glyph
// pair of Courier Prime → Tinos (62) and every icon-set pair (held-out, fresh and tune; filled
// and stroked) blended, then exported to CSS, SMIL, Lottie, the Android AVD and React Native
// Skia, and three-step sequences of them. For each export: one command structure in every
// keyframe (the Android rule, canMorph, on the AVD's pathData; Skia's verb and point counts via
// CanvasKit's MakeFromSVGString, and that MakeFromPathInterpolation accepts every neighbouring
// pair), the sampler's measured deviation against the tolerance (0.25 px), and the time per
// export against the blend's own time in the same run. CanvasKit is Google's Skia for JavaScript.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import type { CanvasKit } from 'canvaskit-wasm';
import { blend } from '../src/blend/blend.js';
import { blendSequence } from '../src/blend/blend-sequence.js';
import { toAnimatedVectorDrawable, toCssKeyframes, toLottie, toSkia, toSmil } from '../src/export/index.js';
import type { BlendDocumentV1, BlendSequenceV1 } from '../src/format/types.js';
import { readSvg } from '../src/cli/input/read-svg.js';
import { canMorph } from '../test/export/android-xml-check.js';
import { GLYPH_PAIRS } from './corpus.js';
import { BOX, FILLED_PAIRS, STROKE_PAIRS, isLoaded, loadIcon } from './icon-sets.js';
import { table, writeResults } from './harness.js';

const BIN = resolve('node_modules/canvaskit-wasm/bin');
const init = createRequire(import.meta.url)(resolve(BIN, 'canvaskit.js')) as (o: { locateFile: (f: string) => string }) => Promise<CanvasKit>;
const CK = await init({ locateFile: (f: string) => resolve(BIN, f) });

interface Input { name: string; kind: string; make: () => BlendDocumentV1 | BlendSequenceV1 }
const strokeOf = (f: string) => {
  const r = readSvg(readFileSync(resolve('node_modules', f), 'utf8'), f);
  return r.paint === 'stroke' && r.stroke && r.viewBox ? { ...r.stroke, width: (r.stroke.width * BOX) / Math.max(r.viewBox[2], r.viewBox[3]) } : null;
};
const inputs: Input[] = [];
for (const g of GLYPH_PAIRS) inputs.push({ name: `glyph ${g.name}`, kind: 'glyph', make: () => blend(g.from, g.to) });
for (const p of [...FILLED_PAIRS, ...STROKE_PAIRS]) {
  const a = loadIcon(p.from), b = loadIcon(p.to);
  if (!isLoaded(a) || !isLoaded(b)) continue;
  const sa = strokeOf(p.from), sb = strokeOf(p.to);
  const stroke = a.paint === 'stroke' && sa && sb ? { width: [sa.width, sb.width] as [number, number], cap: sa.cap, join: sa.join } : undefined;
  inputs.push({ name: `${p.from} → ${p.to}`, kind: stroke ? 'stroked icon' : 'filled icon', make: () => blend(a.d, b.d, stroke ? { paint: 'stroke', stroke } : {}) });
}
// Sequences: three glyphs of one word each, in a loop.
for (const w of ['abc', 'SEQ', '123', 'Rgx']) {
  const ds = [...w].map((c) => GLYPH_PAIRS.find((g) => g.name === c)!.to);
  inputs.push({ name: `sequence Tinos ${w.split('').join(' → ')} → ${w[0]}`, kind: 'sequence', make: () => blendSequence(ds, { loop: true }) });
}

/** The command letters and number counts of SVG path data, as one string (a command structure). */
const structure = (d: string) => (d.match(/[MCZ]|[^MCZ]+/g) ?? []).map((t) => (/^[MCZ]$/.test(t) ? t : String(t.trim().split(/[\s,]+/).length))).join('');
const skiaShape = (d: string) => {
  const p = CK.Path.MakeFromSVGString(d);
  if (!p) return null;
  const cmds = p.toCmds();
  p.delete();
  return `${cmds.length}`;
};

/** Each Lottie path shape's keyframes, one structure string per keyframe (vertex count, closed). */
function lottieShapes(animation: unknown): string[][] {
  const out: string[][] = [];
  const visit = (x: unknown): void => {
    if (Array.isArray(x)) return x.forEach(visit);
    if (typeof x !== 'object' || x === null) return;
    const o = x as Record<string, unknown>;
    if (o.ty === 'sh') {
      const ks = o.ks as { a: number; k: unknown };
      const keys = ks.a === 1 ? (ks.k as Array<{ s: Array<{ v: unknown[]; c: boolean }> }>).map((k) => k.s[0]) : [ks.k as { v: unknown[]; c: boolean }];
      out.push(keys.map((k) => `${k.v.length}${k.c ? 'c' : ''}`));
      return;
    }
    Object.values(o).forEach(visit);
  };
  visit(animation);
  return out;
}

interface Row { kind: string; engine: string; exports: number; failed: number; oneStructure: number; withinTolerance: number; worstPx: number; ms: number[] }
const rows = new Map<string, Row>();
const row = (kind: string, engine: string): Row => {
  const k = `${kind}|${engine}`;
  if (!rows.has(k)) rows.set(k, { kind, engine, exports: 0, failed: 0, oneStructure: 0, withinTolerance: 0, worstPx: 0, ms: [] });
  return rows.get(k)!;
};
const failures: string[] = [];
const blendMs: number[] = [];

for (const input of inputs) {
  let doc: BlendDocumentV1 | BlendSequenceV1;
  const t0 = performance.now();
  try {
    doc = input.make();
  } catch (e) {
    failures.push(`${input.name}: blend: ${(e as Error).message}`);
    continue;
  }
  blendMs.push(performance.now() - t0);
  const engines: Array<[string, () => { paths: string[][]; px: number; skia?: boolean; android?: boolean }]> = [
    // One @keyframes block per path (a stroke document has one path per contour, and a
    // visibility block per hidden one, which holds no path data).
    ['css', () => { const r = toCssKeyframes(doc); return { paths: r.css.split('@keyframes ').slice(1).map((b) => [...b.matchAll(/d: path\("([^"]*)"\)/g)].map((m) => m[1])).filter((p) => p.length > 0), px: r.sampling.maxDeviationPx }; }],
    ['smil', () => { const r = toSmil(doc); return { paths: [...r.svg.matchAll(/attributeName="d"[^>]*values="([^"]*)"/g)].map((m) => m[1].split(';')), px: r.sampling.maxDeviationPx }; }],
    // Every shape's keyframes (ks.k[].s[0]: vertices v, closed c) as path-like structures.
    ['lottie', () => { const r = toLottie(doc); return { paths: lottieShapes(JSON.parse(r.json)), px: r.sampling.maxDeviationPx }; }],
    // One <target> per path: its animators' values morph into each other.
    ['avd', () => { const r = toAnimatedVectorDrawable(doc); return { paths: r.xml.split('<target ').slice(1).map((b) => [...b.matchAll(/android:(?:valueFrom|valueTo)="([^"]*)"/g)].map((m) => m[1]).filter((d) => /^M/.test(d))), px: r.sampling.maxDeviationPx, android: true }; }],
    ['skia', () => { const r = toSkia(doc); return { paths: r.paths, px: r.sampling.maxDeviationPx, skia: true }; }],
  ];
  for (const [engine, run] of engines) {
    const r = row(input.kind, engine);
    r.exports++;
    const t1 = performance.now();
    let out;
    try {
      out = run();
    } catch (e) {
      r.failed++;
      failures.push(`${input.name}: ${engine}: ${(e as Error).message}`);
      continue;
    }
    r.ms.push(performance.now() - t1);
    r.worstPx = Math.max(r.worstPx, out.px);
    if (out.px <= 0.25 * 1.0001) r.withinTolerance++;
    // Nothing read back is no evidence of one structure.
    let one = out.paths.length > 0 && out.paths.every((p) => p.length > 0);
    for (const part of out.paths) {
      if (out.android) {
        // Android's own rule, between the drawable's path and every animator value.
        if (!part.every((d) => canMorph(part[0], d))) one = false;
      } else if (out.skia) {
        const shapes = part.map(skiaShape);
        if (shapes.some((s) => s === null) || new Set(shapes).size !== 1) one = false;
        for (let k = 0; one && k + 1 < part.length; k++) {
          const a = CK.Path.MakeFromSVGString(part[k])!, b = CK.Path.MakeFromSVGString(part[k + 1])!;
          const m = CK.Path.MakeFromPathInterpolation(b, a, 0.5);
          if (!m) one = false;
          m?.delete(); a.delete(); b.delete();
        }
      } else if (engine === 'lottie') {
        if (new Set(part).size !== 1) one = false;
      } else if (new Set(part.map(structure)).size !== 1) one = false;
    }
    if (one) r.oneStructure++;
    else failures.push(`${input.name}: ${engine}: keyframes of more than one command structure`);
  }
}

const median = (v: number[]) => (v.length ? [...v].sort((a, b) => a - b)[v.length >> 1] : NaN);
const mb = median(blendMs);
console.log(`${inputs.length} inputs (${GLYPH_PAIRS.length} glyph pairs, ${FILLED_PAIRS.length + STROKE_PAIRS.length} icon-set pairs listed, 4 sequences); blend() median ${mb.toFixed(1)} ms in this run.\n`);
const all = [...rows.values()].sort((a, b) => a.kind.localeCompare(b.kind) || a.engine.localeCompare(b.engine));
table(['inputs', 'engine', 'exports', 'failed', 'one command structure', 'within 0.25 px', 'worst px', 'median ms', 'median ÷ blend() median'], all.map((r) => [
  r.kind, r.engine, r.exports, r.failed, `${r.oneStructure}/${r.exports - r.failed}`, `${r.withinTolerance}/${r.exports - r.failed}`, r.worstPx.toFixed(3), median(r.ms).toFixed(1), `${(median(r.ms) / mb).toFixed(2)}×`,
]));
if (failures.length) console.log(`\nFailures (${failures.length}):\n${failures.slice(0, 40).map((f) => `- ${f}`).join('\n')}`);
writeResults('exports', { inputs: inputs.length, blendMedianMs: mb, rows: all.map(({ ms, ...r }) => ({ ...r, medianMs: median(ms) })), failures });
