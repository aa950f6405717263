// Which WOFF2 reader for the CLI's font inputs: (a) fontkit@3.1.1, reading the glyphs itself, or
// (b) wawoff2@2.0.1 (Google's woff2 decoder in WebAssembly) turning the WOFF2 into the sfnt that
// opentype.js then reads, as the .woff, .ttf and .otf inputs are read. Not a test: a measurement,
// run by hand (node bench/woff2-choice.mjs [--runs 9] [--fuzz 300]); it prints a Markdown table.
//
// Exactness: every glyph's path commands from the .woff2, against those the CLI's loader
// (src/cli/input/read-glyph.ts, bundled by esbuild) reads from the .woff of the same file.
// (a) is compared twice: as is, and with the zero-length `L` segments that opentype.js writes
// dropped from both (fontkit writes none). For the CFF fonts (Font Awesome ships only .woff2) the
// two decoders are compared with each other, the same way.
// Time: median of --runs runs (decode the file and build every glyph's path), and the first call
// in a fresh process (module load and, for wawoff2, WebAssembly instantiation).
// Robustness: --fuzz seeded truncations and bit flips of two files per candidate, each in a child
// process with a time limit, counting how each ended.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve, dirname } from 'node:path';
import zlib, { brotliCompressSync, gzipSync } from 'node:zlib';
import { parseArgs } from 'node:util';
import { build } from 'esbuild';

const root = resolve(import.meta.dirname, '..');
const require = createRequire(join(root, 'package.json'));
const { values } = parseArgs({ options: { runs: { type: 'string', default: '9' }, fuzz: { type: 'string', default: '300' }, child: { type: 'string' } } });
const nm = (p) => join(root, 'node_modules', p);

const FONTS = [
  { name: 'Tinos latin 400 (TrueType)', base: '@fontsource/tinos/files/tinos-latin-400-normal' },
  { name: 'Tinos cyrillic 700 italic (TrueType)', base: '@fontsource/tinos/files/tinos-cyrillic-700-italic' },
  { name: 'Courier Prime latin 400 (TrueType)', base: '@fontsource/courier-prime/files/courier-prime-latin-400-normal' },
  { name: 'Courier Prime latin-ext 700 italic (TrueType)', base: '@fontsource/courier-prime/files/courier-prime-latin-ext-700-italic' },
  { name: 'Bootstrap Icons (TrueType)', base: 'bootstrap-icons/font/fonts/bootstrap-icons' },
];
const CFF = ['@fortawesome/fontawesome-free/webfonts/fa-solid-900.woff2', '@fortawesome/fontawesome-free/webfonts/fa-brands-400.woff2', '@fortawesome/fontawesome-free/webfonts/fa-regular-400.woff2'];
const FUZZ_FILES = ['@fontsource/tinos/files/tinos-latin-400-normal.woff2', '@fortawesome/fontawesome-free/webfonts/fa-regular-400.woff2'];

const opentype = require('opentype.js');
const wawoff2 = require('wawoff2');
const fontkit = await import(require.resolve('fontkit'));
const ab = (b) => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);

/** The CLI's loader, bundled (its dependencies left as imports). */
async function loader() {
  const out = join(root, 'bench/.out/woff2-choice-loader.mjs');
  mkdirSync(dirname(out), { recursive: true });
  await build({ entryPoints: [join(root, 'src/cli/input/read-glyph.ts')], bundle: true, platform: 'node', format: 'esm', packages: 'external', outfile: out, logLevel: 'error' });
  return import(out);
}

/** opentype.js's commands in one form: [type, ...numbers]. */
const fromOpentype = (cmds) => cmds.map((c) => {
  switch (c.type) {
    case 'M': case 'L': return [c.type, c.x, c.y];
    case 'Q': return ['Q', c.x1, c.y1, c.x, c.y];
    case 'C': return ['C', c.x1, c.y1, c.x2, c.y2, c.x, c.y];
    default: return ['Z'];
  }
});
const FK = { moveTo: 'M', lineTo: 'L', quadraticCurveTo: 'Q', bezierCurveTo: 'C', closePath: 'Z' };
const fromFontkit = (cmds) => cmds.map((c) => [FK[c.command], ...c.args]);
/** Without zero-length lines (a line to the point it starts from). */
function dropDegenerate(cmds) {
  const out = [];
  let x = NaN, y = NaN, sx = NaN, sy = NaN;
  for (const c of cmds) {
    if (c[0] === 'L' && c[1] === x && c[2] === y) continue;
    if (c[0] === 'Z') [x, y] = [sx, sy];
    else [x, y] = c.slice(-2);
    if (c[0] === 'M') [sx, sy] = [x, y];
    out.push(c);
  }
  return out;
}
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

const otGlyphs = (font) => Array.from({ length: font.numGlyphs }, (_, i) => fromOpentype(font.glyphs.get(i).path.commands));
const fkGlyphs = (font) => Array.from({ length: font.numGlyphs }, (_, i) => fromFontkit(font.getGlyph(i).path.commands));
const viaWawoff2 = async (bytes) => { const s = await wawoff2.decompress(bytes); return opentype.parse(ab(s)); };

function median(xs) {
  const s = [...xs].sort((p, q) => p - q);
  return s[s.length >> 1];
}
async function timeIt(f, runs) {
  const ts = [];
  for (let i = 0; i < runs; i++) {
    const t = performance.now();
    await f();
    ts.push(performance.now() - t);
  }
  return median(ts);
}

/** One fuzz case in this process: 'typed' (an Error thrown), 'result', or what else happened. */
async function fuzzChild(which, file, seed, n) {
  const good = new Uint8Array(readFileSync(nm(file)));
  let s = seed >>> 0;
  const rnd = () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32);
  const counts = { threw: 0, result: 0, recovered: 0, notRecovered: 0 };
  let maxMs = 0;
  const run = async (b) => {
    if (which === 'a') {
      const f = fontkit.create(Buffer.from(b));
      for (let i = 0; i < f.numGlyphs; i++) f.getGlyph(i).path.commands;
    } else {
      const f = await viaWawoff2(b);
      for (let i = 0; i < f.numGlyphs; i++) f.glyphs.get(i).path.commands;
    }
  };
  for (let k = 0; k < n; k++) {
    let b;
    if (k % 2 === 0) b = good.slice(0, Math.floor(rnd() * good.length));
    else {
      b = good.slice();
      const flips = 1 + Math.floor(rnd() * 8);
      for (let j = 0; j < flips; j++) b[Math.floor(rnd() * b.length)] ^= 1 << Math.floor(rnd() * 8);
    }
    const t = performance.now();
    try {
      await run(b);
      counts.result++;
    } catch {
      counts.threw++;
    }
    maxMs = Math.max(maxMs, performance.now() - t);
    // Does an intact file still read after each damaged one (a decoder left in a bad state)?
    try {
      await run(good);
      counts.recovered++;
    } catch {
      counts.notRecovered++;
    }
  }
  return { ...counts, maxMs };
}

/** A WOFF2 with an honest small header whose brotli stream inflates to 256 MiB of zeros. */
function bomb() {
  const good = new Uint8Array(readFileSync(nm(FUZZ_FILES[0])));
  const start = good.length - new DataView(good.buffer).getUint32(20);
  const z = brotliCompressSync(Buffer.alloc(256 * 2 ** 20), { params: { [zlib.constants.BROTLI_PARAM_QUALITY]: 5 } });
  const b = new Uint8Array(start + z.length);
  b.set(good.subarray(0, start));
  b.set(z, start);
  const v = new DataView(b.buffer);
  v.setUint32(8, b.length);
  v.setUint32(20, z.length);
  return b;
}

if (values.child === 'bomb-a' || values.child === 'bomb-b') {
  const b = bomb();
  const t = performance.now();
  let outcome = 'read';
  try {
    if (values.child === 'bomb-a') fontkit.create(Buffer.from(b)).getGlyph(5).path.commands;
    else await viaWawoff2(b);
  } catch (e) {
    outcome = `threw "${String(e?.message ?? e).slice(0, 60)}"`;
  }
  process.stdout.write(JSON.stringify({ outcome, ms: performance.now() - t, rssMiB: process.resourceUsage().maxRSS / 1024 }));
  process.exit(0);
}

if (values.child) {
  const [which, file, seed, n] = values.child.split(',');
  const r = await fuzzChild(which, file, Number(seed), Number(n));
  process.stdout.write(JSON.stringify(r));
  process.exit(0);
}

// --- exactness -------------------------------------------------------------------------------
const { parseFont } = await loader();
const rows = [];
for (const f of FONTS) {
  const woff = new Uint8Array(readFileSync(nm(f.base + '.woff')));
  const woff2 = new Uint8Array(readFileSync(nm(f.base + '.woff2')));
  const ref = otGlyphs(parseFont(woff, f.base + '.woff'));
  const b = otGlyphs(await viaWawoff2(woff2));
  const a = fkGlyphs(fontkit.create(Buffer.from(woff2)));
  const count = (xs, eq) => xs.filter((g, i) => eq(g, ref[i])).length;
  rows.push({
    font: f.name, glyphs: ref.length,
    b: count(b, same),
    a: count(a, same),
    aLoose: count(a, (g, r) => same(dropDegenerate(g), dropDegenerate(r))),
  });
}
const cffRows = [];
for (const p of CFF) {
  const bytes = new Uint8Array(readFileSync(nm(p)));
  const b = otGlyphs(await viaWawoff2(bytes));
  const a = fkGlyphs(fontkit.create(Buffer.from(bytes)));
  cffRows.push({ font: p.split('/').pop(), glyphs: b.length, strict: a.filter((g, i) => same(g, b[i])).length, loose: a.filter((g, i) => same(dropDegenerate(g), dropDegenerate(b[i]))).length });
}

// --- time ------------------------------------------------------------------------------------
const RUNS = Number(values.runs);
const timeRows = [];
for (const p of [FONTS[0].base + '.woff2', FONTS[4].base + '.woff2', CFF[0]]) {
  const bytes = new Uint8Array(readFileSync(nm(p)));
  await viaWawoff2(bytes); // warm
  timeRows.push({
    font: p.split('/').pop(), kb: (bytes.length / 1024).toFixed(0),
    bDecode: await timeIt(() => wawoff2.decompress(bytes), RUNS),
    bAll: await timeIt(async () => otGlyphs(await viaWawoff2(bytes)), RUNS),
    aAll: await timeIt(() => fkGlyphs(fontkit.create(Buffer.from(bytes))), RUNS),
    aOne: await timeIt(() => fontkit.create(Buffer.from(bytes)).getGlyph(5).path.commands, RUNS),
    bOne: await timeIt(async () => (await viaWawoff2(bytes)).glyphs.get(5).path.commands, RUNS),
  });
}
/** The CLI's loader (this tree's read-glyph.ts): parseFont and one glyph, .woff against .woff2. */
const loaderRows = [];
for (const f of [FONTS[0], FONTS[4]]) {
  const woff = new Uint8Array(readFileSync(nm(f.base + '.woff')));
  const woff2 = new Uint8Array(readFileSync(nm(f.base + '.woff2')));
  const one = (bytes, file) => parseFont(bytes, file).glyphs.get(5).path.commands;
  one(woff, 'w'), one(woff2, 'w2'); // warm
  loaderRows.push({ font: f.name, woff: await timeIt(() => one(woff, 'x.woff'), RUNS), woff2: await timeIt(() => one(woff2, 'x.woff2'), RUNS) });
}
/** First decode in a fresh node process (module load included), median of a few processes. */
function coldMs(which) {
  const file = nm(FONTS[0].base + '.woff2');
  const code = which === 'a'
    ? `const t=performance.now();const fk=await import(${JSON.stringify(require.resolve('fontkit'))});const f=fk.create(require('fs').readFileSync(${JSON.stringify(file)}));f.getGlyph(5).path.commands;console.log(performance.now()-t)`
    : `const t=performance.now();const w=require(${JSON.stringify(require.resolve('wawoff2'))});const ot=require(${JSON.stringify(require.resolve('opentype.js'))});const s=await w.decompress(require('fs').readFileSync(${JSON.stringify(file)}));ot.parse(s.buffer.slice(s.byteOffset,s.byteOffset+s.byteLength)).glyphs.get(5).path.commands;console.log(performance.now()-t)`;
  const ts = [];
  for (let i = 0; i < 5; i++) ts.push(Number(execFileSync(process.execPath, ['--input-type=commonjs', '-e', `(async()=>{${code}})()`], { encoding: 'utf8' })));
  return median(ts);
}
const cold = { a: coldMs('a'), b: coldMs('b') };
/** opentype.js alone, the same way (what every font input pays today). */
const coldOt = median(Array.from({ length: 5 }, () => Number(execFileSync(process.execPath, ['-e', `const t=performance.now();require(${JSON.stringify(require.resolve('opentype.js'))});console.log(performance.now()-t)`], { encoding: 'utf8' }))));
const coldWasm = median(Array.from({ length: 5 }, () => Number(execFileSync(process.execPath, ['-e', `(async()=>{const t=performance.now();const w=require(${JSON.stringify(require.resolve('wawoff2'))});await w.decompress(new Uint8Array(0)).catch(()=>0);console.log(performance.now()-t)})()`], { encoding: 'utf8' }))));

// --- install and bundle size -----------------------------------------------------------------
/** The package and every package it depends on (as installed), with their sizes. */
function closure(name, from = root, seen = new Map()) {
  if (seen.has(name)) return seen;
  // Node's lookup: node_modules of the dependent package, then of each folder above it.
  let dir;
  for (let at = from; !dir; at = dirname(at)) {
    if (existsSync(join(at, 'node_modules', name, 'package.json'))) dir = join(at, 'node_modules', name);
    else if (at === dirname(at)) throw new Error(`${name} is not installed`);
  }
  seen.set(name, dir);
  const pkg = JSON.parse(readFileSync(join(dir, 'package.json'), 'utf8'));
  for (const d of Object.keys(pkg.dependencies ?? {})) closure(d, dir, seen);
  return seen;
}
const du = (dirs) => execFileSync('du', ['-sck', ...dirs], { encoding: 'utf8' }).trim().split('\n').pop().split('\t')[0];
const install = {};
for (const p of ['fontkit', 'wawoff2', 'opentype.js']) {
  const c = closure(p);
  install[p] = { deps: c.size - 1, kb: Number(du([...c.values()])), names: [...c.keys()].slice(1).join(', ') };
}
async function bundleKb(contents, platform) {
  let r, note = '';
  try {
    r = await build({ stdin: { contents, resolveDir: root, loader: 'js' }, bundle: true, minify: true, platform, format: 'esm', write: false, logLevel: 'silent' });
  } catch (e) {
    // A browser build that imports Node's modules: retried with them left out, and said so.
    const missing = [...new Set(e.errors.map((x) => /Could not resolve "([^"]+)"/.exec(x.text)?.[1]).filter(Boolean))];
    if (missing.length === 0) throw e;
    r = await build({ stdin: { contents, resolveDir: root, loader: 'js' }, bundle: true, minify: true, platform, format: 'esm', write: false, logLevel: 'silent', external: missing });
    note = `; only with ${missing.join(', ')} left out: the bundler cannot resolve them`;
  }
  const t = r.outputFiles[0].contents;
  return `${(t.length / 1024).toFixed(0)} KiB (${(gzipSync(t).length / 1024).toFixed(0)} gz${note})`;
}
const bundles = {
  a: { node: await bundleKb("import * as fk from 'fontkit'; export const f = (b) => fk.create(b);", 'node'), browser: await bundleKb("import * as fk from 'fontkit'; export const f = (b) => fk.create(b);", 'browser') },
  b: { node: await bundleKb("import d from 'wawoff2/decompress.js'; export const f = d;", 'node'), browser: await bundleKb("import d from 'wawoff2/decompress.js'; export const f = d;", 'browser') },
  ot: { node: await bundleKb("import ot from 'opentype.js'; export const f = ot.parse;", 'node') },
};

// --- robustness ------------------------------------------------------------------------------
const FUZZ = Number(values.fuzz);
const fuzz = {};
for (const which of ['a', 'b']) {
  fuzz[which] = [];
  for (const [i, file] of FUZZ_FILES.entries()) {
    const t = performance.now();
    const r = spawnSync(process.execPath, [import.meta.filename, '--child', `${which},${file},${1000 + i},${FUZZ}`], { encoding: 'utf8', timeout: 300_000 });
    const ms = performance.now() - t;
    const stderrLines = r.stderr.split('\n').filter(Boolean).length;
    if (r.status !== 0) fuzz[which].push({ file, outcome: `child ended: status ${r.status} signal ${r.signal} after ${ms.toFixed(0)} ms`, stderrLines });
    else fuzz[which].push({ file, ...JSON.parse(r.stdout), stderrLines });
  }
}

const bombs = {};
for (const w of ['a', 'b']) {
  const r = spawnSync(process.execPath, [import.meta.filename, '--child', `bomb-${w}`], { encoding: 'utf8', timeout: 300_000 });
  bombs[w] = r.status === 0 ? JSON.parse(r.stdout) : { outcome: `child ended: status ${r.status} signal ${r.signal}`, ms: NaN, rssMiB: NaN };
}

// --- report ----------------------------------------------------------------------------------
const ms = (v) => `${v.toFixed(1)} ms`;
console.log('## Exactness: glyphs whose commands equal the .woff\'s through the CLI loader\n');
console.log('| font | glyphs | (b) wawoff2 → opentype.js | (a) fontkit, as is | (a) fontkit, zero-length L dropped |');
console.log('| --- | ---: | ---: | ---: | ---: |');
for (const r of rows) console.log(`| ${r.font} | ${r.glyphs} | ${r.b} | ${r.a} | ${r.aLoose} |`);
console.log('\n## CFF (Font Awesome, .woff2 only): fontkit against wawoff2 → opentype.js\n');
console.log('| font | glyphs | equal as is | equal, zero-length L dropped |');
console.log('| --- | ---: | ---: | ---: |');
for (const r of cffRows) console.log(`| ${r.font} | ${r.glyphs} | ${r.strict} | ${r.loose} |`);
console.log(`\n## Time (median of ${RUNS} runs, warm)\n`);
console.log('| file | KiB | (b) decompress only | (b) decompress + parse + every glyph | (b) + one glyph | (a) create + every glyph | (a) create + one glyph |');
console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const r of timeRows) console.log(`| ${r.font} | ${r.kb} | ${ms(r.bDecode)} | ${ms(r.bAll)} | ${ms(r.bOne)} | ${ms(r.aAll)} | ${ms(r.aOne)} |`);
console.log('\nThe CLI loader (src/cli/input/read-glyph.ts: parseFont + one glyph), .woff against .woff2:\n');
console.log('| font | .woff (zlib → opentype.js) | .woff2 (wawoff2 → opentype.js) |');
console.log('| --- | ---: | ---: |');
for (const r of loaderRows) console.log(`| ${r.font} | ${ms(r.woff)} | ${ms(r.woff2)} |`);
console.log(`\nCold, fresh process, first glyph of Tinos (median of 5): (a) ${ms(cold.a)}, (b) ${ms(cold.b)}; opentype.js require alone ${ms(coldOt)}; wawoff2 load + WebAssembly instantiation alone ${ms(coldWasm)}`);
console.log('\n## Install size (package + dependencies, du) and bundle size (esbuild, minified)\n');
console.log('| package | deps | installed | bundle, node | bundle, browser |');
console.log('| --- | ---: | ---: | ---: | ---: |');
console.log(`| fontkit | ${install.fontkit.deps} (${install.fontkit.names}) | ${install.fontkit.kb} KiB | ${bundles.a.node} | ${bundles.a.browser} |`);
console.log(`| wawoff2 | ${install.wawoff2.deps} (${install.wawoff2.names}) | ${install.wawoff2.kb} KiB | ${bundles.b.node} | ${bundles.b.browser} |`);
console.log(`| opentype.js (already a dependency) | ${install['opentype.js'].deps} | ${install['opentype.js'].kb} KiB | ${bundles.ot.node} | |`);
console.log(`\n## Robustness: ${FUZZ} cases per file (half truncations, half 1–8 bit flips), each followed by the intact file\n`);
console.log('| candidate | file | threw | read without error | intact file read after | not after | slowest case | lines on stderr |');
console.log('| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const w of ['a', 'b']) for (const r of fuzz[w]) {
  if (r.outcome) console.log(`| ${w} | ${r.file.split('/').pop()} | ${r.outcome} | | | | | ${r.stderrLines} |`);
  else console.log(`| ${w} | ${r.file.split('/').pop()} | ${r.threw} | ${r.result} | ${r.recovered} | ${r.notRecovered} | ${ms(r.maxMs)} | ${r.stderrLines} |`);
}
console.log('\nA brotli bomb (small honest header, a 0.4 KiB stream of 256 MiB of zeros), fresh process:\n');
for (const w of ['a', 'b']) console.log(`- (${w}) ${bombs[w].outcome} after ${ms(bombs[w].ms)}, peak RSS ${bombs[w].rssMiB.toFixed(0)} MiB`);
