// Animation control with an injected clock: play, pause, seek, reverse, loop, alternate,
// chaining, targets, reduced motion, destroy.
import { afterEach, describe, expect, test, vi } from 'vitest';
import { createPlayer, easings, pathAt } from '../../src/player/index.js';
import { clock, load } from '../helpers/player-doubles.js';
import { blend } from '../../src/index.js';

const doc = load('glyph-o.json');
const other = load('square-to-circle.json');

afterEach(() => vi.unstubAllGlobals());

describe('createPlayer', () => {
  test('draws the first frame at once, then follows the clock with the easing', () => {
    const c = clock();
    const frames: Array<[string, number]> = [];
    createPlayer(doc, (d, t) => frames.push([d, t]), { scheduler: c.sch, duration: 1000, easing: 'linear' });
    expect(frames).toHaveLength(1);
    expect(frames[0][0]).toBe(pathAt(doc, 0));
    c.advance(250);
    expect(frames.at(-1)![1]).toBeCloseTo(0.25, 12);
    expect(frames.at(-1)![0]).toBe(pathAt(doc, 0.25));
    c.advance(1000);
    expect(frames.at(-1)![0]).toBe(pathAt(doc, 1));
    expect(c.pending.size).toBe(0);
  });

  test('named easings and a custom easing shape the progress', () => {
    for (const [name, f] of Object.entries(easings)) {
      expect(f(0)).toBeCloseTo(0, 12);
      expect(f(1)).toBeCloseTo(1, 12);
      if (name !== 'linear') expect(f(0.25)).not.toBeCloseTo(0.25, 3);
    }
    const c = clock();
    const ts: number[] = [];
    createPlayer(doc, () => {}, { scheduler: c.sch, easing: (x) => x * x, onFrame: (t) => ts.push(t) });
    c.advance(500);
    expect(ts.at(-1)).toBeCloseTo(0.25, 12);
  });

  test('pause stops the clock, play resumes from there, seek jumps, reverse runs back', () => {
    const c = clock();
    const ts: number[] = [];
    const p = createPlayer(doc, () => {}, { scheduler: c.sch, easing: 'linear', onFrame: (t) => ts.push(t) });
    c.advance(300);
    p.pause();
    expect(p.playing).toBe(false);
    c.advance(300);
    expect(p.progress).toBeCloseTo(0.3, 12);
    p.play();
    c.advance(200);
    expect(p.progress).toBeCloseTo(0.5, 12);
    p.seek(0.9);
    expect(ts.at(-1)).toBeCloseTo(0.9, 12);
    p.reverse();
    c.advance(400);
    expect(p.progress).toBeCloseTo(0.5, 12);
  });

  test('onEnd once at the end; play again restarts; loop repeats; alternate runs back and forth', () => {
    const c = clock();
    const end = vi.fn();
    const p = createPlayer(doc, () => {}, { scheduler: c.sch, onEnd: end, easing: 'linear' });
    c.advance(1500, 3);
    expect(end).toHaveBeenCalledTimes(1);
    expect(p.playing).toBe(false);
    p.play();
    c.advance(100);
    expect(p.progress).toBeCloseTo(0.1, 12);

    const c2 = clock();
    const ts: number[] = [];
    createPlayer(doc, () => {}, { scheduler: c2.sch, loop: 3, alternate: true, easing: 'linear', onFrame: (t) => ts.push(t), onEnd: end });
    c2.advance(1250);
    expect(ts.at(-1)).toBeCloseTo(0.75, 12); // second run goes backwards
    c2.advance(1000);
    expect(ts.at(-1)).toBeCloseTo(0.25, 12); // third forwards again
    c2.advance(5000);
    expect(ts.at(-1)).toBeCloseTo(1, 12);
    expect(end).toHaveBeenCalledTimes(2);

    const c3 = clock();
    const p3 = createPlayer(doc, () => {}, { scheduler: c3.sch, loop: true });
    c3.advance(10_000, 10);
    expect(p3.playing).toBe(true);
  });

  test('several documents play as one timeline', () => {
    const c = clock();
    const frames: string[] = [];
    createPlayer([doc, other], (d) => frames.push(d), { scheduler: c.sch, easing: 'linear', duration: 2000 });
    c.advance(500);
    expect(frames.at(-1)).toBe(pathAt(doc, 0.5));
    c.advance(1000);
    expect(frames.at(-1)).toBe(pathAt(other, 0.5));
    c.advance(1000);
    expect(frames.at(-1)).toBe(pathAt(other, 1));
  });

  test('targets: an SVG path element gets d; a canvas context is cleared, drawn and filled', () => {
    const c = clock();
    const el = { d: '', setAttribute(name: string, v: string) { if (name === 'd') this.d = v; } };
    createPlayer(doc, el, { scheduler: c.sch, autoplay: false });
    expect(el.d).toBe(pathAt(doc, 0));
    const calls: string[] = [];
    const ctx = {
      canvas: { width: 100, height: 50 },
      clearRect: (...a: number[]) => calls.push(`clear ${a.join(',')}`),
      beginPath: () => calls.push('begin'),
      moveTo: () => calls.push('M'),
      bezierCurveTo: () => calls.push('C'),
      closePath: () => calls.push('Z'),
      fill: (rule: string) => calls.push(`fill ${rule}`),
    };
    createPlayer(doc, ctx as unknown as CanvasRenderingContext2D, { scheduler: c.sch, autoplay: false });
    expect(calls[0]).toBe('clear 0,0,100,50');
    expect(calls[1]).toBe('begin');
    expect(calls.at(-1)).toBe(`fill ${doc.fillRule}`);
    expect(calls.filter((x) => x === 'M')).toHaveLength(doc.contours.length);
  });

  test('a stroke document is stroked: width interpolated per frame, caps and joins, no fill', () => {
    // Two open centre lines and a line that vanishes: 2 contours at t = 0 and in between, 1 at t = 1
    // (into a smooth arc, which has no corner to part at: docs/design.md §6.5).
    const sdoc = blend('M0 0L10 0M0 5L10 5', 'M0 0Q5 5 10 0', { paint: 'stroke', stroke: { width: [1, 3], cap: 'square', join: 'bevel' } });
    expect(sdoc.stroke).toEqual({ width: [1, 3], cap: 'square', join: 'bevel' });
    const c = clock();
    const attrs: Record<string, string> = {};
    const el = { setAttribute: (name: string, v: string) => (attrs[name] = String(v)) };
    const p = createPlayer(sdoc, el, { scheduler: c.sch, autoplay: false, easing: 'linear' });
    expect(attrs.d).toBe(pathAt(sdoc, 0));
    expect(Number(attrs['stroke-width'])).toBe(1);
    p.seek(0.25);
    expect(Number(attrs['stroke-width'])).toBeCloseTo(1.5, 12);
    expect(attrs.d).toBe(pathAt(sdoc, 0.25));
    // A callback gets the width as its third argument.
    const got: Array<[string, number, number | undefined]> = [];
    createPlayer(sdoc, (d, t, w) => got.push([d, t, w]), { scheduler: c.sch, autoplay: false, easing: 'linear', reducedMotion: false }).seek(1);
    expect(got.at(-1)).toEqual([pathAt(sdoc, 1), 1, 3]);
    // A canvas is stroked with the document's width, cap and join, never filled.
    const calls: string[] = [];
    const ctx = {
      canvas: { width: 10, height: 10 }, lineWidth: 0, lineCap: '', lineJoin: '',
      clearRect: () => calls.push('clear'), beginPath: () => calls.push('begin'),
      moveTo: () => calls.push('M'), bezierCurveTo: () => calls.push('C'), closePath: () => calls.push('Z'),
      fill: () => calls.push('fill'),
      stroke() { calls.push(`stroke ${this.lineWidth} ${this.lineCap} ${this.lineJoin}`); },
    };
    const q = createPlayer(sdoc, ctx as unknown as CanvasRenderingContext2D, { scheduler: c.sch, autoplay: false, easing: 'linear' });
    q.seek(0.5);
    expect(calls.filter((x) => x === 'fill')).toEqual([]);
    expect(calls.filter((x) => x.startsWith('stroke'))).toEqual(['stroke 1 square bevel', 'stroke 2 square bevel']);
    expect(calls.filter((x) => x === 'M')).toHaveLength(2 + 1); // t = 0: both lines; t = 0.5: the vanished one is gone
    // The vanishing line shrinks within its time window [0, 0.3] (the default vanish span) and
    // is not drawn once it is a point (no dot at t = 1).
    expect(sdoc.contours.map((c) => c.time).filter(Boolean)).toEqual([[0, 0.3]]);
    expect(pathAt(sdoc, 0.25).match(/M/g)).toHaveLength(2);
    expect(pathAt(sdoc, 0.5).match(/M/g)).toHaveLength(1);
    expect(pathAt(sdoc, 1).match(/M/g)).toHaveLength(1);
    expect(pathAt(sdoc, 0).match(/M/g)).toHaveLength(2);
  });

  test('a fill document sets no stroke attribute', () => {
    const attrs: Record<string, string> = {};
    createPlayer(doc, { setAttribute: (n: string, v: string) => (attrs[n] = v) }, { scheduler: clock().sch, autoplay: false });
    expect(Object.keys(attrs)).toEqual(['d']);
  });

  test('prefers-reduced-motion: a run jumps to its end at once (no in-between frame), unless told otherwise', () => {
    let reduce = true;
    vi.stubGlobal('matchMedia', (q: string) => ({ matches: reduce && q.replace(/\s/g, '') === '(prefers-reduced-motion:reduce)' }));
    const ends = [pathAt(doc, 0), pathAt(doc, 1)];
    for (const reducedMotion of [undefined, 'user', true] as const) {
      const c = clock();
      const frames: string[] = [];
      const end = vi.fn();
      const p = createPlayer(doc, (d) => frames.push(d), { scheduler: c.sch, reducedMotion, onEnd: end });
      // Both frames are drawn within createPlayer, so only the last one is ever painted.
      expect(frames, String(reducedMotion)).toEqual(ends);
      expect(p.playing).toBe(false);
      expect(end).toHaveBeenCalledTimes(1);
      expect(c.pending.size).toBe(0);
      c.advance(500);
      expect(frames).toHaveLength(2);
    }
    for (const reducedMotion of ['never', false] as const) {
      const c = clock();
      const q = createPlayer(doc, () => {}, { scheduler: c.sch, reducedMotion });
      expect(q.playing, String(reducedMotion)).toBe(true);
    }
    reduce = false;
    expect(createPlayer(doc, () => {}, { scheduler: clock().sch }).playing).toBe(true);
    expect(createPlayer(doc, () => {}, { scheduler: clock().sch, reducedMotion: 'always' }).playing).toBe(false);
  });

  test("reducedMotion 'always' needs no matchMedia (a server, a test); 'user' without one animates", () => {
    expect(globalThis.matchMedia).toBeUndefined();
    const frames: string[] = [];
    createPlayer([doc, other], (d) => frames.push(d), { scheduler: clock().sch, reducedMotion: 'always' });
    expect(frames).toEqual([pathAt(doc, 0), pathAt(other, 1)]);
    expect(createPlayer(doc, () => {}, { scheduler: clock().sch, reducedMotion: 'user' }).playing).toBe(true);
  });

  test('reduced motion is read whenever a run starts; an icon toggle shows only its two ends', () => {
    let reduce = false;
    vi.stubGlobal('matchMedia', () => ({ matches: reduce }));
    const c = clock();
    const frames: string[] = [];
    const end = vi.fn();
    const p = createPlayer(doc, (d) => frames.push(d), { scheduler: c.sch, autoplay: false, onEnd: end, duration: 300 });
    reduce = true;
    p.play();
    expect(frames.at(-1)).toBe(pathAt(doc, 1));
    p.reverse();
    p.play();
    expect(frames.at(-1)).toBe(pathAt(doc, 0));
    p.reverse();
    p.play();
    expect(frames.at(-1)).toBe(pathAt(doc, 1));
    expect(new Set(frames)).toEqual(new Set([pathAt(doc, 0), pathAt(doc, 1)]));
    expect(end).toHaveBeenCalledTimes(3);
    expect(c.pending.size).toBe(0);
    // Played again at its end, it starts over and lands on the end again.
    p.play();
    expect(frames.at(-1)).toBe(pathAt(doc, 1));
    expect(end).toHaveBeenCalledTimes(4);
    // seek shows what it is asked for, reduced or not.
    p.seek(0.4);
    expect(frames.at(-1)).toBe(pathAt(doc, easings.easeInOut(0.4)));
    // The reader turns reduced motion off: the next run animates.
    reduce = false;
    p.play();
    expect(p.playing).toBe(true);
    c.advance(100);
    expect(frames.at(-1)).toBe(pathAt(doc, easings.easeInOut(0.4 + 100 / 300)));
  });

  test('reduced motion: a timeline looping forever shows one still frame; a counted loop jumps to where it ends', () => {
    vi.stubGlobal('matchMedia', () => ({ matches: true }));
    const c = clock();
    const frames: string[] = [];
    const end = vi.fn();
    const p = createPlayer(doc, (d) => frames.push(d), { scheduler: c.sch, loop: true, alternate: true, onEnd: end });
    p.play();
    c.advance(5000, 5);
    expect(frames).toEqual([pathAt(doc, 0)]);
    expect(p.playing).toBe(false);
    expect(end).not.toHaveBeenCalled();
    for (const [loop, last] of [[3, 1], [2, 0]] as const) {
      const got: string[] = [];
      createPlayer(doc, (d) => got.push(d), { scheduler: c.sch, loop, alternate: true, easing: 'linear' });
      expect(got, `loop ${loop}`).toEqual([pathAt(doc, 0), pathAt(doc, last)]);
    }
  });

  test('a timeline looping forever, reversed at its start, runs back from the end of its first repetition', () => {
    const c = clock();
    const frames: string[] = [];
    const p = createPlayer(doc, (d) => frames.push(d), { scheduler: c.sch, loop: true, autoplay: false, easing: 'linear', reducedMotion: 'never' });
    p.reverse();
    p.play();
    c.advance(250);
    expect(frames.at(-1)).toBe(pathAt(doc, 0.75));
    expect(p.progress).toBeCloseTo(0.75, 12);
  });

  test('a first frame stamped no later than play() does not end the run (looping and once)', () => {
    const c = clock();
    const end = vi.fn();
    const p = createPlayer(doc, () => {}, { scheduler: c.sch, loop: true, onEnd: end });
    c.advance(0);
    c.advance(0);
    expect(p.playing).toBe(true);
    const q = createPlayer(doc, () => {}, { scheduler: c.sch, onEnd: end });
    c.advance(0);
    expect(q.playing).toBe(true);
    expect(end).not.toHaveBeenCalled();
  });

  test('pause and destroy never call the clock when nothing is scheduled (server rendering)', () => {
    const cancel = vi.fn();
    const sch = { request: () => 1, cancel, now: () => 0 };
    const p = createPlayer(doc, () => {}, { scheduler: sch, autoplay: false });
    p.pause();
    p.destroy();
    expect(cancel).not.toHaveBeenCalled();
  });

  test('seek(NaN) shows the first frame instead of throwing', () => {
    const c = clock();
    const frames: string[] = [];
    const p = createPlayer(doc, (d) => frames.push(d), { scheduler: c.sch, autoplay: false });
    expect(() => p.seek(Number.NaN)).not.toThrow();
    expect(frames.at(-1)).toBe(pathAt(doc, 0));
  });

  test('destroy stops for good', () => {
    const c = clock();
    const frames: string[] = [];
    const p = createPlayer(doc, (d) => frames.push(d), { scheduler: c.sch });
    p.destroy();
    const n = frames.length;
    c.advance(500);
    p.play();
    p.seek(0.5);
    c.advance(500);
    expect(frames.length).toBe(n);
    expect(c.pending.size).toBe(0);
  });

  test('a bad document is rejected when the player is made, not in a frame', () => {
    const bad = JSON.parse(JSON.stringify(doc));
    bad.contours[0].from.points[3] = 'x';
    expect(() => createPlayer(bad, () => {}, { autoplay: false })).toThrow(/contours\[0\]\.from\.points\[3\]/);
  });
});
