// blend() on hostile input (issue 25, items 4 and 10): counts checked before the work they bound
// (anchors, contours, segments, path data parsed only to twice a limit), and the caller's objects
// read once, a throwing getter or Proxy trap a BlendInputError naming the field, never a plain
// Error escaping.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { blend } from '../../src/blend/blend.js';
import { DEFAULT_LIMITS, PARSE_SLACK } from '../../src/blend/blend-options.js';
import { BlendInputError } from '../../src/shape/blend-input-error.js';
import { SvgPathError } from '../../src/svg/svg-path-error.js';
import { hostileCountBlends, manySegments, manySubpaths, throwingGetter, throwingProxy } from '../fuzz/hostile-counts.js';
import { blendCase, nonFinite } from '../fuzz/targets.js';

const square = 'M0 0H10V10H0Z';
const squareShape = () => ({ fillRule: 'nonzero' as const, contours: [{ closed: true, points: [0, 0, 3, 0, 7, 0, 10, 0, 10, 3, 10, 7, 10, 10, 7, 10, 3, 10, 0, 10, 0, 7, 0, 3, 0, 0] }] });

/** The BlendInputError `f` throws (fails the test on anything else). */
function inputError(f: () => unknown): BlendInputError {
  let err: unknown;
  try {
    f();
  } catch (e) {
    err = e;
  }
  expect(err, 'a BlendInputError').toBeInstanceOf(BlendInputError);
  return err as BlendInputError;
}

const anchorsOf = (n: number) => Array.from({ length: n }, (_, i) => ({ from: [i % 10, 0] as [number, number], to: [0, i % 10] as [number, number] }));

describe('anchors: a limit, checked first', () => {
  test('100,000 anchors are refused by their number before any is read (was: 19 s, then bad-option)', () => {
    let reads = 0;
    const anchors = new Proxy(anchorsOf(100_000), {
      get(t, k, r) {
        if (typeof k === 'string' && /^\d+$/.test(k)) reads++;
        return Reflect.get(t, k, r);
      },
    });
    const e = inputError(() => blend(square, square, { anchors }));
    expect([e.code, e.path]).toEqual(['too-large', 'options.anchors']);
    expect(e.message).toBe('options.anchors: 100000 anchors, more than the limit of 64 (option limits.anchors raises it)');
    expect(reads).toBe(0);
  });

  test('64 anchors are within the limit; limits.anchors raises it and is checked like the others', () => {
    expect(DEFAULT_LIMITS.anchors).toBe(64);
    const e65 = inputError(() => blend(square, square, { anchors: anchorsOf(65) }));
    expect(e65.code).toBe('too-large');
    // Within the limit the anchors are read (these ten pairs cannot all hold: an order error).
    const order = inputError(() => blend(square, square, { anchors: anchorsOf(64) }));
    expect(order.code).toBe('bad-option');
    expect(inputError(() => blend(square, square, { anchors: anchorsOf(65), limits: { anchors: 65 } })).code).toBe('bad-option');
    expect(inputError(() => blend(square, square, { limits: { anchors: 0 } })).path).toBe('options.limits.anchors');
    expect(blend(square, square, { anchors: [{ from: [0, 0], to: [0, 0] }], limits: { anchors: 1 } }).contours.length).toBe(1);
  });
});

describe('throwing getters and Proxy traps in options and shapes', () => {
  const readErrors: Array<[string, () => unknown, string, string]> = [
    ['a getter on an option', () => blend(square, square, throwingGetter({}, 'softKnots') as never), 'bad-option', 'options.softKnots'],
    ['an ownKeys trap on the options', () => blend(square, square, throwingProxy({}, 'ownKeys') as never), 'bad-option', 'options'],
    ['a get trap on the options', () => blend(square, square, throwingProxy({}, 'get') as never), 'bad-option', 'options.stretch'],
    ['a getter on the fourth anchor', () => blend(square, square, { anchors: anchorsOf(6).map((a, i) => (i === 3 ? throwingGetter(a, 'from') : a)) }), 'bad-option', 'options.anchors[3].from'],
    ['a get trap on an anchors array', () => blend(square, square, { anchors: throwingProxy(anchorsOf(2), 'get') }), 'bad-option', 'options.anchors.length'],
    ['a get trap on an anchor point', () => blend(square, square, { anchors: [{ from: throwingProxy([0, 0], 'get') as never, to: [0, 0] }] }), 'bad-option', 'options.anchors[0].from.length'],
    ['an ownKeys trap on limits', () => blend(square, square, { limits: throwingProxy({ contours: 5 }, 'ownKeys') }), 'bad-option', 'options.limits'],
    ['a getter on stroke.cap', () => blend(square, square, { paint: 'stroke', stroke: throwingGetter({ width: 1 }, 'cap') as never }), 'bad-option', 'options.stroke.cap'],
    ['a getter on a shape\'s contours', () => blend(throwingGetter(squareShape(), 'contours') as never, square), 'not-a-shape', 'from.contours'],
    ['a getter on a shape\'s fill rule', () => blend(square, throwingGetter(squareShape(), 'fillRule') as never), 'not-a-shape', 'to.fillRule'],
    ['a getter on a contour\'s points', () => blend({ ...squareShape(), contours: [throwingGetter(squareShape().contours[0], 'points')] } as never, square), 'not-a-shape', 'from.contours[0].points'],
    ['a get trap on the points', () => blend({ ...squareShape(), contours: [{ closed: true, points: throwingProxy(squareShape().contours[0].points, 'get') }] } as never, square), 'not-a-shape', 'from.contours[0].points.length'],
    ['a get trap on a shape', () => blend(throwingProxy(squareShape(), 'get') as never, square), 'not-a-shape', 'from.contours'],
  ];
  for (const [what, f, code, path] of readErrors) {
    test(`${what}: a BlendInputError naming ${path}, the thrown error its cause (was: the plain Error escaping)`, () => {
      const e = inputError(f);
      expect([e.code, e.path]).toEqual([code, path]);
      expect(e.message).toMatch(/reading it threw an error: (getter of \w+|\w+ trap) threw$/);
      expect((e.cause as Error).message).toMatch(/threw$/);
    });
  }

  test('values that are read once: a getter that turns bad on its second read changes nothing', () => {
    let n = 0;
    const points = squareShape().contours[0].points;
    const shifty = new Proxy(points, { get: (t, k, r) => (k === '5' && n++ > 0 ? NaN : Reflect.get(t, k, r)) });
    const doc = blend({ fillRule: 'nonzero', contours: [{ closed: true, points: shifty }] } as never, square);
    expect(nonFinite(doc)).toBeNull();
    expect(n).toBe(1);
  });

  test('odd values in options print without running the caller\'s code', () => {
    const hostile = { toString() { throw new Error('toString ran'); } };
    for (const key of ['maxRun', 'precision', 'softKnots', 'stretch']) {
      const e = inputError(() => blend(square, square, { [key]: hostile } as never));
      expect([e.code, e.path]).toEqual(['bad-option', `options.${key}`]);
      expect(e.message).toMatch(/got an object$/);
    }
    expect(inputError(() => blend(square, square, { paint: 'stroke', stroke: { width: 1n as never } })).message).toMatch(/got 1$/);
    expect(inputError(() => blend(square, square, { paint: 'stroke', stroke: { cap: hostile as never } })).message).toMatch(/got an object$/);
  });
});

describe('counts before the work: shapes and path data', () => {
  test('a Shape claiming a billion contours or numbers is refused by its lengths, before any is read', () => {
    let reads = 0;
    const many = new Proxy([], { get: (t, k, r) => (k === 'length' ? 1e9 : (reads++, Reflect.get(t, k, r))) });
    const e = inputError(() => blend({ contours: many } as never, square));
    expect(e.code).toBe('too-large');
    expect(e.message).toBe('from: has 1000000000 contours, more than the limit of 200 (option limits.contours raises it)');
    const long = new Proxy([0, 0], { get: (t, k, r) => (k === 'length' ? 2 + 6 * 20_000 : (reads++, Reflect.get(t, k, r))) });
    const s = inputError(() => blend({ contours: [{ closed: true, points: long }] } as never, square));
    expect(s.message).toMatch(/^from: has more than 10000 cubic segments \(20000 in its first 1 contours\)/);
    expect(reads).toBe(0);
  });

  test('path data is parsed only to twice the limits; within that the count and message are exact', () => {
    expect(PARSE_SLACK).toBe(2);
    const far = inputError(() => blend(manySubpaths('grid', 80_000), square));
    expect(far.code).toBe('too-large');
    expect(far.message).toMatch(/^from: has more than 400 contours \(parsing stopped at offset \d+\), more than the limit of 200 \(option limits\.contours raises it\)$/);
    expect(far.cause).toBeInstanceOf(SvgPathError);
    const long = inputError(() => blend(square, manySegments(100_000)));
    expect(long.message).toMatch(/^to: has more than 20000 cubic segments \(parsing stopped at offset \d+\), more than the limit of 10000/);
    expect(inputError(() => blend(manySubpaths('grid', 300), square)).message).toMatch(/^from: has 300 contours, more than the limit of 200/);
    expect(inputError(() => blend(manySubpaths('grid', 300), square, { limits: { contours: 100 } })).message).toMatch(/more than 200 contours \(parsing stopped/);
  });

  test('hostile counts and readers, sampled: every case a typed error or a result, at once (seeded property)', () => {
    let typed = 0;
    fc.assert(fc.property(hostileCountBlends, ([a, b, o]) => {
      const outcome = blendCase(a, b, o);
      expect(outcome.kind, JSON.stringify(outcome)).not.toBe('violation');
      if (outcome.kind === 'typed') typed++;
    }), { numRuns: 40 });
    // Traps that plain reads never call ('has') leave a blend that works: most cases are refused.
    expect(typed).toBeGreaterThan(25);
  }, 20_000);
});

describe('blend() writes no document the decoder refuses', () => {
  test('a document over the decoder\'s default limits is refused as too-large, naming both limits (a 10,000-segment zigzag against 300 segments makes 163,742 numbers)', async () => {
    const { refuseOversized } = await import('../../src/blend/blend.js');
    const { DEFAULT_DOCUMENT_LIMITS } = await import('../../src/format/check-size.js');
    const { decodeDocument } = await import('../../src/format/decode.js');
    const base = blend('M0 0H10V10H0Z', 'M0 0H12V9H0Z');
    expect(() => refuseOversized(base)).not.toThrow();
    // The same contour repeated until the numbers pass the limit: the decoder refuses it, and so does blend().
    const per = base.contours[0].from.knots.length * 2 + base.contours[0].from.points.length * 2;
    const over = { ...base, contours: Array.from({ length: Math.ceil((DEFAULT_DOCUMENT_LIMITS.numbers + 1) / per) }, () => base.contours[0]) };
    expect(() => decodeDocument(JSON.stringify(over))).toThrow(/too-large|more than the limit/);
    let e: unknown;
    try { refuseOversized(over); } catch (x) { e = x; }
    expect(e).toBeInstanceOf(BlendInputError);
    expect((e as BlendInputError).code).toBe('too-large');
    expect((e as BlendInputError).message).toMatch(/more than a document may \(2000 and 120000/);
    const within = { ...over, contours: over.contours.slice(0, Math.floor(DEFAULT_DOCUMENT_LIMITS.numbers / per)) };
    expect(() => refuseOversized(within)).not.toThrow();
  });
});
