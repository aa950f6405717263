// Extracts ~30 filled icons from @mdi/svg and bootstrap-icons (node_modules) into
// test/fixtures/icons/icons.json, deterministically.
//
// Usage: node scripts/extract-icons.mjs [--out DIR]   (default DIR: test/fixtures/icons)
//
// Each icon keeps its own viewBox frame (SVG user units, y down). The icon's <path> elements
// are combined into one path data string `d`; the verbatim `d` attributes are kept in
// `sourcePaths`. Two normalisations make `d` mean, as one string, what the SVG fill draws:
//   * every subpath is closed with `Z`: SVG fills an unclosed subpath as if it were closed
//     (SVG 2 §13.4.1), and both icon sets often omit the `Z` (bootstrap-icons nearly always);
//   * a moveto is written absolute (`M`) wherever the current point changed meaning: after an
//     inserted `Z`, and at the start of each joined <path> (a relative `m` there is relative
//     to the previous path's last point otherwise).
// All other commands keep their original letter (relative or absolute) and numbers.
// The script refuses icons that are not plain filled paths (strokes, transforms, fill="none",
// other elements, or paths of one icon with different fill rules).
import svgPathParser from 'svg-path-parser'; // CommonJS package: default import only (docs/design.md §10.6)
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

const SETS = {
  mdi: { pkg: '@mdi/svg', dir: 'svg', license: 'Apache-2.0' },
  bi: { pkg: 'bootstrap-icons', dir: 'icons', license: 'MIT' },
};

// Chosen to be morph-worthy: one part or several, with and without holes, few and many contours.
const ICONS = [
  ['mdi', 'heart'], ['mdi', 'star'], ['mdi', 'home'], ['mdi', 'account'], ['mdi', 'cog'],
  ['mdi', 'bell'], ['mdi', 'cloud'], ['mdi', 'lock'], ['mdi', 'email'], ['mdi', 'pac-man'],
  ['mdi', 'key'], ['mdi', 'magnify'], ['mdi', 'music-note'], ['mdi', 'ghost'], ['mdi', 'paw'],
  ['mdi', 'crown'],
  ['bi', 'heart-fill'], ['bi', 'star-fill'], ['bi', 'house-fill'], ['bi', 'gear-fill'],
  ['bi', 'bell-fill'], ['bi', 'cloud-fill'], ['bi', 'lock-fill'], ['bi', 'person-fill'],
  ['bi', 'camera-fill'], ['bi', 'key-fill'], ['bi', 'suit-club-fill'], ['bi', 'suit-spade-fill'],
  ['bi', 'moon-fill'], ['bi', 'droplet-fill'], ['bi', 'lightning-fill'], ['bi', 'envelope-fill'],
];

const ALLOWED_PATH_ATTRIBUTES = new Set(['d', 'fill-rule', 'clip-rule']);

function readJson(path) {
  return JSON.parse(readFileSync(path, 'utf8'));
}

function attributes(tag) {
  const out = {};
  for (const m of tag.matchAll(/([\w:-]+)\s*=\s*"([^"]*)"/g)) out[m[1]] = m[2];
  return out;
}

/** Shortest round-trip form; absolute coordinates are cleaned of float noise from the sums. */
const num = (v) => String(v);
const abs = (v) => String(Number(v.toFixed(9)));

function commandText(c, absolute) {
  const n = absolute ? abs : num;
  switch (c.code.toUpperCase()) {
    case 'M': case 'L': case 'T': return `${c.code}${n(c.x)} ${n(c.y)}`;
    case 'H': return `${c.code}${n(c.x)}`;
    case 'V': return `${c.code}${n(c.y)}`;
    case 'C': return `${c.code}${n(c.x1)} ${n(c.y1)} ${n(c.x2)} ${n(c.y2)} ${n(c.x)} ${n(c.y)}`;
    case 'S': return `${c.code}${n(c.x2)} ${n(c.y2)} ${n(c.x)} ${n(c.y)}`;
    case 'Q': return `${c.code}${n(c.x1)} ${n(c.y1)} ${n(c.x)} ${n(c.y)}`;
    case 'A':
      return `${c.code}${n(c.rx)} ${n(c.ry)} ${n(c.xAxisRotation)} ${c.largeArc ? 1 : 0} ${c.sweep ? 1 : 0} ${n(c.x)} ${n(c.y)}`;
    case 'Z': return 'Z';
    default: throw new Error(`unknown command ${c.code}`);
  }
}

/** One path's data with every subpath closed; moveto absolute where needed (see header). */
function closedPathData(d) {
  const rel = svgPathParser.parseSVG(d);
  const absolute = svgPathParser.makeAbsolute(svgPathParser.parseSVG(d));
  const parts = [];
  let open = false; // inside a subpath that has not been closed yet
  let forceAbsolute = true; // the first moveto of a path, or one after an inserted Z
  for (let i = 0; i < rel.length; i++) {
    const c = rel[i];
    const code = c.code.toUpperCase();
    if (code === 'M') {
      if (open) {
        parts.push('Z');
        forceAbsolute = true;
      }
      parts.push(forceAbsolute ? commandText({ ...absolute[i], code: 'M' }, true) : commandText(c, false));
      forceAbsolute = false;
      open = true;
    } else if (code === 'Z') {
      parts.push('Z');
      open = false;
    } else {
      if (!open) throw new Error(`drawing command ${c.code} after Z without a moveto: unsupported`);
      parts.push(commandText(c, false));
    }
  }
  if (open) parts.push('Z');
  return parts.join('');
}

export function extractIcon(set, name) {
  const { pkg, dir, license } = SETS[set];
  const version = readJson(join(root, 'node_modules', pkg, 'package.json')).version;
  const file = `${dir}/${name}.svg`;
  const svg = readFileSync(join(root, 'node_modules', pkg, file), 'utf8');
  const svgTag = svg.match(/<svg\b[^>]*>/);
  if (!svgTag) throw new Error(`${file}: no <svg>`);
  const svgAttrs = attributes(svgTag[0]);
  if (svgAttrs.fill === 'none' || svgAttrs.stroke) throw new Error(`${file}: not a filled icon`);
  const viewBox = svgAttrs.viewBox.trim().split(/[\s,]+/).map(Number);
  const tags = [...svg.matchAll(/<(\w+)\b[^>]*>/g)].map((m) => m[1]).filter((t) => t !== 'svg');
  const others = tags.filter((t) => t !== 'path');
  if (others.length) throw new Error(`${file}: unsupported elements ${others.join(', ')}`);
  const paths = [...svg.matchAll(/<path\b[^>]*>/g)].map((m) => attributes(m[0]));
  if (!paths.length) throw new Error(`${file}: no <path>`);
  for (const p of paths) {
    for (const key of Object.keys(p)) {
      if (!ALLOWED_PATH_ATTRIBUTES.has(key)) throw new Error(`${file}: unsupported path attribute ${key}`);
    }
  }
  const rules = new Set(paths.map((p) => p['fill-rule'] ?? svgAttrs['fill-rule'] ?? 'nonzero'));
  if (rules.size !== 1) throw new Error(`${file}: paths with different fill rules`);
  return {
    name: `${set}/${name}`,
    source: `${pkg}@${version}`,
    file,
    license,
    viewBox,
    fillRule: [...rules][0],
    d: paths.map((p) => closedPathData(p.d)).join(''),
    sourcePaths: paths.map((p) => p.d),
  };
}

function main() {
  const i = process.argv.indexOf('--out');
  const outDir = i >= 0 ? resolve(process.argv[i + 1]) : join(root, 'test', 'fixtures', 'icons');
  mkdirSync(outDir, { recursive: true });
  const doc = {
    description: 'Filled icons from two icon sets, for morphing tests; one combined path per icon.',
    frame: "Each icon in its own viewBox (SVG user units, y down), given as [minX, minY, width, height].",
    normalisation:
      'd = the <path> d attributes joined, every subpath closed with Z (as SVG fill does implicitly), ' +
      'a moveto made absolute where needed; the verbatim attributes are in sourcePaths.',
    generator: 'scripts/extract-icons.mjs',
    licenses: {
      '@mdi/svg': 'Apache-2.0, Pictogrammers (https://pictogrammers.com/docs/general/license/)',
      'bootstrap-icons': 'MIT, The Bootstrap Authors (https://github.com/twbs/icons/blob/main/LICENSE)',
    },
    icons: ICONS.map(([set, name]) => extractIcon(set, name)),
  };
  writeFileSync(join(outDir, 'icons.json'), JSON.stringify(doc, null, 1) + '\n');
  console.log(`icons.json: ${doc.icons.length} icons`);
}

main();
