// Text blends (src/text): layout against the fonts' own advances and kerning read another way,
// ends that are exactly the laid-out texts (raster oracle), letters solved as single glyphs are,
// frames that are the letters' frames moved, surplus letters that shrink in place, the contact
// bound, the document record, sequences and typed errors.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import * as fontkit from 'fontkit';
import opentype from 'opentype.js';
import { beforeAll, describe, expect, test } from 'vitest';
import { analyzeBlend } from '../../src/analyze/analyze-blend.js';
import { analyzeFrame } from '../../src/analyze/analyze-frame.js';
import { blend } from '../../src/blend/blend.js';
import { readGlyph, unwrapFont } from '../../src/cli/input/read-glyph.js';
import { decodeDocument } from '../../src/format/decode.js';
import { FormatError } from '../../src/format/format-error.js';
import { roundNumber } from '../../src/format/round-number.js';
import type { BlendDocumentV1, ContourPairV1 } from '../../src/format/types.js';
import { frameContours, localTime, splineAt } from '../../src/frame/frame-contours.js';
import type { CubicContour } from '../../src/shape/types.js';
import { parsePath } from '../../src/svg/parse-path.js';
import { contactTimes, lettersMayMeet } from '../../src/text/letter-contact.js';
import {
  blendText, blendTextSequence, blendTextSolved, letterJobs, MAX_TEXT_LETTERS, shapeFromText, solveLetter, TextError, type TextShape,
} from '../../src/text/node.js';
import { rasterDifference } from '../helpers/raster.js';
import { pathAt } from '../../src/player/index.js';
import { decodeDrawable } from '../../src/player/decode.js';

const fontFile = (family: string, ext = 'woff2') => resolve(process.cwd(), `node_modules/@fontsource/${family}/files/${family}-latin-400-normal.${ext}`);
const bytes = (family: string, ext = 'woff2') => new Uint8Array(readFileSync(fontFile(family, ext)));
const tinos = bytes('tinos');
const courier = bytes('courier-prime');
const workSans = bytes('work-sans');
const roboto = bytes('roboto');
const inter = bytes('inter');

/** The letter groups of a text document: its contours, pair by pair as `text.letters` lists them. */
function groups(doc: BlendDocumentV1): ContourPairV1[][] {
  let k = 0;
  return doc.text!.letters.map((l) => doc.contours.slice(k, (k += l.contours)));
}

/** Crossings and overlaps at time t between the first `n` contours of `doc` (one letter) and the rest (another). */
function crossingsAcross(doc: BlendDocumentV1, n: number, t: number) {
  const f = analyzeFrame(frameContours(doc, t), doc.contours.map((c) => c.depth), { fillRule: 'nonzero', extent: 2000 });
  return [...f.crossings, ...f.overlapCrossings].filter((c) => c.contours[0] < n && c.contours[1] >= n);
}

function translated(cs: readonly CubicContour[], dx: number): CubicContour[] {
  return cs.map((c) => ({ closed: c.closed, points: c.points.map((v, i) => (i % 2 === 0 ? v + dx : v)) }));
}

/** The font's own outlines of `text`, each glyph moved to the pen position given, by the package's glyph reader (the single-glyph path). */
function oracleOutlines(font: Uint8Array, text: string, pens: readonly number[]): CubicContour[] {
  const ot = opentype.parse(unwrapFont(font).slice().buffer);
  return Array.from(text).flatMap((ch, i) => {
    if (ch === ' ') return [];
    return translated(parsePath(readGlyph(ot, ch, 'font').d), pens[i]);
  });
}

describe('shapeFromText: layout', () => {
  test('pens follow the font\'s advance widths and kerning, as opentype.js reads them for a font without extension lookups (Tinos)', () => {
    const text = 'AVATAR Today';
    const t = shapeFromText(tinos, text);
    const ot = opentype.parse(unwrapFont(tinos).slice().buffer);
    const s = 1000 / ot.unitsPerEm;
    const glyphs = Array.from(text).map((c) => ot.charToGlyph(c)!);
    const pens = [0];
    let kerned = 0;
    glyphs.forEach((g, i) => {
      const kern = i + 1 < glyphs.length ? ot.getKerningValue(g, glyphs[i + 1]) : 0;
      if (kern !== 0) kerned++;
      pens.push(pens[i] + ((g.advanceWidth ?? 0) + kern) * s);
    });
    expect(kerned).toBeGreaterThan(2); // the test sees kerning: A–V, V–A, T–o …
    t.letters.forEach((l, i) => expect(l.x, `${i}`).toBeCloseTo(pens[i], 9));
    expect(t.width).toBeCloseTo(pens[glyphs.length], 9);
    expect(shapeFromText(tinos, text, { kerning: false }).letters[1].x).toBeCloseTo((glyphs[0].advanceWidth ?? 0) * s, 9);
  });

  test('Work Sans kerns through GPOS extension lookups, which opentype.js skips: the pens are fontkit\'s full OpenType layout, not the bare advances', () => {
    const text = 'AVATAR To';
    const t = shapeFromText(workSans, text);
    const fk = fontkit.create(unwrapFont(workSans)) as fontkit.Font;
    const run = fk.layout(text);
    const s = 1000 / fk.unitsPerEm;
    let pen = 0;
    run.positions.forEach((p, i) => {
      expect(t.letters[i].x, `${i}`).toBeCloseTo(pen * s, 9);
      pen += p.xAdvance;
    });
    const bare = shapeFromText(workSans, text, { kerning: false });
    expect(bare.width - t.width).toBeGreaterThan(100); // about 0.2 em of kerning over the line
  });

  test('the laid-out text paints what the font\'s glyphs paint at those pens, overlapping contours united (Roboto .woff2)', () => {
    for (const [font, text] of [[roboto, 'Today'], [courier, 'Hello'], [inter, 'a8B']] as const) {
      const t = shapeFromText(font, text);
      const expected = oracleOutlines(font, text, t.letters.map((l) => l.x));
      const d = rasterDifference(t.contours, 'nonzero', expected, 'nonzero', 768);
      expect(d.total / d.inked, text).toBeLessThan(2e-3);
    }
  });

  test('size scales the whole line about the origin; the baseline sits at 0.8 em', () => {
    const a = shapeFromText(tinos, 'Ab');
    const b = shapeFromText(tinos, 'Ab', { size: 24 });
    expect(b.width).toBeCloseTo(a.width * 0.024, 9);
    expect(b.contours[0].points[3]).toBeCloseTo(a.contours[0].points[3] * 0.024, 9);
  });

  test('a space takes up room and draws nothing; a combining mark joins its letter', () => {
    const t = shapeFromText(tinos, 'a b');
    expect(t.letters.map((l) => l.shape === null)).toEqual([false, true, false]);
    expect(t.letters[2].x).toBeGreaterThan(t.letters[1].x);
    expect(shapeFromText(tinos, 'cafe\u0301').letters.map((l) => l.text)).toEqual(['c', 'a', 'f', 'é']);
  });

  test('bad input: typed errors naming the font, the character and the letter', () => {
    const err = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        return e as TextError;
      }
      throw new Error('no error');
    };
    const missing = err(() => shapeFromText(tinos, 'ab中', { name: 'Tinos.woff2' }));
    expect(missing).toBeInstanceOf(TextError);
    expect(missing.code).toBe('text-no-glyph');
    expect(missing.letter).toBe(2);
    expect(missing.message).toBe('Tinos.woff2: the font has no glyph for U+4E2D "中" (letter 3 of "ab中")');
    expect(err(() => shapeFromText(tinos, '')).code).toBe('text-empty');
    expect(err(() => shapeFromText(tinos, '   ')).code).toBe('text-empty');
    const long = err(() => shapeFromText(tinos, 'x'.repeat(MAX_TEXT_LETTERS + 1)));
    expect(long.code).toBe('text-too-long');
    expect(long.message).toContain(`more than the limit of ${MAX_TEXT_LETTERS}`);
    expect(err(() => shapeFromText(tinos, 'a\nb')).message).toContain('control character U+000A');
    expect(err(() => shapeFromText(tinos, 'a', { size: -1 })).code).toBe('bad-option');
    expect(err(() => shapeFromText(new Uint8Array([1, 2, 3, 4, 5]), 'a', { name: 'junk.ttf' })).code).toBe('font-parse');
    expect(err(() => shapeFromText(tinos.subarray(0, 200), 'a', { name: 'cut.woff2' })).message).toMatch(/^cut\.woff2: cannot read the font/);
  });
});

describe('blendText', () => {
  let hello: BlendDocumentV1, helloA: TextShape, helloB: TextShape;
  beforeAll(() => {
    helloA = shapeFromText(courier, 'Hello');
    helloB = shapeFromText(tinos, 'World');
    hello = blendText(helloA, helloB);
  });

  test('t = 0 and t = 1 paint exactly the laid-out texts, on one baseline, aligned start, centre or end', () => {
    const a = shapeFromText(courier, 'Sign');
    const b = shapeFromText(tinos, 'Signed');
    for (const align of ['start', 'center', 'end'] as const) {
      const doc = blendText(a, b, { align });
      const W = Math.max(a.width, b.width);
      const shift = (t: TextShape) => (align === 'start' ? 0 : align === 'center' ? (W - t.width) / 2 : W - t.width);
      for (const [t, text] of [[0, a], [1, b]] as const) {
        const expected = oracleOutlines(t === 0 ? courier : tinos, text.text, text.letters.map((l) => l.x + shift(text)));
        const d = rasterDifference(frameContours(doc, t), 'nonzero', expected, 'nonzero', 768);
        expect(d.total / d.inked, `${align} t=${t}`).toBeLessThan(3e-3);
      }
      expect(doc.viewBox).toEqual([0, 0, roundNumber(W, doc.options.precision), 1000]);
      expect(doc.text!.align).toBe(align === 'start' ? undefined : align);
      expect(decodeDocument(JSON.stringify(doc)).text!.align).toBe(doc.text!.align);
    }
  });

  test('each letter pair is the blend of the two glyphs alone, moved to its places: the same numbers', () => {
    const P = hello.options.precision;
    groups(hello).forEach((g, k) => {
      const l = hello.text!.letters[k];
      const a = helloA.letters[l.from!], b = helloB.letters[l.to!];
      const single = blend(a.shape!, b.shape!);
      expect(g.length).toBe(single.contours.length);
      g.forEach((c, i) => {
        const s = single.contours[i];
        expect(c.from.knots).toEqual(s.from.knots);
        expect(c.to.knots).toEqual(s.to.knots);
        // Each end moved by the letter's place at the time it is reached (a part's own window, else 0 and 1).
        const [t0, t1] = s.time ?? [0, 1];
        const xa = roundNumber(a.x, P), xb = roundNumber(b.x, P);
        const at = (t: number) => (t <= 0 ? xa : t >= 1 ? xb : roundNumber((1 - t) * xa + t * xb, P));
        expect(c.from.points).toEqual(s.from.points.map((v, j) => (j % 2 === 0 ? roundNumber(v + at(t0), P) : v)));
        expect(c.to.points).toEqual(s.to.points.map((v, j) => (j % 2 === 0 ? roundNumber(v + at(t1), P) : v)));
        expect(c.time).toEqual(s.time);
        expect(c.path).toBe(s.path);
      });
    });
  });

  test('every frame of a letter is its single-glyph frame moved by (1 − t)·xA + t·xB, parts with their own time window too, with the linear and the intrinsic vertex path', () => {
    for (const path of ['linear', 'intrinsic'] as const) {
      // Courier Prime's one-storey g into Tinos' two-storey g: parts that vanish and appear in their own windows; "a" and "i" set the g at different places.
      const a = shapeFromText(courier, 'ag'), b = shapeFromText(tinos, 'ig');
      const doc = blendText(a, b, { path });
      if (path === 'linear') expect(groups(doc)[1].some((c) => c.time !== undefined)).toBe(true);
      expect(a.letters[1].x).not.toBeCloseTo(b.letters[1].x, 0);
      groups(doc).forEach((g, k) => {
        const l = doc.text!.letters[k];
        const la = a.letters[l.from!], lb = b.letters[l.to!];
        const single = blend(la.shape!, lb.shape!, { path });
        for (const t of [0.13, 0.5, 0.91]) {
          const dx = (1 - t) * la.x + t * lb.x;
          g.forEach((c, i) => {
            // A part outside its window is collapsed and not drawn: only where it is drawn must it keep up.
            const u = localTime(c, t);
            if ((u === 0 && c.source.from === null) || (u === 1 && c.source.to === null)) return;
            const got = splineAt(c, t).points;
            const want = splineAt(single.contours[i], t).points;
            for (let j = 0; j < got.length; j++) expect(Math.abs(got[j] - (want[j] + (j % 2 === 0 ? dx : 0))), `${path} ${k}/${i} t=${t}`).toBeLessThan(2e-3);
          });
        }
      });
    }
  });

  test('a surplus letter shrinks to its centre: every frame of it is the letter scaled about one point (clean), over the same time', () => {
    const a = shapeFromText(tinos, 'oB'), b = shapeFromText(tinos, 'o');
    const doc = blendText(a, b);
    const g = groups(doc)[1];
    expect(doc.text!.letters[1]).toEqual({ from: 1, to: null, contours: g.length });
    expect(g.length).toBe(a.letters[1].shape!.contours.length);
    const c0 = [g[0].to.points[0], g[0].to.points[1]];
    // The point is the letter's own centre where its text sets it (the centre of its control box), not at the pen origin.
    const pts = a.letters[1].shape!.contours.flatMap((c) => c.points);
    const xs = pts.filter((_, i) => i % 2 === 0), ys = pts.filter((_, i) => i % 2 === 1);
    expect(c0[0]).toBeCloseTo(a.letters[1].x + (Math.min(...xs) + Math.max(...xs)) / 2, 2);
    expect(c0[1]).toBeCloseTo((Math.min(...ys) + Math.max(...ys)) / 2, 2);
    for (const c of g) {
      for (let j = 0; j < c.to.points.length; j += 2) expect([c.to.points[j], c.to.points[j + 1]]).toEqual(c0);
      expect(c.time).toEqual(g[0].time);
      expect(c.path).toBe('linear');
    }
    const an = analyzeBlend({ ...doc, contours: g }, { ink: false });
    expect(an.clean).toBe(true);
    expect(an.holesKeepWinding).toBe(true);
    // Appearing: the mirror image, in the same place.
    const back = groups(blendText(b, a))[1];
    expect(back.every((c) => c.from.points.every((v, j) => v === c0[j % 2]))).toBe(true);
    // And the frames do not travel: at every time the letter's box stays around that point.
    for (const t of [0.3, 0.7]) {
      const f = frameContours({ ...doc, contours: g }, t).flatMap((c) => c.points).filter((_, i) => i % 2 === 0);
      expect(Math.min(...f)).toBeLessThanOrEqual(c0[0]);
      expect(Math.max(...f)).toBeGreaterThanOrEqual(c0[0]);
    }
  });

  test('the same glyph pair is solved once per call; letters solved elsewhere (workers) give the same document, byte for byte', () => {
    const a = shapeFromText(tinos, 'Hello'), b = shapeFromText(tinos, 'Hallo');
    const jobs = letterJobs(a, b);
    expect(jobs.map((j) => j.key.split('→').length)).toEqual([2, 2, 2, 2]); // H→H, e→a, l→l, o→o
    const doc = blendText(a, b);
    const solved = new Map(jobs.map((j) => [j.key, structuredClone(solveLetter(j))]));
    expect(JSON.stringify(blendTextSolved(a, b, {}, solved))).toBe(JSON.stringify(doc));
    expect(JSON.stringify(blendText(a, b))).toBe(JSON.stringify(doc));
  });

  test('the 2 KB player decodes and draws it: every frame finite, the ends its own ends', () => {
    const json = JSON.stringify(hello);
    const doc = decodeDrawable(json);
    for (const t of [0, 0.25, 0.5, 1]) {
      const d = pathAt(doc, t);
      expect(d, `t=${t}`).toMatch(/^M/);
      expect(d).not.toMatch(/NaN|Infinity/);
    }
    expect(pathAt(doc, 0).split('M').length - 1).toBe(hello.contours.filter((c) => c.source.from !== null || c.ink !== undefined).length);
  });

  test('the document decodes, records the pairing, and its contour counts add up', () => {
    const round = decodeDocument(JSON.parse(JSON.stringify(hello)));
    expect(round.text).toEqual({ from: 'Hello', to: 'World', pairing: 'position', letters: [0, 1, 2, 3, 4].map((i) => ({ from: i, to: i, contours: groups(hello)[i].length })) });
    const bad = (text: unknown) => () => decodeDocument({ ...hello, text });
    expect(bad({ ...hello.text, letters: hello.text!.letters.slice(1) })).toThrow(FormatError);
    expect(bad({ ...hello.text, letters: [{ from: null, to: null, contours: hello.contours.length }] })).toThrow(/at least one text/);
    expect(bad({ ...hello.text, pairing: 'nearest' })).toThrow(/\$\.text\.pairing/);
  });

  test('by common letters, "Sign in" → "Signed" in one font keeps S, i, g, n still: their contours do not move', () => {
    const a = shapeFromText(inter, 'Sign in'), b = shapeFromText(inter, 'Signed');
    const doc = blendText(a, b, { pairing: 'lcs' });
    expect(doc.text!.pairing).toBe('lcs');
    for (const g of groups(doc).slice(0, 4)) for (const c of g) expect(c.to.points).toEqual(c.from.points);
  });

  test('quality: clean exactly when every letter pair\'s own check is clean and no two letters cross in a frame (all pairs of letters analysed)', () => {
    const cases: Array<[Uint8Array, string, Uint8Array, string]> = [[courier, 'Bake', tinos, 'Cake'], [tinos, 'ox', roboto, 'no'], [courier, 'Hello', tinos, 'World'], [tinos, 'Today', inter, 'Tomorrow']];
    const verdicts: boolean[] = [];
    for (const [fa, ta, fb, tb] of cases) {
      const a = shapeFromText(fa, ta), b = shapeFromText(fb, tb);
      const doc = blendText(a, b);
      expect(doc.quality, ta).toBeDefined();
      const gs = groups(doc);
      const lettersClean = doc.text!.letters.every((l) => {
        if (l.from === null || l.to === null) return true;
        const la = a.letters[l.from], lb = b.letters[l.to];
        return !la.shape || !lb.shape || blend(la.shape, lb.shape).quality!.clean;
      });
      // Every pair of letters, ink pieces as plain contours, crossings of one letter with the other.
      let apart = true;
      for (let i = 0; i < gs.length && apart; i++) {
        for (let j = i + 1; j < gs.length && apart; j++) {
          if (gs[i].length === 0 || gs[j].length === 0) continue;
          const plain = [...gs[i], ...gs[j]].map(({ ink: _, ...c }) => c);
          const an = analyzeBlend({ ...doc, contours: plain, text: undefined }, { ink: false });
          apart = an.frames.every((f) => f.crossings.every((c) => !(c.contours[0] < gs[i].length && c.contours[1] >= gs[i].length)));
        }
      }
      expect(doc.quality!.clean, `${ta} → ${tb}`).toBe(lettersClean && apart);
      verdicts.push(doc.quality!.clean);
    }
    expect(verdicts).toContain(true);
  });

  test('the contact bound is sound: letters it calls apart share no crossing and no overlap in 41 frames', () => {
    const doc = blendText(shapeFromText(tinos, 'AVAToy lines'), shapeFromText(workSans, 'WAVE glides'));
    const gs = groups(doc);
    let apart = 0;
    for (let i = 0; i < gs.length; i++) {
      for (let j = i + 1; j < gs.length; j++) {
        if (gs[i].length === 0 || gs[j].length === 0 || lettersMayMeet(gs[i], gs[j], 0.1)) continue;
        apart++;
        const sub = { ...doc, contours: [...gs[i], ...gs[j]] };
        for (let k = 0; k <= 40; k++) {
          expect(crossingsAcross(sub, gs[i].length, k / 40), `${i}/${j} t=${k / 40}`).toEqual([]);
        }
      }
    }
    expect(apart).toBeGreaterThan(20);
    // On the intrinsic path the bound holds at the frames the analysis judges (the ends and its 19).
    const intrinsicDoc = blendText(shapeFromText(tinos, 'AVAToy'), shapeFromText(workSans, 'WAVE'), { path: 'intrinsic' });
    const ig = groups(intrinsicDoc);
    let intrinsicApart = 0;
    for (let i = 0; i < ig.length; i++) {
      for (let j = i + 1; j < ig.length; j++) {
        if (ig[i].length === 0 || ig[j].length === 0 || lettersMayMeet(ig[i], ig[j], 0.1)) continue;
        intrinsicApart++;
        const sub = { ...intrinsicDoc, contours: [...ig[i], ...ig[j]] };
        for (const t of [0, 1, ...Array.from({ length: 19 }, (_, k) => (k + 1) / 20)]) {
          expect(crossingsAcross(sub, ig[i].length, t), `intrinsic ${i}/${j} t=${t}`).toEqual([]);
        }
      }
    }
    expect(intrinsicApart).toBeGreaterThan(3);
    // Letters that may meet: at the analysis' frames outside the contact times, they do not.
    let pruned = 0;
    for (let i = 0; i < gs.length; i++) {
      for (let j = i + 1; j < gs.length; j++) {
        const ct = contactTimes(gs[i], gs[j], 0.1);
        if (gs[i].length === 0 || gs[j].length === 0 || (!ct.ends && ct.times.length === 0)) continue;
        const sub = { ...doc, contours: [...gs[i], ...gs[j]] };
        for (let k = 1; k <= 19; k++) {
          if (ct.times.includes(k / 20)) continue;
          pruned++;
          expect(crossingsAcross(sub, gs[i].length, k / 20), `${i}/${j} t=${k / 20}`).toEqual([]);
        }
      }
    }
    expect(pruned).toBeGreaterThan(0);
    // Two copies of one letter at one place meet.
    expect(lettersMayMeet(gs[0], gs[0], 0)).toBe(true);
  });

  test('a sequence of texts: each step ends where the next begins', () => {
    const words = ['one', 'two', 'three'].map((w, i) => shapeFromText([tinos, courier, inter][i], w));
    const seq = blendTextSequence(words, { loop: true });
    expect(seq.steps.length).toBe(3);
    for (let i = 0; i < 3; i++) {
      const end = frameContours(seq.steps[i], 1), next = frameContours(seq.steps[(i + 1) % 3], 0);
      const d = rasterDifference(end, 'nonzero', next, 'nonzero', 512);
      expect(d.total / d.inked, `${i}`).toBeLessThan(3e-3);
    }
    expect(() => blendTextSequence(words.slice(0, 1))).toThrow(TextError);
  });

  test('options a text blend cannot take are typed errors', () => {
    const a = shapeFromText(tinos, 'a');
    expect(() => blendText(a, a, { paint: 'stroke' })).toThrow(/"paint"/);
    expect(() => blendText(a, a, { anchors: [{ from: [0, 0], to: [0, 0] }] })).toThrow(/"anchors"/);
    expect(() => blendText(a, a, { pairing: 'nearest' as never })).toThrow(/"pairing"/);
    expect(() => blendText(a, a, { align: 'left' as never })).toThrow(/"align"/);
    expect(() => blendText({ contours: [], fillRule: 'nonzero' } as never, a)).toThrow(/laid-out text/);
  });
});
