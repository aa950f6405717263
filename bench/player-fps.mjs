// How many glyph morphs, animating at once on one canvas, hold 60 fps in headless Chromium?
// Not a test. `npm run bench` runs it last (scripts/run-bench.mjs; `npm run bench player-fps`
// alone), or by hand: node bench/player-fps.mjs [--seconds 2] [--size 64]
// It blends 16 Tinos glyph pairs with the core (bundled by esbuild), bundles the player for the
// browser, and in a page with an uncapped requestAnimationFrame loop (--disable-frame-rate-limit
// --disable-gpu-vsync, so the loop runs as fast as it can rather than at the display's 60 Hz)
// draws N morphs per frame: one clearRect, then per morph setTransform + beginPath + drawAt +
// fill, each at its own phase of a 1-second back-and-forth. N is searched (doubling, then
// bisection) for the largest count whose frame rate (median of 3 runs) is still ≥ 60 fps. Glyphs
// are drawn `size` CSS px tall, tiled over a 1280×720 canvas at device pixel ratio 1 (CPU raster:
// --disable-gpu, as in the tests).
//
// Then, apart from that search, what the player itself costs (--part batch; --part fps runs only
// the search): for N = 500 and 1,000 morphs, every frame builds ONE Path2D holding all N and
// times with performance.now() the script part (building the path) apart from the raster part
// (clearRect, fill, and a 1 × 1 getImageData, which waits for the raster to finish): medians
// over --frames frames after a warm-up, median of 3 runs, each run in a fresh page (as an app
// draws one way, not three in turn). Two ways of placing each morph in its
// cell: 'addPath', the plain player as a real app would use it (drawAt into a Path2D of its own,
// then addPath with the cell's DOMMatrix: the canvas API's way of placing a path, the morph's
// coordinates stay the document's); and 'placed', shapeblend/player/batch (drawPlacedAt moves
// each point in JS straight into the frame's path, with close: false since the path is only
// filled); and 'calls', the placed frame's moveTo and bezierCurveTo calls recorded first (not
// timed) and replayed alone into the frame's path: what the browser's path calls cost by
// themselves, the least script time any player could take for these segments. Not timed: drawAt
// into the frame's path through a sink that places the points but
// keeps closePath, which in Chromium 156 costs time in proportion to the path's length
// (measured: 180 ms per frame at 500 morphs, 660 ms at 1,000).
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { build } from 'esbuild';
import { chromium } from 'playwright-core';

const root = resolve(import.meta.dirname, '..');
const { values } = parseArgs({ options: { seconds: { type: 'string', default: '2' }, size: { type: 'string', default: '64' }, part: { type: 'string', default: 'all' }, frames: { type: 'string', default: '90' } } });
if (!['all', 'fps', 'batch'].includes(values.part)) throw new Error(`--part: expected all, fps or batch, got ${values.part}`);
const PART = values.part;
const FRAMES = Number(values.frames);
const SECONDS = Number(values.seconds);
const SIZE = Number(values.size);

// The core, bundled for Node into bench/.out (ignored by git) so that its packages resolve.
const out = join(root, 'bench/.out');
mkdirSync(out, { recursive: true });
await build({ entryPoints: [join(root, 'src/index.ts')], bundle: true, platform: 'node', format: 'esm', packages: 'external', outfile: join(out, 'core-for-fps.mjs'), logLevel: 'error' });
const { blend } = await import(join(out, 'core-for-fps.mjs'));
const tinos = JSON.parse(readFileSync(join(root, 'test/fixtures/glyphs/tinos.json'), 'utf8')).glyphs;
const byChar = (c) => tinos.find((g) => g.char === c).d;
const PAIRS = ['AB', 'CD', 'EF', 'GH', 'IJ', 'KL', 'MN', 'OP', 'QR', 'ST', 'UV', 'WX', 'YZ', 'ab', 'eo', 'gs'];
const t0 = performance.now();
const docs = PAIRS.map(([a, b]) => blend(byChar(a), byChar(b)));
const blendMs = performance.now() - t0;
const spans = docs.map((d) => d.contours.reduce((s, c) => s + (c.from.points.length / 2 - 3), 0));

// The player and its intrinsic path: the quality guard gives a contour that would cross itself
// the intrinsic path, and such a document cannot be drawn without it.
const player = await build({
  stdin: { contents: "export * from './src/player/index.ts'; export { intrinsic } from './src/player/intrinsic.ts'; export { drawPlacedAt } from './src/player/batch.ts';", resolveDir: root, loader: 'ts' },
  bundle: true, format: 'iife', globalName: 'SB', write: false, minify: true, logLevel: 'error',
});
const playerJs = player.outputFiles[0].text;

const profile = mkdtempSync(join(tmpdir(), 'shapeblend-fps-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1280, height: 720 },
  deviceScaleFactor: 1,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-frame-rate-limit', '--disable-gpu-vsync'],
});
try {
  // A page with the canvas, the player and the documents. Each batch run below gets a fresh
  // one: the JIT's record of which kinds of sink a call site has seen is per page, and a page
  // that drew through a recording sink would slow the next mode's path calls.
  const setUp = async (page) => {
    await page.setContent('<!doctype html><html><head><link rel="icon" href="data:,"></head><body style="margin:0"><canvas id="c" width="1280" height="720"></canvas></body></html>');
    await page.addScriptTag({ content: playerJs });
    await page.evaluate(({ docs, size }) => {
      const ctx = document.getElementById('c').getContext('2d');
      // Fit each document's both-ends control-point box into a size × size cell.
      const cells = docs.map((d) => {
        let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
        for (const c of d.contours) for (const p of [c.from.points, c.to.points]) for (let i = 0; i < p.length; i += 2) {
          x0 = Math.min(x0, p[i]); x1 = Math.max(x1, p[i]); y0 = Math.min(y0, p[i + 1]); y1 = Math.max(y1, p[i + 1]);
        }
        const s = size / Math.max(x1 - x0, y1 - y0);
        return { s, x0, y0 };
      });
      const cols = Math.floor(1280 / size), rows = Math.floor(720 / size);
      window.run = (n, ms) => new Promise((done) => {
        let frames = 0, start = 0, work = 0;
        const frame = (now) => {
          try { draw(now); } catch (e) { done({ fps: NaN, scriptMsPerFrame: NaN, error: String(e) }); }
        };
        const draw = (now) => {
          const w0 = performance.now();
          ctx.setTransform(1, 0, 0, 1, 0, 0);
          ctx.clearRect(0, 0, 1280, 720);
          ctx.fillStyle = '#000';
          for (let i = 0; i < n; i++) {
            const k = i % docs.length, c = cells[k], slot = i % (cols * rows), layer = Math.floor(i / (cols * rows));
            const ox = (slot % cols) * size + (layer % 4) * 3, oy = Math.floor(slot / cols) * size + (layer % 3) * 3;
            const t = 0.5 - 0.5 * Math.cos(2 * Math.PI * (now / 1000 + i / n));
            ctx.setTransform(c.s, 0, 0, c.s, ox - c.x0 * c.s, oy - c.y0 * c.s);
            ctx.beginPath();
            SB.drawAt(ctx, docs[k], t, { intrinsic: SB.intrinsic });
            ctx.fill(docs[k].fillRule);
          }
          work += performance.now() - w0;
          if (!start) start = now;
          else frames++;
          if (now - start < ms) requestAnimationFrame(frame);
          else done({ fps: (frames * 1000) / (now - start), scriptMsPerFrame: work / (frames + 1) });
        };
        requestAnimationFrame(frame);
      });
      // The script-time measurement: cell i's placement as a DOMMatrix, made once (a real app
      // keeps its layout between frames).
      const place = (i) => {
        const c = cells[i % docs.length], slot = i % (cols * rows), layer = Math.floor(i / (cols * rows));
        const ox = (slot % cols) * size + (layer % 4) * 3, oy = Math.floor(slot / cols) * size + (layer % 3) * 3;
        return { s: c.s, e: ox - c.x0 * c.s, f: oy - c.y0 * c.s };
      };
      const rule = docs[0].fillRule;
      if (docs.some((d) => d.fillRule !== rule)) throw new Error('one Path2D per frame needs one fill rule');
      const median = (xs) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];
      window.batch = (n, frames, mode) => new Promise((done) => {
        const mats = Array.from({ length: n }, (_, i) => place(i)).map((p) => new DOMMatrix([p.s, 0, 0, p.s, p.e, p.f]));
        const o = { intrinsic: SB.intrinsic }, placed = { intrinsic: SB.intrinsic, close: false };
        // A sink that records a frame's calls as numbers (0 x y for moveTo, 1 and six for bezierCurveTo).
        const rec = {
          q: new Float64Array(1 << 20), n: 0, segments: 0,
          grow() { if (this.n + 7 > this.q.length) { const g = new Float64Array(2 * this.q.length); g.set(this.q); this.q = g; } },
          moveTo(x, y) { this.grow(); const q = this.q; q[this.n] = 0; q[this.n + 1] = x; q[this.n + 2] = y; this.n += 3; },
          bezierCurveTo(a, b, c, d, e, f) { this.grow(); const q = this.q; q[this.n] = 1; q[this.n + 1] = a; q[this.n + 2] = b; q[this.n + 3] = c; q[this.n + 4] = d; q[this.n + 5] = e; q[this.n + 6] = f; this.n += 7; this.segments++; },
          closePath() {},
        };
        const warm = 15, script = [], raster = [];
        let f = 0;
        const frame = () => {
          try {
            // Frame f of a 60 Hz clock, so that every run draws the same frames.
            const sec = f / 60;
            // 'calls': the same frame as 'placed', its path calls recorded first (not timed), then
            // replayed alone into the frame's Path2D: what Chromium's own moveTo and
            // bezierCurveTo cost, the least script time any player could take for these segments.
            let ops = 0;
            if (mode === 'calls') {
              rec.n = 0;
              rec.segments = 0;
              for (let i = 0; i < n; i++) SB.drawPlacedAt(rec, docs[i % docs.length], 0.5 - 0.5 * Math.cos(2 * Math.PI * (sec + i / n)), mats[i], placed);
              ops = rec.n;
            }
            const s0 = performance.now();
            const path = new Path2D();
            if (mode === 'calls') {
              const q = rec.q;
              for (let k = 0; k < ops; ) {
                if (q[k] === 0) path.moveTo(q[k + 1], q[k + 2]), (k += 3);
                else path.bezierCurveTo(q[k + 1], q[k + 2], q[k + 3], q[k + 4], q[k + 5], q[k + 6]), (k += 7);
              }
            } else if (mode === 'addPath') {
              for (let i = 0; i < n; i++) {
                const one = new Path2D();
                SB.drawAt(one, docs[i % docs.length], 0.5 - 0.5 * Math.cos(2 * Math.PI * (sec + i / n)), o);
                path.addPath(one, mats[i]);
              }
            } else {
              for (let i = 0; i < n; i++) SB.drawPlacedAt(path, docs[i % docs.length], 0.5 - 0.5 * Math.cos(2 * Math.PI * (sec + i / n)), mats[i], placed);
            }
            const s1 = performance.now();
            ctx.setTransform(1, 0, 0, 1, 0, 0);
            ctx.clearRect(0, 0, 1280, 720);
            ctx.fillStyle = '#000';
            ctx.fill(path, rule);
            // Reading a pixel back makes the canvas finish its raster first.
            ctx.getImageData(0, 0, 1, 1);
            const s2 = performance.now();
            if (f >= warm) script.push(s1 - s0), raster.push(s2 - s1);
            if (++f < warm + frames) requestAnimationFrame(frame);
            else done({ scriptMs: median(script), rasterMs: median(raster), segments: mode === 'calls' ? rec.segments : undefined });
          } catch (e) {
            done({ error: String(e) });
          }
        };
        requestAnimationFrame(frame);
      });
    }, { docs, size: SIZE });
  };
  const page = context.pages()[0] ?? (await context.newPage());
  await setUp(page);

  const measure = async (n) => {
    const r = await page.evaluate(({ n, ms }) => window.run(n, ms), { n, ms: SECONDS * 1000 });
    if (r.error) throw new Error(`a frame threw in the page: ${r.error}`);
    return r;
  };
  const log = [];
  // Median of three runs: the machines are small and shared, single runs are noisy.
  const probe = async (n) => {
    const runs = [];
    for (let k = 0; k < 3; k++) runs.push(await measure(n));
    runs.sort((a, b) => a.fps - b.fps);
    const r = runs[1];
    log.push({ n, fps: Math.round(r.fps), scriptMsPerFrame: +r.scriptMsPerFrame.toFixed(2) });
    console.log(`N = ${String(n).padStart(5)}: ${r.fps.toFixed(1)} fps (script ${r.scriptMsPerFrame.toFixed(2)} ms/frame)`);
    return r.fps;
  };
  // Earlier fields of the results file are kept when only one part runs.
  const file = join(root, 'bench/results/player-fps.json');
  let result = {};
  try {
    result = JSON.parse(readFileSync(file, 'utf8'));
  } catch {}
  result = { ...result, pairs: docs.length, spans: [Math.min(...spans), Math.max(...spans)], size: SIZE };
  if (PART !== 'batch') {
    await measure(16); // warm-up: JIT, prepared documents
    const empty = await probe(0);
    let lo = 0, hi = 16;
    while ((await probe(hi)) >= 60) {
      lo = hi;
      hi *= 2;
    }
    while (hi - lo > Math.max(4, lo * 0.05)) {
      const mid = Math.round((lo + hi) / 2);
      if ((await probe(mid)) >= 60) lo = mid;
      else hi = mid;
    }
    console.log(`\n${docs.length} Tinos glyph morphs (${Math.min(...spans)}–${Math.max(...spans)} cubic spans each; blended in ${Math.round(blendMs)} ms), drawn ${SIZE} px tall:`);
    console.log(`empty loop ${empty.toFixed(0)} fps; largest N holding ≥ 60 fps: ${lo} (first failing: ${hi}); load average ${loadavg()[0].toFixed(1)}`);
    result = { ...result, emptyFps: Math.round(empty), largestAt60: lo, firstFailing: hi, load: loadavg()[0], probes: log };
  }
  if (PART !== 'fps') {
    // Script and raster ms per frame (median over FRAMES frames), median of 3 runs each, the
    // runs of both ways and both counts interleaved so that a busy spell of the machine does not
    // fall on one of them only.
    const batch = async (n, mode) => {
      const fresh = await context.newPage();
      try {
        await setUp(fresh);
        const r = await fresh.evaluate(({ n, frames, mode }) => window.batch(n, frames, mode), { n, frames: FRAMES, mode });
        if (r.error) throw new Error(`a frame threw in the page: ${r.error}`);
        return r;
      } finally {
        await fresh.close();
      }
    };
    const counts = [500, 1000], modes = ['addPath', 'placed', 'calls'];
    const runs = {};
    for (let k = 0; k < 3; k++) for (const n of counts) for (const mode of modes) (runs[`${n} ${mode}`] ??= []).push(await batch(n, mode));
    const mid = (xs) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];
    const rows = counts.flatMap((n) => modes.map((mode) => {
      const r = runs[`${n} ${mode}`];
      return { n, placement: mode, ...(mode === 'calls' ? { segments: r[0].segments } : {}), scriptMs: +mid(r.map((x) => x.scriptMs)).toFixed(2), rasterMs: +mid(r.map((x) => x.rasterMs)).toFixed(2), scriptRuns: r.map((x) => +x.scriptMs.toFixed(2)) };
    }));
    console.log(`\nOne Path2D per frame holding N morphs (placed by drawAt + addPath with a DOMMatrix, or by drawPlacedAt; 'calls': the placed frame's moveTo and bezierCurveTo calls alone, replayed from a record), ${SIZE} px tall; median ms/frame over ${FRAMES} frames, median of 3 runs:`);
    console.log('    N  placement  script ms  raster ms   (script, each run)');
    for (const r of rows) console.log(`${String(r.n).padStart(5)}  ${r.placement.padEnd(9)}  ${r.scriptMs.toFixed(2).padStart(9)}  ${r.rasterMs.toFixed(2).padStart(9)}   (${r.scriptRuns.join(', ')})`);
    for (const n of counts) {
      const placedMs = rows.find((r) => r.n === n && r.placement === 'placed').scriptMs, calls = rows.find((r) => r.n === n && r.placement === 'calls');
      console.log(`N = ${n}: ${calls.segments} curve segments a frame; the path calls alone ${calls.scriptMs.toFixed(2)} ms, the player's own script ${(placedMs - calls.scriptMs).toFixed(2)} ms of the placed frame's ${placedMs.toFixed(2)}`);
    }
    console.log(`load average ${loadavg()[0].toFixed(1)}`);
    result = { ...result, batch: { frames: FRAMES, load: loadavg()[0], rows } };
  }
  mkdirSync(join(root, 'bench/results'), { recursive: true });
  writeFileSync(file, `${JSON.stringify(result, null, 2)}\n`);
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
