// Extracts glyph outlines of two OFL fonts (Courier Prime, Tinos) from the WOFF files in
// node_modules/@fontsource into test/fixtures/glyphs/*.json, deterministically.
//
// Usage: node scripts/extract-glyphs.mjs [--out DIR]   (default DIR: test/fixtures/glyphs)
//
// Frame of every path: SVG user units, y pointing DOWN, 1 em = 1000 units, baseline at y = 800,
// pen origin at x = 0; i.e. opentype.js `glyph.getPath(0, 800, 1000)` (no hinting). The path
// commands (M, L, Q, C, Z as the font has them, quadratic for TrueType outlines) are written
// with JavaScript's shortest round-trip number format, so no precision is lost: with 2048
// units per em every coordinate is an exact binary fraction.
//
// opentype.js 2.0.0's Glyph.getPath drops every `Z` unless the glyph has a stroke (its loop
// has `cmd.type === "Z" && p.stroke && p.strokeWidth`), which would leave every contour open.
// So the script applies getPath's own transform (x + cmd.x·s, y − cmd.y·s, s = 1000/unitsPerEm)
// to glyph.path.commands itself, keeping the Z, and checks that every other command equals
// getPath's output exactly.
import opentype from 'opentype.js'; // CJS/UMD package: default import only (docs/design.md §10.6)
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

const FONTS = [
  { pkg: '@fontsource/courier-prime', file: 'files/courier-prime-latin-400-normal.woff', out: 'courier-prime.json' },
  { pkg: '@fontsource/tinos', file: 'files/tinos-latin-400-normal.woff', out: 'tinos.json' },
];

const CHARS = [
  ...'ABCDEFGHIJKLMNOPQRSTUVWXYZ',
  ...'abcdefghijklmnopqrstuvwxyz',
  ...'0123456789',
];

const FRAME =
  'SVG user units, y down; 1 em = 1000 units; baseline at y = 800; pen origin at x = 0 ' +
  '(opentype.js glyph.getPath(0, 800, 1000), unhinted). Advance widths, ascender and descender in the same units ' +
  '(ascender/descender as y coordinates of the frame).';

function readJson(path) {
  return JSON.parse(readFileSync(path, 'utf8'));
}

/** A name-table entry, whichever platform table opentype.js filled. */
function fontName(font, key) {
  for (const table of [font.names.windows, font.names.unicode, font.names.macintosh, font.names]) {
    const entry = table && table[key];
    if (entry && typeof entry.en === 'string') return entry.en;
  }
  return undefined;
}

const num = (v) => {
  if (!Number.isFinite(v)) throw new Error(`non-finite coordinate ${v}`);
  return Object.is(v, -0) ? '0' : String(v);
};

/** SVG path data of opentype.js path commands, one letter per command, full precision. */
function pathData(commands) {
  const parts = [];
  for (const c of commands) {
    switch (c.type) {
      case 'M': case 'L': parts.push(`${c.type}${num(c.x)} ${num(c.y)}`); break;
      case 'Q': parts.push(`Q${num(c.x1)} ${num(c.y1)} ${num(c.x)} ${num(c.y)}`); break;
      case 'C': parts.push(`C${num(c.x1)} ${num(c.y1)} ${num(c.x2)} ${num(c.y2)} ${num(c.x)} ${num(c.y)}`); break;
      case 'Z': parts.push('Z'); break;
      default: throw new Error(`unknown path command ${c.type}`);
    }
  }
  return parts.join('');
}

/** Font units (y up) → the fixture frame, exactly as Glyph.getPath(0, 800, 1000) computes it. */
function toFrame(commands, s) {
  const X = (v) => 0 + v * s;
  const Y = (v) => 800 + -v * s;
  return commands.map((c) => {
    switch (c.type) {
      case 'M': case 'L': return { type: c.type, x: X(c.x), y: Y(c.y) };
      case 'Q': return { type: 'Q', x1: X(c.x1), y1: Y(c.y1), x: X(c.x), y: Y(c.y) };
      case 'C': return { type: 'C', x1: X(c.x1), y1: Y(c.y1), x2: X(c.x2), y2: Y(c.y2), x: X(c.x), y: Y(c.y) };
      case 'Z': return { type: 'Z' };
      default: throw new Error(`unknown path command ${c.type}`);
    }
  });
}

export function extractFont({ pkg, file }) {
  const pkgJson = readJson(join(root, 'node_modules', pkg, 'package.json'));
  const otJson = readJson(join(root, 'node_modules', 'opentype.js', 'package.json'));
  const buf = readFileSync(join(root, 'node_modules', pkg, file));
  const font = opentype.parse(buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength));
  const scale = 1000 / font.unitsPerEm;
  const glyphs = CHARS.map((char) => {
    const glyph = font.charToGlyph(char);
    if (!glyph || glyph.index === 0) throw new Error(`${pkg}: no glyph for ${char}`);
    const commands = toFrame(glyph.path.commands, 1 / (glyph.path.unitsPerEm || 1e3) * 1000);
    const reference = glyph.getPath(0, 800, 1000).commands;
    const drawn = commands.filter((c) => c.type !== 'Z');
    if (JSON.stringify(drawn) !== JSON.stringify(reference)) {
      throw new Error(`${pkg}: ${char}: transformed commands differ from glyph.getPath(0, 800, 1000)`);
    }
    return {
      char,
      name: glyph.name ?? null,
      advance: glyph.advanceWidth * scale,
      d: pathData(commands),
    };
  });
  return {
    family: fontName(font, 'fontFamily'),
    subfamily: fontName(font, 'fontSubfamily'),
    version: fontName(font, 'version'),
    copyright: fontName(font, 'copyright'),
    license: 'OFL-1.1',
    licenseUrl: fontName(font, 'licenseURL') ?? 'https://openfontlicense.org',
    source: `${pkg}@${pkgJson.version}`,
    sourceFile: file,
    outlines: font.outlinesFormat,
    unitsPerEm: font.unitsPerEm,
    frame: FRAME,
    ascender: 800 - font.ascender * scale,
    descender: 800 - font.descender * scale,
    generator: `scripts/extract-glyphs.mjs with opentype.js@${otJson.version}`,
    glyphs,
  };
}

function main() {
  const i = process.argv.indexOf('--out');
  const outDir = i >= 0 ? resolve(process.argv[i + 1]) : join(root, 'test', 'fixtures', 'glyphs');
  mkdirSync(outDir, { recursive: true });
  for (const f of FONTS) {
    const doc = extractFont(f);
    writeFileSync(join(outDir, f.out), JSON.stringify(doc, null, 1) + '\n');
    console.log(`${f.out}: ${doc.family} (${doc.version}), ${doc.glyphs.length} glyphs`);
  }
}

main();
