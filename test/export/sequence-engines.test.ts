// Sequences (blendSequence) exported and played by real engines outside a browser, against the
// sequence player (sequencePathAt) with the same per-step timing: React Native Skia's keyframes
// read and interpolated by Skia itself (CanvasKit in Node: MakeFromSVGString, and
// MakeFromPathInterpolation as usePathInterpolation calls it), and the AnimatedVectorDrawable's
// animators evaluated as Android's AnimatorSet plays them, drawn through vector-drawable-svg. At
// keyframes within 0.002 units, between them and beside every junction within 0.25 px, the
// junction keyframe and the two sides of every junction the same ink within 0.25 px, and a
// stroke sequence's slots shown exactly where the player draws them (sequence-check.ts says how
// drawings are compared). Two filled sequences and a stroke one, each of unequal steps.
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { XMLSerializer } from '@xmldom/xmldom';
import type { CanvasKit, Path as CkPath } from 'canvaskit-wasm';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { partsOf } from '../../src/export/paint.js';
import { toSkia } from '../../src/export/skia.js';
import { toAnimatedVectorDrawable } from '../../src/export/vector-drawable.js';
import { hiddenIntervals } from '../../src/export/timeline.js';
import { drawnBySvg, interpolatePath, parseXmlStrict, timeline, valueAt, type Timed, type XElement } from './android-xml-check.js';
import { easings, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { sequencePlace } from '../../src/player/sequence.js';
import { subpaths, type Subpath } from './path-compare.js';
import { cases, checkEngine, checkTimes, dataOf, distanceToPlayer, inkDistance, junctions, measured, playerDrawing, switchesOf, type When } from './sequence-check.js';

const BIN = resolve(import.meta.dirname, '../../node_modules/canvaskit-wasm/bin');
let CK: CanvasKit;
beforeAll(async () => {
  const init = createRequire(import.meta.url)(join(BIN, 'canvaskit.js')) as (o: { locateFile: (f: string) => string }) => Promise<CanvasKit>;
  CK = await init({ locateFile: (f) => join(BIN, f) });
}, 60_000);

afterAll(() => {
  // SEQUENCE_REPORT=1 npx vitest run test/export/sequence-engines.test.ts prints the largest deviations.
  if (process.env.SEQUENCE_REPORT) console.log(JSON.stringify(measured, null, 1));
});

/** A Skia path's points as subpaths (M, C and Z only). */
function readSkia(p: CkPath): Subpath[] {
  const cmds = p.toCmds();
  const out: Subpath[] = [];
  for (let i = 0; i < cmds.length;) {
    const v = cmds[i++];
    if (v === CK.MOVE_VERB) {
      out.push({ pts: [cmds[i], cmds[i + 1]], closed: false });
      i += 2;
    } else if (v === CK.CUBIC_VERB) {
      out[out.length - 1].pts.push(...cmds.slice(i, i + 6));
      i += 6;
    } else if (v === CK.CLOSE_VERB) out[out.length - 1].closed = true;
    else throw new Error(`unexpected Skia verb ${v}`);
  }
  // Through the same parser as the player's path data (it drops a closing line written as a cubic).
  return subpaths(dataOf(out));
}

/** Whether part `visible` pairs [a₀, b₀, a₁, b₁, …] show at s (aₖ < s < bₖ). */
const shownAt = (pairs: number[], s: number) => pairs.some((a, k) => k % 2 === 0 && a < s && s < pairs[k + 1]);

describe('sequences in Skia (CanvasKit), against the sequence player', () => {
  for (const c of cases()) {
    test(`${c.name}: keyframes at the player's frames, Skia's interpolation within 0.25 px, no jump at the junctions`, () => {
      const r = toSkia(c.seq, { steps: c.steps, width: c.width });
      const { times, paths, visible, sampling } = r;
      expect(junctions(sampling)).toHaveLength(c.seq.steps.length - 1);
      const skia = paths.map((part) => part.map((d) => {
        const p = CK.Path.MakeFromSVGString(d);
        if (!p) throw new Error(`Skia refused ${d.slice(0, 60)}`);
        return p;
      }));
      try {
        // What the app draws at s, as usePathInterpolation does: the keyframe itself, or between
        // keyframes k and k + 1 the later interpolated with the earlier at the share of the way.
        const draw = (s: number) => skia.flatMap((part, i) => {
          if (!shownAt(visible[i], s)) return [];
          let k = times.findIndex((x, m) => x <= s && (m === times.length - 1 || s < times[m + 1]));
          if (k === times.length - 1) return readSkia(part[k]);
          const w = (s - times[k]) / (times[k + 1] - times[k]);
          if (w === 0) return readSkia(part[k]);
          const p = CK.Path.MakeFromPathInterpolation(part[k + 1], part[k], w);
          if (!p) throw new Error(`Skia found part ${i} not interpolatable at keyframe ${k}`);
          try {
            return readSkia(p);
          } finally {
            p.delete();
          }
        });
        checkEngine(`Skia: ${c.name}`, c, sampling, draw, checkTimes(sampling), switchesOf(sampling));
      } finally {
        skia.flat().forEach((p) => p.delete());
      }
    });
  }

  test('a stroke sequence\'s slot unused by a middle step is hidden for that whole step, in one pair per visible stretch', () => {
    const c = cases()[2];
    const r = toSkia(c.seq, { steps: c.steps });
    const h = r.sampling.hidden.map(hiddenIntervals);
    // Steps: [0, 1/3], [1/3, 1/2], [1/2, 1] of the run (500, 250, 750 ms). Step 1 draws one stroke only.
    // (Hidden from the step's first keyframe, JUNCTION after the junction, where the step before
    // shows the slot: at the junction itself an engine draws that step's last keyframe.)
    const slot = h.findIndex((list) => list.some(([a, b]) => a <= 1 / 3 + 2e-6 && b >= 0.5 - 1e-12 && a > 0 && b < 1));
    expect(slot).toBeGreaterThanOrEqual(0);
    expect(r.visible[slot].length).toBe(4); // drawn before and after the middle step
    for (const s of [0.34, 0.4, 0.49]) expect(shownAt(r.visible[slot], s)).toBe(false);
    // The player draws one stroke in the middle step, two before it and at the end.
    expect(playerDrawing(c, 0.4)).toHaveLength(1);
    expect(playerDrawing(c, 0.05).length).toBeGreaterThan(1);
    expect(playerDrawing(c, 0.99).length).toBeGreaterThan(1);
    expect(shownAt(r.visible[slot], 0.05) && shownAt(r.visible[slot], 0.99)).toBe(true);
  });
});

/** The <vector> of an AVD with each named path's attributes set to `values`, as a VectorDrawable of its own. */
function vectorWith(avd: XElement, values: Map<string, Record<string, string>>): string {
  const vector = avd.getElementsByTagName('vector')[0].cloneNode(true) as XElement;
  for (const p of Array.from(vector.getElementsByTagName('path') as unknown as ArrayLike<XElement>)) {
    for (const [a, v] of Object.entries(values.get(p.getAttribute('android:name')!) ?? {})) p.setAttribute(`android:${a}`, v);
  }
  return new XMLSerializer().serializeToString(vector as never);
}

/** Every target's animators, by name. */
function targetsOf(avd: XElement): Map<string, Timed[]> {
  const out = new Map<string, Timed[]>();
  for (const t of Array.from(avd.getElementsByTagName('target') as unknown as ArrayLike<XElement>)) {
    const a = Array.from(t.childNodes as unknown as ArrayLike<XElement>).find((n) => n.nodeType === 1)!;
    const animation = Array.from(a.childNodes as unknown as ArrayLike<XElement>).find((n) => n.nodeType === 1)!;
    out.set(t.getAttribute('android:name')!, timeline(animation).animators);
  }
  return out;
}

describe('sequences as AnimatedVectorDrawables (Android\'s animators, drawn by vector-drawable-svg), against the sequence player', () => {
  for (const c of cases()) {
    test(`${c.name}: at every keyframe, between them and beside the junctions the player's frame within 0.25 px, no jump`, () => {
      const r = toAnimatedVectorDrawable(c.seq, { steps: c.steps, width: c.width, iterations: 1 });
      const s = r.sampling;
      const D = c.steps.reduce((a, x) => a + x.duration, 0);
      expect(r.totalMs).toBe(D);
      const avd = parseXmlStrict(r.xml).documentElement as unknown as XElement;
      const targets = targetsOf(avd);
      const [vx, vy] = s.viewBox;
      // What Android draws at run progress x: every animated value at x·D ms, the paths with an alpha above 0, in document units.
      const draw = (x: number) => {
        const values = new Map<string, Record<string, string>>();
        for (const [name, animators] of targets) {
          const rec: Record<string, string> = {};
          for (const property of ['pathData', 'strokeWidth', 'strokeAlpha']) {
            const v = valueAt(animators, property, x * D);
            if (v) rec[property] = property === 'pathData' ? interpolatePath(v.from, v.to, v.f) : String(Number(v.from) + (Number(v.to) - Number(v.from)) * v.f);
          }
          values.set(name, rec);
        }
        return drawnBySvg(vectorWith(avd, values)).paths.filter((p) => p.opacity !== 0)
          .flatMap((p) => p.subpaths).map((p) => ({ ...p, pts: p.pts.map((v, m) => v / s.scale + (m % 2 ? vy : vx)) }));
      };
      // Android's timeline is in whole milliseconds: every keyframe at its rounded time (drawn
      // there exactly), halfway between, and a junction J (both its keyframes at one rounded
      // millisecond) checked 1 ms and 3 ms before and after it, whichever way it was rounded.
      const ms = (x: number) => Math.round(x * D) / D;
      const keys = s.keyframes.map((k) => k.s);
      const js = junctions(s);
      const at: When[] = [];
      // Keyframes that share their millisecond with a neighbour are not drawn on their own there
      // (Android runs a 0 ms animator): those are left to the checks around them.
      const alone = (i: number) => (i === 0 || ms(keys[i - 1]) !== ms(keys[i])) && (i === keys.length - 1 || ms(keys[i + 1]) !== ms(keys[i]));
      keys.forEach((x, i) => {
        if (js.includes(x)) at.push({ s: ms(x), kind: 'junction-key' });
        else if (alone(i)) at.push({ s: x, kind: 'key' });
        // Halfway in Android's own (rounded) times: the point between two keyframes it interpolates.
        if (i > 0 && !js.includes(keys[i - 1])) at.push({ s: (ms(keys[i - 1]) + ms(x)) / 2, kind: 'between' });
      });
      for (const j of js) for (const d of [-3, -1, 1, 3]) at.push({ s: ms(j) + d / D, kind: 'junction' });
      // A keyframe is drawn exactly only at its rounded millisecond: there, compare with the player's frame at the keyframe's own time.
      // Visibility switches at whole milliseconds too: the count of shown strokes is not checked within 1 ms of one.
      checkEngine(`AVD: ${c.name}`, c, s, (x) => draw(keys.includes(x) ? ms(x) : x), at, switchesOf(s), 1 / D);
    });
  }
});

describe('what the checks rest on', () => {
  test('an eased step refined near its start (keyframes within JUNCTION of the junction) is exported, not refused as too short', () => {
    // weather-cloudy's step eased out: its sampling has keyframes 0 and 5.6e-17 (a contour's
    // break) and refines near 0; mapped onto the run they fell on the junction's own keyframe.
    const c = cases()[0];
    const r = toSkia(c.seq, { steps: c.steps });
    for (let i = 1; i < r.times.length; i++) expect(r.times[i]).toBeGreaterThan(r.times[i - 1]);
    expect(junctions(r.sampling)).toHaveLength(2);
  });

  test('the comparisons can fail: a drawing moved by 0.5 px is outside both bounds (by ink and point by point)', () => {
    const c = cases()[0];
    const s = toSkia(c.seq, { steps: c.steps }).sampling;
    const [j] = junctions(s);
    const px = (d: Subpath[], dx = 0) => d.map((p) => ({ ...p, pts: p.pts.map((v, m) => (m % 2 ? v - s.viewBox[1] : v - s.viewBox[0] + dx) * s.scale) }));
    const before = playerDrawing(c, j - 1e-4);
    expect(inkDistance(px(before), px(before, 0.5), s.width, s.height, { fillRule: 'nonzero' })).toBeGreaterThan(0.4);
    expect(distanceToPlayer(before, px(before, 0.5).map((p) => ({ ...p, pts: p.pts.map((v, m) => v / s.scale + s.viewBox[m % 2]) })))).toBeGreaterThan(0.4);
  });
});

describe('stroke sequences: the visibility of every slot', () => {
  test('a stroke sequence is exported (it was refused), each slot hidden exactly where the sequence player draws nothing of it, at 3,001 times', () => {
    const c = cases()[2];
    const { sampling } = toSkia(c.seq, { steps: c.steps });
    const timing = { durations: c.steps.map((x) => x.duration), easings: c.steps.map((x) => easings[x.easing]) };
    // The slots as sampleSequence fills them: a step's closed contours in order, then its open ones after every closed slot.
    const nClosed = sampling.closed.filter(Boolean).length;
    const slotOf = (step: number, j: number) => {
      const cs = c.seq.steps[step].contours;
      const closed = cs[j].closed;
      const k = cs.slice(0, j).filter((x) => x.closed === closed).length;
      return closed ? k : nClosed + k;
    };
    const hidden = sampling.hidden.map(hiddenIntervals);
    const switches = hidden.flat(2);
    let hiddenSomewhere = 0;
    for (let q = 0; q <= 3000; q++) {
      const s = q / 3000;
      if (switches.some((x) => Math.abs(x - s) < 1e-9)) continue; // the switch itself: either side
      const { step, t } = sequencePlace(c.seq, s, timing);
      const drawn = new Set<number>();
      c.seq.steps[step].contours.forEach((contour, j) => {
        if (pathAt({ ...c.seq.steps[step], contours: [contour] }, t, { intrinsic }) !== '') drawn.add(slotOf(step, j));
      });
      hidden.forEach((list, at) => {
        const isHidden = list.some(([a, b]) => a <= s && s <= b);
        if (isHidden) hiddenSomewhere++;
        expect(isHidden, `slot ${at} at s = ${s} (step ${step}, t = ${t})`).toBe(!drawn.has(at));
      });
    }
    expect(hiddenSomewhere).toBeGreaterThan(1000);
    // A filled sequence has no visibility track (its unused slots are points of no area).
    expect(toSkia(cases()[0].seq, { steps: cases()[0].steps }).sampling.hidden.every((h) => h.until === null && h.from === null && !h.intervals)).toBe(true);
  });
});
