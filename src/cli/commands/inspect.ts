// `shapeblend inspect DOC.json`: what a blend document holds and how its frames look.
// Reference: docs/design.md §9.1; src/analyze (analyzeBlend).

import { analyzeBlend } from '../../analyze/index.js';
import type { BlendAnalysis } from '../../analyze/index.js';
import type { BlendDocumentV1, ContourPairV1, SplineV1, WorkV1 } from '../../format/types.js';
import { graphemes } from '../../text/graphemes.js';
import { integerFlag, parseCommandArgs, stringFlag, type Command, onePositional } from '../command.js';
import { writeStdout } from '../io.js';
import { readDocument } from '../read-document.js';
import { printUsage } from '../usage.js';

/** How a contour pair came about. */
/** 'still': a contour of the ink both ends share, laid still by the guard (design §6.8). */
export type PairEvent = 'matched' | 'vanishes' | 'appears' | 'still';

/** One contour pair as `inspect --json` reports it. */
export interface ContourReport {
  index: number;
  /** 'outline' for even depth, 'hole' for odd. */
  kind: 'outline' | 'hole';
  depth: number;
  closed: boolean;
  source: { from: number | null; to: number | null };
  /** matched: both ends real; vanishes: shrinks to a point at t = 1; appears: grows from a point. */
  event: PairEvent;
  knots: number;
  controlPoints: number;
  /** Non-empty knot spans of the domain (Bézier segments of a frame). */
  spans: number;
  path: ContourPairV1['path'];
  /** The part of the timeline in which it moves, [t0, t1] ([0, 1] when the document gives none). */
  time: [number, number];
  work: WorkV1;
}

/** Runs `inspect`; see `shapeblend inspect --help`. */
export const runInspect: Command = async (argv) => {
  const { values, positionals } = parseCommandArgs('inspect', argv, {
    json: { type: 'boolean' },
    frames: { type: 'string' },
  });
  if (values.help) {
    printUsage('inspect');
    return 0;
  }
  const file = onePositional('inspect', positionals, 'DOC.json');
  const frames = integerFlag('frames', stringFlag(values, 'frames'), 19, 1, 10000);
  const { doc, name } = await readDocument(file);
  const contours = doc.contours.map(contourReport);
  const quality = analyzeBlend(doc, { frames });
  if (values.json) {
    await writeStdout(`${JSON.stringify(jsonReport(name, doc, contours, quality), (_, v) => (typeof v === 'number' && !Number.isFinite(v) ? null : v), 2)}\n`);
  } else {
    await writeStdout(textReport(name, doc, contours, quality));
  }
  return 0;
};

function contourReport(c: ContourPairV1, index: number): ContourReport {
  const event: PairEvent = c.ink === 'shared' ? 'still' : c.source.from === null || isPoint(c.from) ? 'appears' : c.source.to === null || isPoint(c.to) ? 'vanishes' : 'matched';
  return {
    index, kind: c.depth % 2 === 0 ? 'outline' : 'hole', depth: c.depth, closed: c.closed,
    source: { from: c.source.from, to: c.source.to }, event,
    knots: c.from.knots.length, controlPoints: c.from.points.length / 2, spans: spanCount(c.from), path: c.path,
    time: c.time ? [c.time[0], c.time[1]] : [0, 1], work: c.work,
  };
}

function isPoint(s: SplineV1): boolean {
  for (let k = 2; k < s.points.length; k += 2) if (s.points[k] !== s.points[0] || s.points[k + 1] !== s.points[1]) return false;
  return true;
}

function spanCount(s: SplineV1): number {
  const n = s.points.length / 2;
  let spans = 0;
  for (let i = 3; i < n; i++) if (s.knots[i + 1] > s.knots[i]) spans++;
  return spans;
}

function jsonReport(name: string, doc: BlendDocumentV1, contours: ContourReport[], q: BlendAnalysis) {
  const count = (e: PairEvent) => contours.filter((c) => c.event === e).length;
  return {
    file: name, format: doc.format, version: doc.version, generator: doc.generator, fillRule: doc.fillRule,
    options: doc.options, work: doc.work, guard: doc.quality ?? null, text: doc.text ?? null,
    counts: { pairs: contours.length, matched: count('matched'), vanishes: count('vanishes'), appears: count('appears'), still: count('still') },
    contours,
    quality: {
      frames: q.frames.length, clean: q.clean, endsClean: q.endsClean,
      selfCrossingFrames: q.selfCrossingFrames, mutualCrossingFrames: q.mutualCrossingFrames,
      selfCrossings: q.selfCrossings, mutualCrossings: q.mutualCrossings, firstCrossing: q.firstCrossing,
      fillRule: q.fillRule, overlapFrames: q.overlapFrames, overlaps: q.overlaps,
      minAreaRatio: q.minAreaRatio, minAreaRatioAt: q.minAreaRatioAt, areaFrom: q.areaFrom, areaTo: q.areaTo,
      holesKeepWinding: q.holesKeepWinding, flips: q.flips, firstFlip: q.firstFlip, tolerance: q.tolerance,
      ink: q.ink && {
        fillRule: q.ink.fillRule, resolution: q.ink.resolution, cell: q.ink.cell, areaFrom: q.ink.areaFrom, areaTo: q.ink.areaTo,
        sharedArea: q.ink.sharedArea, sharedApplies: q.ink.sharedApplies, minSharedKept: q.ink.minSharedKept, minSharedKeptAt: q.ink.minSharedKeptAt,
        lineLike: q.ink.lineLike, weightFrom: q.ink.weightFrom, weightTo: q.ink.weightTo, maxWeightDrift: q.ink.maxWeightDrift, maxWeightDriftAt: q.ink.maxWeightDriftAt,
        countersArea: q.ink.countersArea, countersApply: q.ink.countersApply, minCountersKept: q.ink.minCountersKept, minCountersKeptAt: q.ink.minCountersKeptAt,
      },
      perFrame: q.frames.map((f, k) => ({
        t: f.t, clean: f.clean, selfCrossings: f.selfCrossings, mutualCrossings: f.mutualCrossings, overlaps: f.overlaps, areaRatio: f.areaRatio, flipped: f.flipped,
        sharedKept: q.ink?.frames[k].sharedKept ?? null, weight: q.ink?.frames[k].weight ?? null, weightDrift: q.ink?.frames[k].weightDrift ?? null,
        countersKept: q.ink?.frames[k].countersKept ?? null,
      })),
    },
  };
}

const num = (x: number, digits = 4) => (Number.isFinite(x) ? String(Number(x.toPrecision(digits))) : 'n/a');
const t2 = (t: number) => (Number.isFinite(t) ? t.toFixed(t * 100 === Math.round(t * 100) ? 2 : 3) : 'n/a');

function workText(w: WorkV1): string {
  return `${num(w.total)} = stretch ${num(w.stretch)} + bend ${num(w.bend)} + kink ${num(w.kink)} + travel ${num(w.travel)}`;
}

/** What the core's quality guard did, from the document's `quality` record. */
function guardText(doc: BlendDocumentV1): string {
  if (doc.options.guard === false) return 'off';
  const q = doc.quality;
  if (!q) return 'not run (the ends themselves cross)';
  const verdict = (clean: boolean, ratio: number | null) => `${clean ? 'clean' : 'not clean'}, least area ${ratio === null ? 'n/a' : num(ratio, 3)}`;
  if (q.tried.length === 0) return `the least-work blend passed (${verdict(q.clean, q.minAreaRatio)})`;
  const tried = q.tried.map((t) => `${t.change} (${verdict(t.clean, t.minAreaRatio)})`).join('; ');
  return q.chosen === null ? `no alternative passed, kept the least-work blend; tried ${tried}` : `kept "${q.chosen}"; tried ${tried}`;
}

/** A text blend's texts and letter pairs in one line: `"Hello" → "World", by position: H→W e→o …`. */
function textLine(t: NonNullable<BlendDocumentV1['text']>): string {
  const [a, b] = [graphemes(t.from), graphemes(t.to)];
  // A space is shown as ␣ so that the pairs stay apart; a letter without a partner as ∅.
  const shown = (letters: string[], i: number | null) => (i === null ? '∅' : letters[i] === undefined ? '?' : /^\s+$/u.test(letters[i]) ? '␣' : letters[i]);
  const pairs = t.letters.map((p) => `${shown(a, p.from)}→${shown(b, p.to)}`).join(' ');
  return `${JSON.stringify(t.from)} → ${JSON.stringify(t.to)}, ${t.pairing === 'lcs' ? 'by longest common subsequence' : 'by position'}: ${pairs}`;
}

function textReport(name: string, doc: BlendDocumentV1, contours: ContourReport[], q: BlendAnalysis): string {
  const o = doc.options;
  const lines: string[] = [];
  lines.push(`${name}: format ${doc.format} ${doc.version}, written by ${doc.generator}, fill rule ${doc.fillRule}`);
  lines.push(`options: stretch ${o.stretch}, bend ${o.bend}, kink ${o.kink}, kinkExponent ${o.kinkExponent}, travel ${o.travel}, softKnots ${o.softKnots}, maxRun ${o.maxRun}, band ${o.band ?? 'none'}, path ${o.path}, precision ${o.precision}, vanishSpan ${o.vanishSpan ?? 1}, lean ${o.lean ?? 0}, anchors ${o.anchors.length ? o.anchors.map((a) => `(${a.from.join(',')})→(${a.to.join(',')})`).join(' ') : 'none'}`);
  lines.push(`work: ${workText(doc.work)}`);
  lines.push(`guard: ${guardText(doc)}`);
  if (doc.text) lines.push(`text: ${textLine(doc.text)}`);
  const count = (e: PairEvent) => contours.filter((c) => c.event === e).length;
  lines.push('');
  const still = count('still');
  lines.push(`contours: ${contours.length} pair${contours.length === 1 ? '' : 's'} (${count('matched')} matched, ${count('vanishes')} vanish, ${count('appears')} appear${still > 0 ? `, ${still} still: ink both ends paint` : ''})`);
  const intrinsic = contours.filter((c) => c.path === 'intrinsic').length;
  if (intrinsic > 0) {
    const asked = o.path === 'intrinsic' ? 'as options.path asks' : `options.path is ${o.path}: the quality guard chose it`;
    lines.push(`vertex paths: ${intrinsic} of ${contours.length} contour${contours.length === 1 ? '' : 's'} intrinsic (${asked}); a player needs option intrinsic from shapeblend/player/intrinsic`);
  }
  const header = ['#', 'kind', 'depth', 'closed', 'from → to', 'event', 'path', 'time', 'knots', 'points', 'spans', 'work'];
  const rows = contours.map((c) => [
    String(c.index), c.kind, String(c.depth), c.closed ? 'closed' : 'open',
    `${c.source.from ?? '·'} → ${c.source.to ?? '·'}`, c.event, c.path, `${c.time[0]}–${c.time[1]}`, String(c.knots), String(c.controlPoints), String(c.spans), workText(c.work),
  ]);
  const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const fmt = (r: string[]) => `  ${r.map((x, i) => (i === r.length - 1 ? x : x.padEnd(widths[i]))).join('  ')}`.trimEnd();
  lines.push(fmt(header));
  for (const r of rows) lines.push(fmt(r));
  lines.push('');
  const first = q.frames[0]?.t, last = q.frames[q.frames.length - 1]?.t;
  lines.push(`quality: ${q.frames.length} frame${q.frames.length === 1 ? '' : 's'}, t = ${t2(first)} … ${t2(last)}, resolution ${num(q.tolerance, 3)} units${intrinsic > 0 ? `, each contour on its own vertex path (${intrinsic} intrinsic, ${contours.length - intrinsic} linear)` : ''}`);
  const judged = q.fillRule === 'nonzero' ? 'judged under nonzero: outlines may overlap' : doc.stroke ? 'judged strictly: stroked lines show every crossing' : 'judged under evenodd: every crossing counts';
  const overlapText = q.overlaps > 0 ? `; outlines overlap in ${q.overlapFrames} frame${q.overlapFrames === 1 ? '' : 's'} (${q.overlaps} crossings of their union: no defect)` : '';
  const crossings = q.clean
    ? `yes: no contour crosses itself or another (${judged})${overlapText}`
    : `no: ${q.selfCrossingFrames} frame${q.selfCrossingFrames === 1 ? '' : 's'} with self-crossings (${q.selfCrossings}), ${q.mutualCrossingFrames} with crossings between contours (${q.mutualCrossings}) (${judged})${overlapText}`;
  lines.push(`  clean:            ${crossings}${q.endsClean ? '' : ' — the ends themselves have crossings'}`);
  if (q.firstCrossing) {
    const c = q.firstCrossing;
    const who = c.kind === 'self' ? `contour ${c.contours[0]} crosses itself` : `contours ${c.contours[0]} and ${c.contours[1]} cross`;
    lines.push(`  first crossing:   ${who} at t = ${t2(c.t)} near (${num(c.point[0], 6)}, ${num(c.point[1], 6)})`);
  }
  lines.push(`  smallest area:    ${num(q.minAreaRatio, 3)} of the smaller end's${Number.isFinite(q.minAreaRatioAt) ? ` at t = ${t2(q.minAreaRatioAt)}` : ''} (ends: ${num(q.areaFrom, 6)}, ${num(q.areaTo, 6)})`);
  lines.push(`  holes stay holes: ${q.holesKeepWinding ? 'yes' : `no: ${q.flips} flipped contour-frames${q.firstFlip ? `, first contour ${q.firstFlip.contour} at t = ${t2(q.firstFlip.t)}` : ''}`}`);
  const ink = q.ink;
  if (ink) {
    const pct = (x: number) => `${num(100 * x, 3)} %`;
    lines.push(`  shared ink:       ${ink.sharedApplies
      ? `${pct(ink.minSharedKept)} kept at least, at t = ${t2(ink.minSharedKeptAt)} (of ${num(ink.sharedArea, 4)} units² both ends paint${doc.stroke ? ', stroked' : ''})`
      : `n/a: the ends share ${num(ink.sharedArea, 3)} units², too little to judge`}`);
    lines.push(`  line weight:      ${ink.lineLike
      ? `drifts at most ${pct(ink.maxWeightDrift)} from the ends' ${num(ink.weightFrom, 3)} → ${num(ink.weightTo, 3)}, at t = ${t2(ink.maxWeightDriftAt)}`
      : `n/a: the ends are not line-like (weights ${num(ink.weightFrom, 3)}, ${num(ink.weightTo, 3)})`}`);
    lines.push(`  counters:         ${ink.countersApply
      ? `${pct(ink.minCountersKept)} left open at least, at t = ${t2(ink.minCountersKeptAt)} (of ${num(ink.countersArea, 4)} units² both ends enclose)`
      : `n/a: the ends enclose ${num(ink.countersArea, 3)} units² in common, too little to judge`}`);
  }
  return `${lines.join('\n')}\n`;
}
