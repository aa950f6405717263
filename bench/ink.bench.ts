// The ink judgement's cost and figures (npm run bench ink): judgeInk per frame on real toggles
// (@mdi/svg filled icons, Carbon line icons) at three resolutions, against analyzeBlend's
// crossing analysis of the same frames measured in the same run; the figures at each resolution
// show how little they move with it.
import { readFileSync } from 'node:fs';
import { analyzeBlend } from '../src/analyze/analyze-blend.js';
import { judgeInk } from '../src/analyze/ink.js';
import { blend } from '../src/blend/blend.js';
import { frameContours } from '../src/frame/frame-contours.js';
import { table, timeMs, writeResults } from './harness.js';

const paths = (file: string) => [...readFileSync(file, 'utf8').matchAll(/\sd="([^"]+)"/g)].map((m) => m[1]).join(' ');
const mdi = (n: string) => paths(`node_modules/@mdi/svg/svg/${n}.svg`);
const carbon = (n: string) => paths(`node_modules/@carbon/icons/svg/32/${n}.svg`);
const PAIRS: Array<[string, string, string]> = [
  ['mdi wifi-off → wifi', mdi('wifi-off'), mdi('wifi')],
  ['mdi bell-off → bell', mdi('bell-off'), mdi('bell')],
  ['mdi menu → close', mdi('menu'), mdi('close')],
  ['carbon locked → unlocked', carbon('locked'), carbon('unlocked')],
  ['carbon view → view--off', carbon('view'), carbon('view--off')],
];
const TIMES = Array.from({ length: 19 }, (_, k) => (k + 1) / 20);
const rows: Array<Array<string | number>> = [];
const results: Record<string, unknown> = {};
for (const [name, a, b] of PAIRS) {
  const doc = blend(a, b);
  const frames = new Map(TIMES.map((t) => [t, frameContours(doc, t)]));
  const from = frameContours(doc, 0), to = frameContours(doc, 1);
  const crossingsMs = timeMs(() => analyzeBlend(doc, { ink: false }), 9, 3);
  const withInkMs = timeMs(() => analyzeBlend(doc), 9, 3);
  for (const resolution of [256, 512, 1024]) {
    const run = () => judgeInk(from, to, (t) => frames.get(t)!, { fillRule: doc.fillRule, resolution });
    const ms = timeMs(run, 9, 3);
    // The line weight by 2·area/perimeter instead of the thickness: the guard's measure.
    const perimeterMs = timeMs(() => judgeInk(from, to, (t) => frames.get(t)!, { fillRule: doc.fillRule, resolution, lineWeight: 'perimeter' }), 9, 3);
    const j = run();
    const perFrameUs = (1000 * ms) / (TIMES.length + 2);
    rows.push([name, resolution, perFrameUs, ms, perimeterMs, resolution === 512 ? crossingsMs : '', resolution === 512 ? withInkMs : '',
      j.sharedApplies ? j.minSharedKept : 'n/a', j.lineLike ? j.maxWeightDrift : 'n/a', j.lineLike ? j.maxPerimeterWeightDrift : 'n/a', `${j.weightFrom.toFixed(2)} → ${j.weightTo.toFixed(2)}`]);
    (results[name] ??= {} as Record<string, unknown>) as Record<string, unknown>;
    (results[name] as Record<string, unknown>)[resolution] = { perFrameUs, judgementMs: ms, judgementByPerimeterMs: perimeterMs, maxPerimeterWeightDrift: j.maxPerimeterWeightDrift, minSharedKept: j.minSharedKept, maxWeightDrift: j.maxWeightDrift, weightFrom: j.weightFrom, weightTo: j.weightTo, lineLike: j.lineLike, sharedApplies: j.sharedApplies };
    if (resolution === 512) Object.assign(results[name] as object, { analyzeBlendMs: crossingsMs, analyzeBlendWithInkMs: withInkMs, chosen: doc.quality?.chosen ?? null });
  }
}
console.log('judgeInk on 19 frames and both ends (flattening included), blends from blend() with the guard.\n');
table(['pair', 'resolution', 'µs per frame', 'ms per judgement', 'ms, weight by 2·area/perimeter', 'analyzeBlend ms (ink: false)', 'analyzeBlend ms (with ink)', 'min shared kept', 'max weight drift (thickness)', 'max weight drift (2·area/perimeter)', 'weights (thickness)'], rows);
writeResults('ink', { times: TIMES, results });
