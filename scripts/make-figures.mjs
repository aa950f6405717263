// `npm run figures`: the README figures, generated from the package itself.
//
// How: esbuild bundles the package's own TypeScript source (blend(), the player's pathAt, the
// demo's blendInsight: correspondence and lattice; see demo/blend-insight.ts) into
// bench/.out/figures.mjs (git-ignored; no `npm run build` needed), this script imports it, draws
// each figure as SVG into docs/figures/, and renders every SVG to PNG with @resvg/resvg-js (an
// optionalDependency of the package; without it only the SVGs are written). Text is set in
// DejaVu Sans, loaded from /usr/share/fonts when present (system fonts otherwise).
//
// Deterministic: the same source gives byte-identical SVGs (blend() is deterministic, numbers are
// written with fixed rounding, nothing depends on time or locale) and, with the same font file
// and resvg version, identical PNGs.
//
// Figures (docs/figures/):
//   blend-strip.svg/.png     Courier Prime "a" → Tinos "a" and mdi/cog → bi/gear-fill, 7 frames each
//   contact-sheet.svg/.png   ten Courier Prime → Tinos glyph pairs at t = 0, ¼, ½, ¾, 1
//   correspondence.svg/.png  both ends of "R" overlaid, coloured lines between corresponding knots
//   lattice.svg/.png         the lattice of the "R" outline pair with the least-work path
//   sequence.svg/.png        a three-step sequence of @mdi/svg weather icons, sunny → night →
//                            cloudy → sunny, as blendSequence makes it and the sequence player draws it
//   toggles.svg/.png         four @mdi/svg toggles, the least-work blend over the guard's (which
//                            keeps the ink both ends share still), with the shared ink kept
//   line-icons.svg/.png      five line icons drawn as filled outlines (Carbon, Fluent, Material
//                            Symbols): the filled blend, and the guard's blend of their centre lines
//                            (docs/design.md §6.9), with each one's largest line-weight drift
//   text-morph.svg/.png      words blended letter by letter across two typefaces (shapeblend/text:
//                            shapeFromText, blendText), Courier Prime → Tinos and Inter → Tinos, from
//                            the @fontsource WOFF2 files, 7 frames each
//
// `node scripts/make-figures.mjs --review DIR` also writes contact sheets of every glyph pair and
// every icon pair into DIR (for looking at the blends; not committed). `--only NAME` writes only
// the figure NAME (e.g. text-morph), leaving the others as they are.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const root = resolve(import.meta.dirname, '..');
const outDir = join(root, 'docs/figures');
const bundle = join(root, 'bench/.out/figures.mjs');
const reviewAt = process.argv.indexOf('--review');
const reviewDir = reviewAt > 0 ? resolve(process.argv[reviewAt + 1] ?? 'figures-review') : null;
const onlyAt = process.argv.indexOf('--only');
const only = onlyAt > 0 ? process.argv[onlyAt + 1] : null;

// ---- the package, bundled from source ---------------------------------------------------------

mkdirSync(join(root, 'bench/.out'), { recursive: true });
const entry = [
  "export { blendInsight } from './demo/blend-insight.ts';",
  "export { glyphPair, iconPair, GLYPH_CHARS, ICON_PAIRS } from './demo/pairs.ts';",
  "export { heatColour, heatScale, linkColour } from './demo/colours.ts';",
  "export { pathAt } from './src/player/index.ts';",
  "export { blend } from './src/blend/blend.ts';",
  "export { blendSequence } from './src/blend/blend-sequence.ts';",
  "export { sequencePathAt, sequencePlace } from './src/player/sequence.ts';",
  "export { judgeInk } from './src/analyze/ink.ts';",
  "export { frameContours } from './src/frame/frame-contours.ts';",
  "export { intrinsic } from './src/player/intrinsic.ts';",
  "export { readSvg } from './src/cli/input/read-svg.ts';",
  // The Node entry of shapeblend/text: it reads WOFF2 (the @fontsource files).
  "export { shapeFromText, blendText } from './src/text/node.ts';",
].join('\n');
execFileSync(join(root, 'node_modules/.bin/esbuild'), ['--bundle', '--platform=node', '--format=esm', '--loader=ts', `--sourcefile=figures-entry.ts`, `--outfile=${bundle}`, '--log-level=error', '--packages=external'], {
  input: entry,
  cwd: root,
  stdio: ['pipe', 'inherit', 'inherit'],
});
const sb = await import(pathToFileURL(bundle).href);

// ---- SVG helpers -----------------------------------------------------------------------------------

const FONT = 'DejaVu Sans';
const FONT_FILES = ['DejaVuSans.ttf', 'DejaVuSans-Bold.ttf'].map((f) => `/usr/share/fonts/truetype/dejavu/${f}`);
const INK = '#1d2433';
const MUTED = '#667085';
const FROM = '#2746a6';
const TO = '#d9650b';
const MID = '#3a4356';

const n3 = (v) => String(Math.round(v * 1000) / 1000);
/** Path data with one decimal: a tenth of a unit of a 1000-unit shape is far below a figure's pixel. */
const d1 = (d) => d.replace(/-?\d+\.\d+/g, (m) => String(Math.round(Number(m) * 10) / 10));
const esc = (s) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
const text = (x, y, s, { size = 13, fill = INK, anchor = 'start', weight = 'normal' } = {}) =>
  `<text x="${n3(x)}" y="${n3(y)}" font-family="${FONT}" font-size="${size}" fill="${fill}" text-anchor="${anchor}"${weight === 'normal' ? '' : ` font-weight="${weight}"`}>${esc(s)}</text>`;
const svgDoc = (w, h, body) =>
  `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">\n<rect width="${w}" height="${h}" fill="#ffffff"/>\n${body.join('\n')}\n</svg>\n`;

/**
 * A frame of a blend drawn into the square cell (x, y, size): the pair's viewBox mapped onto it.
 * Path data stays in the shape's units, under a transform, so the frame is the player's own output.
 */
function frame(pair, doc, t, x, y, size, fill) {
  const [vx, vy, vw] = pair.viewBox;
  const k = size / vw;
  const parts = [];
  parts.push(`<rect x="${n3(x)}" y="${n3(y)}" width="${n3(size)}" height="${n3(size)}" rx="6" fill="#f7f8fb"/>`);
  const tr = `translate(${n3(x - vx * k)} ${n3(y - vy * k)}) scale(${n3(k * 1e4) / 1e4})`;
  if (pair.baseline !== undefined) {
    parts.push(`<line x1="${n3(x)}" x2="${n3(x + size)}" y1="${n3(y + (pair.baseline - vy) * k)}" y2="${n3(y + (pair.baseline - vy) * k)}" stroke="#dde1ea" stroke-width="1"/>`);
  }
  const s = doc.stroke;
  // A stroke document is stroked at the frame's width (the centre lines of line icons, §6.9).
  const paint = s
    ? `fill="none" stroke="${fill}" stroke-width="${n3((1 - t) * s.width[0] + t * s.width[1])}" stroke-linecap="${s.cap}" stroke-linejoin="${s.join}"`
    : `fill="${fill}" fill-rule="${doc.fillRule}"`;
  parts.push(`<path transform="${tr}" ${paint} d="${d1(sb.pathAt(doc, t, { intrinsic: sb.intrinsic }))}"/>`);
  return parts.join('\n');
}

const fillAt = (k, n) => (k === 0 ? FROM : k === n - 1 ? TO : MID);
const gcd = (a, b) => (b ? gcd(b, a % b) : a);
const tLabel = (k, n) => (k === 0 ? 't = 0' : k === n - 1 ? '1' : `${k / gcd(k, n - 1)}/${(n - 1) / gcd(k, n - 1)}`);

/** One row of frames t = k/(n−1) with a title above. Returns [svg parts, height]. */
function strip(pair, doc, n, x, y, size, gap, title) {
  const parts = [text(x, y + 14, title, { size: 14, weight: 'bold' })];
  const top = y + 24;
  for (let k = 0; k < n; k++) {
    const cx = x + k * (size + gap);
    parts.push(frame(pair, doc, k / (n - 1), cx, top, size, fillAt(k, n)));
    parts.push(text(cx + size / 2, top + size + 15, tLabel(k, n), { size: 11, fill: MUTED, anchor: 'middle' }));
  }
  return [parts, 24 + size + 22];
}

const DEFAULTS = {};
const insightOf = (pair) => sb.blendInsight(pair.from, pair.to, DEFAULTS, () => 0);

// ---- (a) the blend strip ---------------------------------------------------------------------------

function blendStrip() {
  const rows = [
    [sb.glyphPair('a'), 'Courier Prime “a” → Tinos “a”'],
    [sb.iconPair('mdi/cog', 'bi/gear-fill'), 'Material Design Icons cog → Bootstrap Icons gear-fill'],
  ];
  const size = 116, gap = 10, pad = 18, n = 7;
  const width = pad * 2 + n * size + (n - 1) * gap;
  let y = pad - 4;
  const body = [];
  for (const [pair, title] of rows) {
    const [parts, h] = strip(pair, insightOf(pair).doc, n, pad, y, size, gap, title);
    body.push(...parts);
    y += h + 8;
  }
  return svgDoc(width, Math.ceil(y + pad - 10), body);
}

// ---- (b) the contact sheet -------------------------------------------------------------------------

function contactSheet(pairs, columns = 2, n = 5, size = 84) {
  const gap = 6, pad = 18, colGap = 34, rowH = 24 + size + 22 + 10;
  const colW = n * size + (n - 1) * gap;
  const rows = Math.ceil(pairs.length / columns);
  const width = pad * 2 + columns * colW + (columns - 1) * colGap;
  const body = [];
  pairs.forEach(([pair, title, note], i) => {
    const c = i % columns, r = Math.floor(i / columns);
    const x = pad + c * (colW + colGap), y = pad - 4 + r * rowH;
    const ins = insightOf(pair);
    const [parts] = strip(pair, ins.doc, n, x, y, size, gap, title);
    body.push(...parts);
    const a = ins.analysis;
    const verdict = note ?? (a ? `${a.clean ? 'clean' : `crossings in ${a.selfCrossingFrames + a.mutualCrossingFrames} of ${a.frames} frames`} · least area ${Math.round(a.minAreaRatio * 100)} % · work ${Number(ins.doc.work.total.toPrecision(3))}` : '');
    body.push(text(x + colW, y + 14, verdict, { size: 10.5, fill: a && !a.clean ? '#b42318' : MUTED, anchor: 'end' }));
  });
  return svgDoc(width, pad * 2 - 8 + rows * rowH - 10, body);
}

const SHEET_GLYPHS = [...'aegkRSBQ28'];

// ---- (c) the correspondence -------------------------------------------------------------------------

function correspondence(pair, ins) {
  const size = 560, pad = 18, top = 52;
  const [vx, vy, vw] = pair.viewBox;
  const k = size / vw;
  const X = (x) => n3(pad + (x - vx) * k);
  const Y = (y) => n3(top + (y - vy) * k);
  const doc = ins.doc;
  const tr = `translate(${n3(pad - vx * k)} ${n3(top - vy * k)}) scale(${n3(k * 1e4) / 1e4})`;
  const body = [
    text(pad, 22, `Corresponding knots of ${pair.from.label} (blue) and ${pair.to.label} (orange)`, { size: 13, weight: 'bold' }),
    text(pad, 40, 'the i-th knot of one end moves to the i-th knot of the other; the colour runs along each contour', { size: 11.5, fill: MUTED }),
  ];
  body.push(`<rect x="${pad}" y="${top}" width="${size}" height="${size}" rx="8" fill="#fbfcfe" stroke="#e3e6ee"/>`);
  if (pair.baseline !== undefined) body.push(`<line x1="${pad}" x2="${pad + size}" y1="${Y(pair.baseline)}" y2="${Y(pair.baseline)}" stroke="#dde1ea"/>`);
  body.push(`<path transform="${tr}" d="${d1(sb.pathAt(doc, 0))}" fill="${FROM}" fill-opacity="0.08" stroke="${FROM}" stroke-width="${n3(1.6 / k)}"/>`);
  body.push(`<path transform="${tr}" d="${d1(sb.pathAt(doc, 1))}" fill="${TO}" fill-opacity="0.08" stroke="${TO}" stroke-width="${n3(1.6 / k)}"/>`);
  const lines = [], dots = [];
  ins.links.forEach((l) => {
    const m = l.from.length / 2;
    for (let i = 0; i < m; i++) {
      const c = sb.linkColour(i, m);
      lines.push(`<line x1="${X(l.from[2 * i])}" y1="${Y(l.from[2 * i + 1])}" x2="${X(l.to[2 * i])}" y2="${Y(l.to[2 * i + 1])}" stroke="${c}"/>`);
      dots.push(`<circle cx="${X(l.from[2 * i])}" cy="${Y(l.from[2 * i + 1])}" r="2.3" fill="${c}" stroke="${FROM}" stroke-width="0.8"/>`);
      dots.push(`<circle cx="${X(l.to[2 * i])}" cy="${Y(l.to[2 * i + 1])}" r="2.3" fill="${c}" stroke="${TO}" stroke-width="0.8"/>`);
    }
  });
  body.push(`<g stroke-width="1.1" stroke-opacity="0.85">`, ...lines, '</g>', ...dots);
  return svgDoc(size + 2 * pad, top + size + pad, body);
}

// ---- (d) the lattice ---------------------------------------------------------------------------------

function lattice(pair, ins) {
  const L = ins.lattice;
  const left = 48, top = 70, right = 16, bottom = 94;
  const cell = Math.max(3, Math.min(6, Math.floor(560 / Math.max(L.rows, L.cols))));
  const W = left + L.cols * cell + right, H = top + L.rows * cell + bottom;
  const scale = sb.heatScale(L.heat);
  const LEVELS = 32;
  const level = (w) => Math.min(LEVELS - 1, Math.max(0, Math.floor(scale(w) * LEVELS)));
  // Cells grouped by colour level, runs of equal level within a row merged into one rectangle.
  const byLevel = Array.from({ length: LEVELS }, () => []);
  for (let i = 0; i < L.rows; i++) {
    for (let j = 0; j < L.cols; ) {
      const v = level(L.heat[i * L.cols + j]);
      let e = j + 1;
      while (e < L.cols && level(L.heat[i * L.cols + e]) === v) e++;
      byLevel[v].push(`M${left + j * cell} ${top + i * cell}h${(e - j) * cell}v${cell}h${-(e - j) * cell}z`);
      j = e;
    }
  }
  const body = [
    text(left, 22, 'The least-work path through the correspondence lattice', { size: 14, weight: 'bold' }),
    text(left, 40, `${pair.from.label} → ${pair.to.label}, outline pair: ${L.rows} × ${L.cols} spans`, { size: 11.5, fill: MUTED }),
  ];
  // crispEdges: neighbouring rectangles meet without anti-aliased seams.
  body.push('<g shape-rendering="crispEdges">');
  byLevel.forEach((cmds, v) => cmds.length && body.push(`<path fill="${sb.heatColour((v + 0.5) / LEVELS)}" d="${cmds.join('')}"/>`));
  body.push('</g>');
  body.push(`<rect x="${left}" y="${top}" width="${L.cols * cell}" height="${L.rows * cell}" fill="none" stroke="#1d2433" stroke-opacity="0.5"/>`);
  L.rowCorner.forEach((c, i) => c && body.push(`<rect x="${left - 7}" y="${top + i * cell - 2}" width="5" height="4" fill="#e02424"/>`));
  L.colCorner.forEach((c, j) => c && body.push(`<rect x="${left + j * cell - 2}" y="${top - 7}" width="4" height="5" fill="#e02424"/>`));
  const step = cell >= 5 ? 5 : 10;
  const idx = (s, k, n) => (L.closed ? (s + k) % n : k);
  for (let i = 0; i <= L.rows; i += step) body.push(text(left - 10, top + i * cell + 3.5, String(idx(L.startA, i, L.rows)), { size: 9, fill: MUTED, anchor: 'end' }));
  for (let j = 0; j <= L.cols; j += step) body.push(text(left + j * cell, top - 10, String(idx(L.startB, j, L.cols)), { size: 9, fill: MUTED, anchor: 'middle' }));
  const foot = [
    `rows ↓ knots of the ${pair.from.label} outline, from knot ${L.startA};`,
    `columns → knots of the ${pair.to.label} outline, from knot ${L.startB};`,
    'cell colour: work of mapping span i onto span j (log scale, light = little); red ticks: corners;',
    'dark bands: arriving at a corner of one outline where the other is smooth (kink work)',
    `path work ${Number(L.work.total.toPrecision(4))} (stretch ${Number(L.work.stretch.toPrecision(3))}, bend ${Number(L.work.bend.toPrecision(3))}, kink ${Number(L.work.kink.toPrecision(3))}, travel ${Number(L.work.travel.toPrecision(3))})`,
  ];
  foot.forEach((line, k) => body.push(text(left - 30, top + L.rows * cell + 20 + 15 * k, line, { size: 10.5, fill: MUTED })));
  const pts = L.nodes.map(([i, j]) => `${left + j * cell},${top + i * cell}`).join(' ');
  body.push(`<polyline points="${pts}" fill="none" stroke="#ffffff" stroke-opacity="0.9" stroke-width="5" stroke-linejoin="round" stroke-linecap="round"/>`);
  body.push(`<polyline points="${pts}" fill="none" stroke="#111827" stroke-width="2.2" stroke-linejoin="round" stroke-linecap="round"/>`);
  return svgDoc(W, H, body);
}

// ---- output ---------------------------------------------------------------------------------------------

let Resvg = null;
try {
  ({ Resvg } = createRequire(import.meta.url)('@resvg/resvg-js'));
} catch {
  console.warn('@resvg/resvg-js is not installed: writing the SVGs only');
}

function write(dir, name, svg, zoom = 2) {
  if (only && name !== only) return;
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, `${name}.svg`), svg);
  let note = '';
  if (Resvg) {
    const font = FONT_FILES.every((f) => existsSync(f))
      ? { fontFiles: FONT_FILES, loadSystemFonts: false, defaultFontFamily: FONT }
      : { loadSystemFonts: true, defaultFontFamily: FONT };
    const png = new Resvg(svg, { fitTo: { mode: 'zoom', value: zoom }, font, background: '#ffffff' }).render().asPng();
    writeFileSync(join(dir, `${name}.png`), png);
    note = `, png ${(png.length / 1024).toFixed(0)} kB`;
  }
  console.log(`${join(dir, name)}: svg ${(Buffer.byteLength(svg) / 1024).toFixed(0)} kB${note}`);
}

// ---- (e) toggles: the least-work blend and the guard's, by the ink they keep --------------------------

function toggles() {
  const mdi = (name) => [...readFileSync(join(root, 'node_modules/@mdi/svg/svg', `${name}.svg`), 'utf8').matchAll(/ d="([^"]+)"/g)].map((m) => m[1]).join(' ');
  const pairs = [['wifi-off', 'wifi'], ['bell-off', 'bell'], ['volume-off', 'volume-high'], ['microphone', 'microphone-off']];
  const size = 76, gap = 6, pad = 18, n = 5, colGap = 34;
  const colW = n * size + (n - 1) * gap;
  const width = pad * 2 + 2 * colW + colGap;
  const pair = { viewBox: [-1.5, -1.5, 27, 27] };
  const body = [];
  let y = pad - 4;
  for (const [a, b] of pairs) {
    const from = mdi(a), to = mdi(b);
    const docs = [[sb.blend(from, to, { guard: false }), `${a} → ${b}: least work`], [sb.blend(from, to), 'with the guard']];
    docs.forEach(([doc, how], c) => {
      const x = pad + c * (colW + colGap);
      const [parts] = strip(pair, doc, n, x, y, size, gap, how);
      body.push(...parts);
      const ink = sb.judgeInk(sb.frameContours(docs[0][0], 0), sb.frameContours(docs[0][0], 1), (t) => sb.frameContours(doc, t), { fillRule: 'nonzero' });
      const kept = Math.round(ink.minSharedKept * 100);
      body.push(text(x + colW, y + 14, `ink kept ${kept} %`, { size: 10.5, fill: kept < 90 ? '#b42318' : MUTED, anchor: 'end' }));
    });
    y += 24 + size + 22 + 10;
  }
  return svgDoc(width, Math.ceil(y + pad - 18), body);
}

// ---- (e2) line icons: the filled blend, and the guard's blend of their centre lines -------------------

function lineIcons() {
  const icon = (file) => {
    const read = sb.readSvg(readFileSync(join(root, 'node_modules', file), 'utf8'), file);
    return { shape: { fillRule: 'nonzero', contours: read.contours.map((c) => ({ ...c.contour, area: 0, depth: 0, parent: -1 })) }, viewBox: read.viewBox };
  };
  const pairs = [
    ['@carbon/icons/svg/32/locked.svg', '@carbon/icons/svg/32/unlocked.svg', 'Carbon locked → unlocked'],
    ['@fluentui/svg-icons/icons/chevron_down_24_regular.svg', '@fluentui/svg-icons/icons/chevron_up_24_regular.svg', 'Fluent chevron down → up'],
    ['@material-symbols/svg-400/outlined/menu.svg', '@material-symbols/svg-400/outlined/close.svg', 'Material Symbols menu → close'],
    ['@fluentui/svg-icons/icons/checkmark_24_regular.svg', '@fluentui/svg-icons/icons/dismiss_24_regular.svg', 'Fluent checkmark → dismiss'],
    ['@fluentui/svg-icons/icons/play_24_regular.svg', '@fluentui/svg-icons/icons/pause_24_regular.svg', 'Fluent play → pause'],
  ];
  const size = 76, gap = 6, pad = 18, n = 5, colGap = 34;
  const colW = n * size + (n - 1) * gap;
  const width = pad * 2 + 2 * colW + colGap;
  const body = [];
  let y = pad - 4;
  const times = Array.from({ length: 19 }, (_, i) => (i + 1) / 20);
  for (const [fa, fb, name] of pairs) {
    const a = icon(fa), b = icon(fb);
    const [, , vw, vh] = a.viewBox;
    const m = Math.max(vw, vh) * 0.06;
    const pair = { viewBox: [a.viewBox[0] - m, a.viewBox[1] - m, Math.max(vw, vh) + 2 * m] };
    const filled = sb.blend(a.shape, b.shape, { centreLines: false, viewBox: a.viewBox }), guarded = sb.blend(a.shape, b.shape, { viewBox: a.viewBox });
    const docs = [[filled, name, 'filled'], [guarded, 'the guard', guarded.stroke ? 'centre lines' : 'filled']];
    docs.forEach(([doc, how, paint], c) => {
      const x = pad + c * (colW + colGap);
      const [parts] = strip(pair, doc, n, x, y, size, gap, how);
      body.push(...parts);
      const s = doc.stroke;
      const ink = sb.judgeInk(a.shape.contours, b.shape.contours, (t) => sb.frameContours(doc, t), s
        ? { fillRule: 'nonzero', times, stroke: { width: s.width, cap: s.cap, join: s.join }, filledEnds: true }
        : { fillRule: 'nonzero', times });
      const drift = Math.round(ink.maxWeightDrift * 100);
      body.push(text(x + colW, y + 14, `${paint}: weight ±${drift} %`, { size: 10.5, fill: drift > 15 ? '#b42318' : MUTED, anchor: 'end' }));
    });
    y += 24 + size + 22 + 10;
  }
  return svgDoc(width, Math.ceil(y + pad - 18), body);
}

// ---- (f) a sequence: three steps, one animation -----------------------------------------------------

function sequence() {
  const mdi = (name) => [...readFileSync(join(root, 'node_modules/@mdi/svg/svg', `${name}.svg`), 'utf8').matchAll(/ d="([^"]+)"/g)].map((m) => m[1]).join(' ');
  const names = ['weather-sunny', 'weather-night', 'weather-cloudy'];
  const seq = sb.blendSequence(names.map(mdi), { loop: true });
  const steps = seq.steps.length, per = 4, n = steps * per + 1;
  const size = 64, gap = 6, pad = 18;
  const [vx, vy, vw] = [-1.5, -1.5, 27];
  const k = size / vw;
  const body = [text(pad, pad + 10, `blendSequence of @mdi/svg weather-sunny, -night, -cloudy with loop: ${n} frames of one animation`, { size: 14, weight: 'bold' })];
  const top = pad + 26;
  for (let i = 0; i < n; i++) {
    const s = i / (n - 1);
    const x = pad + i * (size + gap);
    const key = i % per === 0;
    const { step } = sb.sequencePlace(seq, s);
    body.push(`<rect x="${n3(x)}" y="${n3(top)}" width="${size}" height="${size}" rx="6" fill="${key ? '#eef2ff' : '#f7f8fb'}"/>`);
    const tr = `translate(${n3(x - vx * k)} ${n3(top - vy * k)}) scale(${n3(k * 1e4) / 1e4})`;
    body.push(`<path transform="${tr}" fill="${key ? FROM : MID}" fill-rule="${seq.steps[step].fillRule}" d="${d1(sb.sequencePathAt(seq, s))}"/>`);
    body.push(text(x + size / 2, top + size + 15, key ? (i === n - 1 ? names[0].slice(8) : names[i / per].slice(8)) : `s = ${n3(s)}`, { size: key ? 11 : 9.5, fill: key ? INK : MUTED, anchor: 'middle' }));
  }
  const width = pad * 2 + n * size + (n - 1) * gap;
  return svgDoc(width, top + size + 30, body);
}

// ---- (g) text: words blended letter by letter across two typefaces ---------------------------------

/** A frame of a text blend drawn into the cell (x, y, w, h): the document's viewBox (the wider text, one em tall) fitted to its width. */
function textFrame(doc, t, x, y, w, h, fill) {
  const [vx, vy, vw, vh] = doc.viewBox;
  const inset = 8;
  const k = Math.min((w - 2 * inset) / vw, (h - 2 * inset) / vh);
  const ox = x + (w - vw * k) / 2, oy = y + (h - vh * k) / 2;
  // The baseline: single glyphs and texts alike stand at 0.8 em, y down.
  const base = oy + (0.8 * vh - vy) * k;
  return [
    `<rect x="${n3(x)}" y="${n3(y)}" width="${n3(w)}" height="${n3(h)}" rx="6" fill="#f7f8fb"/>`,
    `<line x1="${n3(x)}" x2="${n3(x + w)}" y1="${n3(base)}" y2="${n3(base)}" stroke="#dde1ea" stroke-width="1"/>`,
    `<path transform="translate(${n3(ox - vx * k)} ${n3(oy - vy * k)}) scale(${n3(k * 1e4) / 1e4})" fill="${fill}" fill-rule="${doc.fillRule}" d="${d1(sb.pathAt(doc, t, { intrinsic: sb.intrinsic }))}"/>`,
  ].join('\n');
}

function textMorph() {
  const font = (pkg) => new Uint8Array(readFileSync(join(root, 'node_modules/@fontsource', pkg, 'files', `${pkg}-latin-400-normal.woff2`)));
  const rows = [
    ['courier-prime', 'Courier Prime', 'tinos', 'Tinos', 'Shape'],
    ['inter', 'Inter', 'tinos', 'Tinos', 'Type'],
  ];
  const n = 7, w = 116, h = 62, gap = 10, pad = 18;
  const width = pad * 2 + n * w + (n - 1) * gap;
  const body = [];
  let y = pad - 4;
  for (const [pa, na, pb, nb, word] of rows) {
    const a = sb.shapeFromText(font(pa), word), b = sb.shapeFromText(font(pb), word);
    const doc = sb.blendText(a, b, { align: 'center' });
    body.push(text(pad, y + 14, `${na} “${word}” → ${nb} “${word}”`, { size: 14, weight: 'bold' }));
    const q = doc.quality;
    const note = `${doc.text.letters.length} letter pairs, each blended as two glyphs${q ? ` · ${q.clean ? 'clean' : 'letters cross'}` : ''}`;
    body.push(text(width - pad, y + 14, note, { size: 10.5, fill: q && !q.clean ? '#b42318' : MUTED, anchor: 'end' }));
    const top = y + 24;
    for (let k = 0; k < n; k++) {
      const x = pad + k * (w + gap);
      body.push(textFrame(doc, k / (n - 1), x, top, w, h, fillAt(k, n)));
      body.push(text(x + w / 2, top + h + 15, tLabel(k, n), { size: 11, fill: MUTED, anchor: 'middle' }));
    }
    y += 24 + h + 22 + 8;
  }
  return svgDoc(width, Math.ceil(y + pad - 10), body);
}

write(outDir, 'blend-strip', blendStrip());
write(outDir, 'sequence', sequence(), 1.5);
write(outDir, 'toggles', toggles(), 1.5);
write(outDir, 'line-icons', lineIcons(), 1.5);
write(outDir, 'contact-sheet', contactSheet(SHEET_GLYPHS.map((c) => [sb.glyphPair(c), `“${c}”`])), 1.5);
const R = sb.glyphPair('R');
const insR = insightOf(R);
write(outDir, 'correspondence', correspondence(R, insR), 1.5);
write(outDir, 'lattice', lattice(R, insR), 1.5);
write(outDir, 'text-morph', textMorph());

if (reviewDir) {
  const glyphs = sb.GLYPH_CHARS.map((c) => [sb.glyphPair(c), `“${c}”`]);
  for (let k = 0; k < glyphs.length; k += 16) write(reviewDir, `review-glyphs-${k / 16 + 1}`, contactSheet(glyphs.slice(k, k + 16), 2, 7, 96), 1);
  const icons = sb.ICON_PAIRS.map(([a, b]) => [sb.iconPair(a, b), `${a} → ${b}`]);
  for (let k = 0; k < icons.length; k += 8) write(reviewDir, `review-icons-${k / 8 + 1}`, contactSheet(icons.slice(k, k + 8), 2, 7, 96), 1);
}
