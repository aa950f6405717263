// Arbitraries of the fuzzing harness (fast-check), biased toward what has broken before:
// extreme magnitudes, degenerate and huge paths, odd option values, hostile XML and JSON,
// truncated fonts. Shared by test/fuzz/fuzz.test.ts (a few thousand cases in `npm test`) and
// scripts/fuzz.mjs (the long run).
import fc from 'fast-check';

/** Numbers as path data writes them: mostly ordinary, often extreme or degenerate. */
export const coordinate: fc.Arbitrary<number> = fc.oneof(
  { weight: 6, arbitrary: fc.integer({ min: -100, max: 1100 }) },
  { weight: 3, arbitrary: fc.double({ min: -1000, max: 1000, noNaN: true }) },
  { weight: 2, arbitrary: fc.constantFrom(0, -0, 1, 1e-300, -1e-300, 5e-324, 1e-12, 1e-9, 1e14, -1e14, 1e15, 1e15 + 1, 1e155, -1e155, 1e308, 2 ** 53) },
  { weight: 1, arbitrary: fc.double({ noNaN: true, noDefaultInfinity: true }) },
);

/** One number written as path data writes numbers (sometimes in exponent form, or glued). */
const written = (v: number) => fc.constantFrom(String(v), v.toExponential(), v.toFixed(Math.abs(v) < 1e20 ? 2 : 0));

/** A path command with its arguments, as text. */
const command: fc.Arbitrary<string> = fc.oneof(
  fc.tuple(fc.constantFrom('L', 'l', 'M', 'm', 'T', 't'), coordinate, coordinate).chain(([c, x, y]) => fc.tuple(written(x), written(y)).map(([a, b]) => `${c}${a} ${b}`)),
  fc.tuple(fc.constantFrom('H', 'h', 'V', 'v'), coordinate).chain(([c, x]) => written(x).map((a) => `${c}${a}`)),
  fc.tuple(fc.constantFrom('C', 'c'), fc.array(coordinate, { minLength: 6, maxLength: 6 })).map(([c, v]) => `${c}${v.join(' ')}`),
  fc.tuple(fc.constantFrom('S', 's', 'Q', 'q'), fc.array(coordinate, { minLength: 4, maxLength: 4 })).map(([c, v]) => `${c}${v.join(',')}`),
  fc.tuple(fc.constantFrom('A', 'a'), coordinate, coordinate, fc.integer({ min: -360, max: 360 }), fc.constantFrom(0, 1), fc.constantFrom(0, 1), coordinate, coordinate)
    .map(([c, rx, ry, rot, l, s, x, y]) => `${c}${rx} ${ry} ${rot} ${l} ${s} ${x} ${y}`),
  fc.constantFrom('Z', 'z'),
);

/** Path data: usually well formed, sometimes with stray text, sometimes a repeated or huge figure. */
export const pathData: fc.Arbitrary<string> = fc.oneof(
  { weight: 8, arbitrary: fc.tuple(coordinate, coordinate, fc.array(command, { minLength: 0, maxLength: 24 })).map(([x, y, cs]) => `M${x} ${y}${cs.join('')}`) },
  // Degenerate figures: a point, a line there and back, a repeated point, a tiny or huge square.
  { weight: 2, arbitrary: fc.tuple(coordinate, coordinate, fc.constantFrom(0, 1e-12, 1e-9, 1, 1e6, 1e15), fc.integer({ min: 0, max: 4 })).map(([x, y, s, k]) => [
    `M${x} ${y}Z`, `M${x} ${y}L${x} ${y}L${x} ${y}Z`, `M${x} ${y}L${x + s} ${y}L${x} ${y}Z`, `M${x} ${y}h${s}v${s}h${-s}z`, `M${x} ${y}h${s}v${s}h${-s}zM${x} ${y}h${s}v${s}h${-s}z`,
  ][k]) },
  // Many segments: a zigzag of n (up to past the segment limit).
  { weight: 1, arbitrary: fc.constantFrom(200, 1000, 10_001).map((n) => `M0 0${Array.from({ length: n }, (_, k) => `L${k + 1} ${(k * 7) % 13}`).join('')}Z`) },
  // Many contours.
  { weight: 1, arbitrary: fc.oneof(fc.integer({ min: 2, max: 30 }), fc.constant(201)).map((n) => Array.from({ length: n }, (_, k) => `M${(k % 40) * 3} ${Math.floor(k / 40) * 3}h2v2h-2z`).join('')) },
  // Not path data, or path data with junk.
  { weight: 1, arbitrary: fc.oneof(fc.string({ maxLength: 40 }), fc.tuple(fc.string({ maxLength: 8 }), fc.constantFrom('M0 0L10 0L10 10Z')).map(([j, p]) => p + j)) },
);

/** Option values that are valid, at the edges of their range, or wrong. */
const oddNumber = fc.oneof(fc.double({ noNaN: false }), fc.constantFrom(0, -1, 1e-9, 0.0001, 0.002, 0.5, 1, 2, 8, 9, 16, 1e9, Infinity, NaN), fc.integer({ min: -3, max: 20 }));
const oddValue = fc.oneof(oddNumber, fc.boolean(), fc.constant(null), fc.string({ maxLength: 6 }), fc.constant({}), fc.constant([]));

/** blend() options: mostly valid, often odd, sometimes misspelt or of the wrong type. */
export const blendOptions: fc.Arbitrary<Record<string, unknown>> = fc.record({
  stretch: fc.oneof(fc.constantFrom(0, 0.01, 1, 16), oddNumber),
  bend: fc.oneof(fc.constantFrom(0, 1, 100), oddNumber),
  kink: fc.oneof(fc.constantFrom(0, 1, 10), oddNumber),
  travel: fc.oneof(fc.constantFrom(0, 1, 2), oddNumber),
  softKnots: fc.oneof(fc.constantFrom(0, 0.002, 0.05, 0.1, 1), oddNumber),
  maxRun: fc.oneof(fc.integer({ min: 1, max: 8 }), oddValue),
  band: fc.oneof(fc.constantFrom(null, 0.05, 0.3, 1), oddNumber),
  path: fc.oneof(fc.constantFrom('linear', 'intrinsic'), oddValue),
  precision: fc.oneof(fc.integer({ min: 0, max: 15 }), oddValue),
  paint: fc.oneof(fc.constantFrom('fill', 'stroke'), oddValue),
  vanishSpan: fc.oneof(fc.constantFrom(0.1, 0.3, 1), oddNumber),
  lean: fc.oneof(fc.constantFrom(0, 0.001, 0.01), oddNumber),
  guard: fc.oneof(fc.boolean(), oddValue),
  fillRule: fc.oneof(fc.constantFrom('nonzero', 'evenodd'), oddValue),
  anchors: fc.oneof(fc.array(fc.record({ from: fc.tuple(coordinate, coordinate), to: fc.tuple(coordinate, coordinate) }), { maxLength: 3 }), oddValue),
  limits: fc.oneof(fc.record({ contours: fc.integer({ min: 1, max: 2000 }), segments: fc.integer({ min: 1, max: 20_000 }) }, { requiredKeys: [] }), oddValue),
  strech: oddValue,
}, { requiredKeys: [] }).map((o: Record<string, unknown>) => {
  // Valid most of the time: an odd value only in one option out of several.
  const entries = Object.entries(o);
  return Object.fromEntries(entries.slice(0, 3));
});

/** Hostile XML: entity bombs, deep nesting, huge attributes, odd encodings, truncation. */
export function hostileSvg(base: string): fc.Arbitrary<string> {
  const bomb = '<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;"><!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;"><!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">]><svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><path d="M0 0h10v10z" id="&d;"/></svg>';
  const deep = (n: number) => `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">${'<g>'.repeat(n)}<path d="M0 0h10v10z"/>${'</g>'.repeat(n)}</svg>`;
  const external = '<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY x SYSTEM "file:///etc/passwd">]><svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><path d="M0 0h10v10z"/><text>&x;</text></svg>';
  return fc.oneof(
    fc.constant(bomb), fc.constant(external), fc.integer({ min: 1, max: 3000 }).map(deep),
    fc.integer({ min: 0, max: base.length }).map((n) => base.slice(0, n)),
    fc.tuple(fc.integer({ min: 0, max: base.length - 1 }), fc.string({ minLength: 1, maxLength: 4 })).map(([i, s]) => base.slice(0, i) + s + base.slice(i + 1)),
    pathData.map((d) => `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000 1000"><path d="${d.replace(/"/g, '')}"/></svg>`),
    fc.tuple(coordinate, coordinate, coordinate, coordinate).map(([a, b, c, d]) => `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${a} ${b} ${c} ${d}"><rect width="${c}" height="${d}" transform="rotate(${a}) scale(${b})"/></svg>`),
    fc.string({ maxLength: 60 }),
  );
}

/** JSON text of a document, mutated: truncated, a byte changed, a value replaced, keys added. */
export function hostileJson(doc: Record<string, unknown>): fc.Arbitrary<string> {
  const text = JSON.stringify(doc);
  const paths: string[][] = [];
  const walk = (v: unknown, p: string[]) => {
    if (p.length > 0) paths.push(p);
    if (v && typeof v === 'object' && p.length < 5) for (const k of Object.keys(v).slice(0, 12)) walk((v as Record<string, unknown>)[k], [...p, k]);
  };
  walk(doc, []);
  const replacement = fc.oneof(oddValue, fc.constantFrom(1e16, -1e300, 1e-320, '__proto__', [[[[[]]]]]), fc.array(fc.double(), { maxLength: 5 }));
  return fc.oneof(
    fc.integer({ min: 0, max: text.length }).map((n) => text.slice(0, n)),
    fc.tuple(fc.integer({ min: 0, max: text.length - 1 }), fc.string({ minLength: 1, maxLength: 1 })).map(([i, c]) => text.slice(0, i) + c + text.slice(i + 1)),
    fc.tuple(fc.constantFrom(...paths), replacement).map(([p, v]) => {
      const d = JSON.parse(text);
      let o = d;
      for (const k of p.slice(0, -1)) o = o[k];
      o[p[p.length - 1]] = v;
      return JSON.stringify(d);
    }),
    fc.constantFrom(
      text.replace('"format"', '"__proto__":{"polluted":1},"format"'),
      text.replace('"contours":[', '"contours":[{"constructor":{"prototype":{"polluted":1}}},'),
      `${'['.repeat(5000)}${']'.repeat(5000)}`,
      '{"format":"shapeblend","version":1,"contours":' + '['.repeat(2000) + ']'.repeat(2000) + '}',
    ),
  );
}

/** Font bytes, damaged: truncated, bytes flipped, tables zeroed. */
export function damagedFont(bytes: Uint8Array): fc.Arbitrary<Uint8Array> {
  return fc.oneof(
    fc.integer({ min: 0, max: bytes.length }).map((n) => bytes.slice(0, n)),
    fc.array(fc.tuple(fc.integer({ min: 0, max: bytes.length - 1 }), fc.integer({ min: 0, max: 255 })), { minLength: 1, maxLength: 16 }).map((edits) => {
      const b = bytes.slice();
      for (const [i, v] of edits) b[i] = v;
      return b;
    }),
    fc.tuple(fc.integer({ min: 0, max: Math.max(0, bytes.length - 64) }), fc.integer({ min: 1, max: 4096 })).map(([i, n]) => {
      const b = bytes.slice();
      b.fill(0, i, i + n);
      return b;
    }),
  );
}
