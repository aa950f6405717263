// The text benchmark (issue 23, "Measure"): words laid out by shapeFromText and blended by
// blendText (src/text), across font families and file formats, judged letter by letter and as
// whole words, and timed against their letters blended one by one in the same run.
//  - letter pairs clean, two ways: at the pen origin, each distinct pair of glyphs (equal keys in
//    both fonts) blended alone by blend() and analysed (analyzeBlend, 19 frames, no ink), beside
//    its quality record; and as drawn, every letter pair of every word: its contours in the
//    word's document (its group, in the order doc.text.letters lists them, moved into place)
//    analysed on their own. The two differ where moving a letter into place changes its frames
//    (the same glyph pair can travel differently in two words, so as drawn is counted per word);
//  - whole word clean: doc.quality.clean (the letters' checks put together with the check that
//    no two letters meet), and the full analysis of the word's document (what is drawn) beside it.
//    Every analysis of letters in place and of words is at one resolution, τ = 1e-4 em (the
//    tolerance scaled by em / extent; a letter alone at the pen origin is analysed at the default,
//    as its guard judged it):
//    at the default, 1e-4 of the document's extent, a ten-letter word would be judged 6 to 10
//    times coarser than its letters, and near-touches far below a pixel (0.3 units of a
//    1000-unit em) would read as crossings;
//  - shared ink kept: analyzeBlend(doc) with ink: the ink both words paint at their ends (the
//    first word as laid out at t = 0, the second at t = 1, on one baseline, under the document's
//    fill rule, nonzero), and the least share of it a frame t = 0.05 … 0.95 still paints. The
//    lattice spacing is size / 256 (the resolution scaled by the word's extent), so a wide word is
//    scanned as finely as a single letter at the analysis' default. Where the words differ in
//    width their letters slide along the baseline and the overlap is partly between different
//    letters, so this measures the word as a reader sees it, not the letters;
//  - time: blendText's median against the sum of its distinct letter pairs' medians, each pair
//    blended by blend() alone (a surplus letter: solveLetter, the vanishing in place blendText
//    does) in the same process, interleaved run by run. Both see the same letter Shape objects,
//    so the package's per-shape caches are warm for both (a page that blends the same laid-out
//    text again). The assembly (moving letters into place, the letters-meet check, the quality
//    record) is timed alone by blendTextSolved with every letter pre-solved; (Σ letters +
//    assembly) ÷ Σ letters is the same ratio without the noise of timing the word separately.
// Targets (issue 23): a 10-letter word blends in at most 1.2 × the summed time of its distinct
// letter pairs; every letter pair clean.
// Fonts: @fontsource packages (WOFF2, devDependencies) and the Debian fonts in
// /usr/share/fonts/truetype/{liberation,dejavu} (TrueType; CI needs the packages
// fonts-liberation and fonts-dejavu-core: pairs whose fonts are absent are skipped, with a
// message). Run: node scripts/run-bench.mjs text. Writes bench/results/text.json and, for the
// worst failing letter pairs and the words whose letters meet, a contact sheet,
// bench/results/text-worst.png; TEXT_OUT=dir writes both into dir instead (text.json,
// text-sheet.png), e.g. for a run that should not touch the committed results.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { Resvg } from '@resvg/resvg-js';
import { analyzeBlend } from '../src/analyze/analyze-blend.js';
import { DEFAULT_ANALYSIS_TOLERANCE } from '../src/analyze/analyze-options.js';
import { documentExtent } from '../src/analyze/document-extent.js';
import { blend } from '../src/blend/blend.js';
import { contactSheet } from '../src/cli/render/contact-sheet.js';
import type { BlendDocumentV1, ContourPairV1 } from '../src/format/types.js';
import { pathAt } from '../src/player/index.js';
import { intrinsic } from '../src/player/intrinsic.js';
import { lettersMayMeet } from '../src/text/letter-contact.js';
import { blendText, blendTextSolved, letterJobs, shapeFromText, solveLetter, type LetterJob, type SolvedLetter, type TextShape } from '../src/text/node.js';
import { median, table, writeResults } from './harness.js';

// Timed runs per word (after one untimed): each run times the word, then each of its letter pairs.
// No forced garbage collection between calls: tried, a full collection before each call made the
// small letter blends about twice as slow as inside the word (a heap and caches started cold).
const RUNS = 7, WARMUP = 1;
const TARGET = { tenLetterRatio: 1.2 };
/** Lattice lines per em for the whole-word ink judgement (analyzeBlend's default is 512 over the extent). */
const INK_LINES_PER_EM = 256;

// ---------------------------------------------------------------------------------------------
// Fonts

interface FontFile { label: string; family: 'sans' | 'serif' | 'mono'; file: string; source: string }
const fontsource = (pkg: string, family: FontFile['family'], label: string): FontFile => ({
  label, family, file: resolve(process.cwd(), `node_modules/@fontsource/${pkg}/files/${pkg}-latin-400-normal.woff2`), source: `@fontsource/${pkg} (woff2)`,
});
const debian = (dir: string, f: string, family: FontFile['family'], label: string, pkg: string): FontFile => ({
  label, family, file: `/usr/share/fonts/truetype/${dir}/${f}`, source: `${pkg} (ttf)`,
});
const FONTS = {
  inter: fontsource('inter', 'sans', 'Inter'),
  work: fontsource('work-sans', 'sans', 'Work Sans'),
  roboto: fontsource('roboto', 'sans', 'Roboto'),
  openSans: fontsource('open-sans', 'sans', 'Open Sans'),
  courier: fontsource('courier-prime', 'mono', 'Courier Prime'),
  tinos: fontsource('tinos', 'serif', 'Tinos'),
  libSans: debian('liberation', 'LiberationSans-Regular.ttf', 'sans', 'Liberation Sans', 'fonts-liberation'),
  libSerif: debian('liberation', 'LiberationSerif-Regular.ttf', 'serif', 'Liberation Serif', 'fonts-liberation'),
  libMono: debian('liberation', 'LiberationMono-Regular.ttf', 'mono', 'Liberation Mono', 'fonts-liberation'),
  dejavuSans: debian('dejavu', 'DejaVuSans.ttf', 'sans', 'DejaVu Sans', 'fonts-dejavu-core'),
  dejavuSerif: debian('dejavu', 'DejaVuSerif.ttf', 'serif', 'DejaVu Serif', 'fonts-dejavu-core'),
} satisfies Record<string, FontFile>;
type FontKey = keyof typeof FONTS;

// ---------------------------------------------------------------------------------------------
// The words, picked once. [from font, to font, from text, to text, options]

type Group = 'typefaces' | 'holes' | 'kerning' | 'mixed case' | 'digits' | 'other word' | 'lcs' | 'ten letters';
interface WordPair { group: Group; from: FontKey; to: FontKey; a: string; b: string; pairing?: 'position' | 'lcs'; align?: 'start' | 'center' | 'end' }
const w = (group: Group, from: FontKey, to: FontKey, a: string, b: string, o: Pick<WordPair, 'pairing' | 'align'> = {}): WordPair => ({ group, from, to, a, b, ...o });

const WORDS: WordPair[] = [
  // The same word across two typefaces (the paper's Courier → Times case, now laid out: the
  // letter pairs are those of bench/corpus.ts, but the words differ in width, so letters slide).
  // A mono font to a serif from npm and from Debian, a sans to a serif of the same family (DejaVu).
  w('typefaces', 'courier', 'tinos', 'Shape', 'Shape'),
  w('typefaces', 'courier', 'tinos', 'blend', 'blend'),
  w('typefaces', 'courier', 'tinos', 'Quartz', 'Quartz'),
  w('typefaces', 'libMono', 'libSerif', 'Shape', 'Shape'),
  w('typefaces', 'libMono', 'libSerif', 'glyphs', 'glyphs'),
  w('typefaces', 'dejavuSans', 'dejavuSerif', 'Shape', 'Shape'),
  w('typefaces', 'dejavuSans', 'dejavuSerif', 'Kerning', 'Kerning'),
  w('typefaces', 'roboto', 'tinos', 'Hamburg', 'Hamburg'),
  // Letters with holes (a, e, o, B, 8, g, Q): holes must stay holes, and a two-storey g (Tinos,
  // Liberation Serif: two holes) meets a one-storey g (Roboto, Open Sans: one).
  w('holes', 'roboto', 'libSerif', 'bagel', 'bagel'),
  w('holes', 'roboto', 'libSerif', 'Bob8', 'Bob8'),
  w('holes', 'roboto', 'libSerif', 'Poodle', 'Poodle'),
  w('holes', 'openSans', 'tinos', 'abode', 'abode'),
  w('holes', 'openSans', 'tinos', 'B8Qg', 'B8Qg'),
  // Heavy kerning (Inter and Work Sans kern AV, To, Ty, WA, Yo by a tenth of an em and more, in
  // GPOS extension lookups): the letters' places differ between the ends by more than the advances.
  w('kerning', 'inter', 'work', 'AVATAR', 'AVATAR'),
  w('kerning', 'inter', 'work', 'Today', 'Today'),
  w('kerning', 'work', 'inter', 'WAVY', 'WAVY'),
  w('kerning', 'inter', 'tinos', 'Typo', 'Typo'),
  // Mixed case: capitals and lower case in one word, and a case change between the ends.
  w('mixed case', 'inter', 'roboto', 'MacBook', 'MacBook'),
  w('mixed case', 'inter', 'roboto', 'iPhone', 'iPhone'),
  w('mixed case', 'tinos', 'courier', 'McGraw', 'McGraw'),
  w('mixed case', 'work', 'work', 'shape', 'SHAPE'),
  // Digits: a counter in one font (the letters change, the font does not), and across typefaces.
  w('digits', 'inter', 'inter', '1999', '2025'),
  w('digits', 'libMono', 'libMono', '1999', '2025'),
  w('digits', 'courier', 'tinos', '2024', '2025'),
  w('digits', 'dejavuSans', 'dejavuSans', '09:59', '10:00'),
  // Another word in the same font: equal length, and unequal (surplus letters shrink to their
  // centre), the shorter centred on the longer.
  w('other word', 'inter', 'inter', 'cold', 'warm'),
  w('other word', 'tinos', 'tinos', 'north', 'south'),
  w('other word', 'work', 'work', 'go', 'stop'),
  w('other word', 'tinos', 'tinos', 'yes', 'maybe', { align: 'center' }),
  w('other word', 'libSans', 'libSans', 'Cancel', 'OK', { align: 'center' }),
  // Pairing by a longest common subsequence: "Sign in" → "Signed" keeps S, i, g, n in place.
  w('lcs', 'inter', 'inter', 'Sign in', 'Signed', { pairing: 'lcs' }),
  w('lcs', 'libSans', 'libSans', 'Sign in', 'Signed', { pairing: 'lcs' }),
  w('lcs', 'roboto', 'roboto', 'Loading', 'Loaded', { pairing: 'lcs' }),
  w('lcs', 'courier', 'tinos', 'Sign in', 'Signed', { pairing: 'lcs' }),
  // Ten letters, the issue's timing target: many distinct letter pairs, and repeated letters
  // (typography: y, p, o twice) that are solved once.
  w('ten letters', 'courier', 'tinos', 'typography', 'typography'),
  w('ten letters', 'libMono', 'libSerif', 'Typography', 'Typography'),
  w('ten letters', 'inter', 'tinos', 'Wonderland', 'Wonderland'),
  w('ten letters', 'roboto', 'work', 'blendshape', 'blendshape'),
  w('ten letters', 'openSans', 'libSerif', '1234567890', '1234567890'),
  w('ten letters', 'dejavuSans', 'dejavuSerif', 'Morphology', 'Morphology'),
  w('ten letters', 'inter', 'inter', 'typography', 'topography'),
];

// ---------------------------------------------------------------------------------------------
// Loading

const bytes = new Map<FontKey, Uint8Array>();
const absent = new Set<FontKey>();
for (const k of Object.keys(FONTS) as FontKey[]) {
  if (existsSync(FONTS[k].file)) bytes.set(k, new Uint8Array(readFileSync(FONTS[k].file)));
  else absent.add(k);
}
if (absent.size > 0) {
  const pkgs = [...new Set([...absent].map((k) => FONTS[k].source))].join(', ');
  console.log(`Skipping the pairs in ${[...absent].map((k) => FONTS[k].label).join(', ')}: not installed (${pkgs}; on Debian/Ubuntu: apt-get install fonts-liberation fonts-dejavu-core; @fontsource: npm ci).\n`);
}
const RUN_WORDS = WORDS.filter((p) => !absent.has(p.from) && !absent.has(p.to));
const fontPairName = (p: WordPair) => (p.from === p.to ? FONTS[p.from].label : `${FONTS[p.from].label} → ${FONTS[p.to].label}`);
const message = (e: unknown) => (e instanceof Error ? `${e.name}: ${e.message}` : String(e));

// ---------------------------------------------------------------------------------------------
// Measuring one word pair

/** A distinct letter pair (equal glyph keys in both fonts): its own blend() at the pen origin. */
interface LetterRecord {
  key: string;
  fontPair: string;
  /** e.g. "a" → "a", "∅" for a surplus letter's missing partner. */
  letters: string;
  kind: 'pair' | 'surplus';
  /** The letter's own blend()'s quality record and analysis (null for a surplus letter: no blend() of its own). */
  ownClean: boolean | null;
  ownAnalysisClean: boolean | null;
  ownChosen: string | null;
  /** Median ms of blend() (a surplus letter: solveLetter) of this pair alone. */
  ms: number;
}

/** A letter pair as one word draws it: its group of the word's document, moved into place. */
interface PlacedRecord {
  key: string;
  fontPair: string;
  word: string;
  letters: string;
  kind: 'pair' | 'surplus';
  clean: boolean;
  crossingFrames: number;
  firstCrossingAt: number | null;
  /** Contours with a time window of their own (parts that vanish or appear). */
  windowed: number;
  /** The letter's `to` end's offset along the baseline minus its `from` end's (what blendText moves them by), units. */
  travel: number;
}

interface WordRecord {
  group: Group;
  fontPair: string;
  from: string;
  to: string;
  pairing: string;
  align: string;
  failed: string | null;
  letters: number;
  distinctPairs: number;
  /** Letters (every drawn letter pair of the word) clean as drawn. */
  placedClean: number;
  placed: number;
  /** doc.quality.clean (null: the document has no quality record). */
  qualityClean: boolean | null;
  /** analyzeBlend(doc).clean of the whole word. */
  analysisClean: boolean | null;
  /** Letters that meet in a frame (their contours cross each other). */
  meeting: string[];
  /** |A ∩ B| / min(|A|, |B|): how much the two words' ends overlap. */
  overlap: number | null;
  sharedApplies: boolean | null;
  sharedKept: number | null;
  sharedKeptAt: number | null;
  /** doc.quality.ink.sharedKept: the least over the letters' own blends. */
  lettersSharedKept: number | null;
  wordMs: number;
  lettersMs: number;
  ratio: number;
  assemblyMs: number;
  /** (lettersMs + assemblyMs) / lettersMs. */
  structuralRatio: number;
  /** Letter pairs the assembly analyses together (lettersMayMeet: their boxes may meet), and letters with an intrinsic-path contour (which lettersMayMeet cannot bound). */
  checkedTogether: number;
  intrinsicLetters: number;
  contours: number;
}

const letterRecords = new Map<string, LetterRecord>();
const placedRecords: PlacedRecord[] = [];
/** The not-clean letters as drawn: their group of the word's document, for the contact sheet. */
const placedDocs = new Map<PlacedRecord, BlendDocumentV1>();
const wordDocs = new Map<string, BlendDocumentV1>();

const label = (t: TextShape, i: number | null) => (i === null ? '∅' : JSON.stringify(t.letters[i].text));

/** The analysis tolerance that makes τ = DEFAULT_ANALYSIS_TOLERANCE × em in a document of this extent. */
const emTolerance = (doc: BlendDocumentV1, em: number) => (DEFAULT_ANALYSIS_TOLERANCE * em) / (documentExtent(doc) || em);

/** The contours of each letter pair of a text document, in the order doc.text.letters lists them. */
function groupsOf(doc: BlendDocumentV1): ContourPairV1[][] {
  let at = 0;
  return doc.text!.letters.map((l) => {
    const g = doc.contours.slice(at, at + l.contours);
    at += l.contours;
    return g;
  });
}

/** The letter pair's key, as letterJobs keys it (equal keys, equal blends), or null for two spaces. */
function keyOf(a: TextShape, b: TextShape, from: number | null, to: number | null): string | null {
  const sa = from === null ? null : a.letters[from], sb = to === null ? null : b.letters[to];
  const ka = sa?.shape ? sa.key : '', kb = sb?.shape ? sb.key : '';
  return ka || kb ? `${ka}→${kb}` : null;
}

/** Mean offset along x of a group's `to` ends minus its `from` ends' (a surplus letter's collapsed end is its centre, so this is where it travels). */
function travelOf(g: readonly ContourPairV1[]): number {
  let s = 0, n = 0;
  for (const c of g) {
    for (let i = 0; i < c.from.points.length; i += 2) {
      s += c.to.points[i] - c.from.points[i];
      n++;
    }
  }
  return n ? s / n : 0;
}

function measure(p: WordPair): WordRecord {
  const base = { group: p.group, fontPair: fontPairName(p), from: p.a, to: p.b, pairing: p.pairing ?? 'position', align: p.align ?? 'start' };
  const name = `${base.fontPair}: "${p.a}" → "${p.b}"`;
  let a: TextShape, b: TextShape, doc: BlendDocumentV1;
  const options = { pairing: p.pairing, align: p.align };
  try {
    a = shapeFromText(bytes.get(p.from)!, p.a, { name: FONTS[p.from].label });
    b = shapeFromText(bytes.get(p.to)!, p.b, { name: FONTS[p.to].label });
    doc = blendText(a, b, options);
  } catch (e) {
    return {
      ...base, failed: message(e), letters: 0, distinctPairs: 0, placedClean: 0, placed: 0, qualityClean: null, analysisClean: null, meeting: [],
      overlap: null, sharedApplies: null, sharedKept: null, sharedKeptAt: null, lettersSharedKept: null, wordMs: NaN, lettersMs: NaN, ratio: NaN, assemblyMs: NaN, structuralRatio: NaN,
      checkedTogether: 0, intrinsicLetters: 0, contours: 0,
    };
  }
  wordDocs.set(name, doc);
  const jobs: LetterJob[] = letterJobs(a, b, options);

  // Time: the word, then each distinct letter pair alone, interleaved run by run.
  const wordT: number[] = [];
  const jobT = jobs.map(() => [] as number[]);
  const one = (j: LetterJob) => (j.from && j.to ? blend(j.from, j.to) : solveLetter(j));
  for (let r = 0; r < WARMUP + RUNS; r++) {
    let t0 = performance.now();
    blendText(a, b, options);
    if (r >= WARMUP) wordT.push(performance.now() - t0);
    jobs.forEach((j, k) => {
        t0 = performance.now();
      one(j);
      if (r >= WARMUP) jobT[k].push(performance.now() - t0);
    });
  }
  // The assembly alone: every letter pre-solved.
  const solved = new Map<string, SolvedLetter>(jobs.map((j) => [j.key, solveLetter(j, options)]));
  const asmT: number[] = [];
  for (let r = 0; r < WARMUP + RUNS; r++) {
    const t0 = performance.now();
    blendTextSolved(a, b, options, solved);
    if (r >= WARMUP) asmT.push(performance.now() - t0);
  }
  const jobMs = new Map(jobs.map((j, k) => [j.key, median(jobT[k])]));

  // Letters: each distinct glyph pair's own blend() at the pen origin (once), and every letter
  // pair as the word draws it (its group, analysed alone).
  const groups = groupsOf(doc);
  let placedClean = 0, placed = 0;
  doc.text!.letters.forEach((l, k) => {
    const key = keyOf(a, b, l.from, l.to);
    if (key === null) return;
    const letters = `${label(a, l.from)} → ${label(b, l.to)}`;
    const job = jobs.find((j) => j.key === key)!;
    if (!letterRecords.has(key)) {
      const own = job.from && job.to ? blend(job.from, job.to) : null;
      letterRecords.set(key, {
        key, fontPair: base.fontPair, letters, kind: own ? 'pair' : 'surplus',
        ownClean: own ? (own.quality?.clean ?? null) : null,
        // At the analysis' default resolution, as the guard judged it.
        ownAnalysisClean: own ? analyzeBlend(own, { ink: false }).clean : null,
        ownChosen: own?.quality?.chosen ?? null, ms: jobMs.get(key) ?? NaN,
      });
    }
    const sub: BlendDocumentV1 = { ...doc, contours: groups[k], quality: undefined, text: undefined };
    const an = analyzeBlend(sub, { ink: false, tolerance: emTolerance(sub, a.size) });
    const bad = an.frames.filter((f) => !f.clean);
    placed++;
    if (an.clean) placedClean++;
    const rec: PlacedRecord = {
      key, fontPair: base.fontPair, word: name, letters, kind: job.from && job.to ? 'pair' : 'surplus', clean: an.clean,
      crossingFrames: bad.length, firstCrossingAt: bad.length ? bad[0].t : null,
      windowed: groups[k].filter((c) => c.time !== undefined).length, travel: travelOf(groups[k]),
    };
    placedRecords.push(rec);
    if (!an.clean) placedDocs.set(rec, sub);
  });

  // The whole word: its quality record, and the full analysis with ink on a lattice of INK_LINES_PER_EM lines per em.
  const extent = Math.max(a.width, b.width, a.size);
  const resolution = Math.min(4096, Math.max(512, Math.round((INK_LINES_PER_EM * extent) / a.size)));
  const an = analyzeBlend(doc, { ink: { resolution }, tolerance: emTolerance(doc, a.size) });
  // Which letters meet: crossings between contours of two different letter groups.
  const groupOf: number[] = [];
  groups.forEach((g, k) => g.forEach(() => groupOf.push(k)));
  const meeting = new Set<string>();
  const nameOf = (g: number) => { const l = doc.text!.letters[g]; return `${label(a, l.from)}→${label(b, l.to)}`; };
  for (const f of an.frames) {
    for (const c of f.crossings) {
      const [gi, gj] = [groupOf[c.contours[0]], groupOf[c.contours[1]]];
      if (gi !== gj) meeting.add(`${nameOf(gi)} with ${nameOf(gj)}`);
    }
  }
  // What the assembly's letters-meet check analyses (as lettersQuality calls it).
  const margin = DEFAULT_ANALYSIS_TOLERANCE * (documentExtent(doc) || 1);
  let checkedTogether = 0;
  for (let i = 0; i < groups.length; i++) for (let j = i + 1; j < groups.length; j++) if (lettersMayMeet(groups[i], groups[j], margin)) checkedTogether++;
  const intrinsicLetters = groups.filter((g) => g.some((c) => c.path === 'intrinsic')).length;
  const ink = an.ink!;
  const wordMs = median(wordT);
  const lettersMs = [...jobMs.values()].reduce((s, x) => s + x, 0);
  return {
    ...base, failed: null, letters: Math.max(a.letters.length, b.letters.length), distinctPairs: jobs.length, placedClean, placed,
    qualityClean: doc.quality ? doc.quality.clean : null, analysisClean: an.clean, meeting: [...meeting],
    overlap: ink.sharedArea / Math.min(ink.areaFrom, ink.areaTo), sharedApplies: ink.sharedApplies,
    sharedKept: ink.sharedApplies ? ink.minSharedKept : null, sharedKeptAt: ink.sharedApplies ? ink.minSharedKeptAt : null,
    lettersSharedKept: doc.quality?.ink?.sharedKept ?? null,
    wordMs, lettersMs, ratio: wordMs / lettersMs, assemblyMs: median(asmT), structuralRatio: (lettersMs + median(asmT)) / lettersMs,
    checkedTogether, intrinsicLetters, contours: doc.contours.length,
  };
}

const t0 = performance.now();
const words: WordRecord[] = [];
for (const [i, p] of RUN_WORDS.entries()) {
  words.push(measure(p));
  if ((i + 1) % 10 === 0 || i + 1 === RUN_WORDS.length) console.error(`  text ${i + 1}/${RUN_WORDS.length} (${((performance.now() - t0) / 1000).toFixed(0)} s)`);
}

// ---------------------------------------------------------------------------------------------
// Tables

const frac = (n: number, d: number) => (d ? `${n}/${d}` : '–');
const share = (n: number, d: number) => (d ? `${n}/${d} (${((100 * n) / d).toFixed(0)} %)` : '–');
const pct = (x: number | null) => (x === null || !Number.isFinite(x) ? '–' : `${(100 * x).toFixed(1)} %`);
const yesNo = (x: boolean | null) => (x === null ? 'not judged' : x ? 'yes' : 'no');
const ok = words.filter((r) => r.failed === null);
const letters = [...letterRecords.values()];
const pairsOnly = letters.filter((l) => l.kind === 'pair');

console.log(`${ok.length} word pairs in ${new Set(ok.map((r) => r.fontPair)).size} font pairs: ${letters.length} distinct letter pairs (${letters.length - pairsOnly.length} of them a surplus letter, shrinking or growing alone), ${placedRecords.length} letters drawn. Every analysis at τ = 1e-4 em, 19 frames t = 0.05 … 0.95. Times: median of ${RUNS} runs after ${WARMUP} untimed, interleaved; a 2-core machine shared with other jobs, so the times are indicative: read the ratios.\n`);

function summaryRow(rs: WordRecord[], ls: LetterRecord[], ps: PlacedRecord[]) {
  const kept = rs.filter((r) => r.sharedKept !== null).map((r) => r.sharedKept!);
  const pairs = ls.filter((l) => l.kind === 'pair');
  return {
    words: rs.length,
    ownClean: pairs.filter((l) => l.ownAnalysisClean).length,
    own: pairs.length,
    placedClean: ps.filter((l) => l.clean).length,
    placed: ps.length,
    wordsClean: rs.filter((r) => r.qualityClean === true).length,
    wordsAnalysisClean: rs.filter((r) => r.analysisClean === true).length,
    medianSharedKept: kept.length ? median(kept) : NaN,
    leastSharedKept: kept.length ? Math.min(...kept) : NaN,
    medianRatio: median(rs.map((r) => r.ratio)),
    maxRatio: Math.max(...rs.map((r) => r.ratio)),
  };
}
type Summary = ReturnType<typeof summaryRow>;
const fontPairs = [...new Set(ok.map((r) => r.fontPair))];
const byFontPair = fontPairs.map((fp) => [fp, summaryRow(ok.filter((r) => r.fontPair === fp), letters.filter((l) => l.fontPair === fp), placedRecords.filter((l) => l.fontPair === fp))] as const);
const overall = summaryRow(ok, letters, placedRecords);
const formats = (fp: string) => {
  const p = RUN_WORDS.find((x) => fontPairName(x) === fp)!;
  return [...new Set([FONTS[p.from].source, FONTS[p.to].source])].join(' / ');
};
const summaryCells = (s: Summary) => [s.words, share(s.ownClean, s.own), share(s.placedClean, s.placed), frac(s.wordsClean, s.words), frac(s.wordsAnalysisClean, s.words),
  `${pct(s.medianSharedKept)} / ${pct(s.leastSharedKept)}`, `${s.medianRatio.toFixed(2)}× / ${s.maxRatio.toFixed(2)}×`];
console.log([
  'By font pair. Letter pairs at the pen origin: each distinct pair of glyphs blended alone by blend(), analysed;',
  'letters as drawn: every letter pair of every word, its contours in the word\'s document (moved into place) analysed alone;',
  'word clean: doc.quality.clean, and the analysis of the whole document; shared ink kept: of the ink both words paint at',
  'their ends, the least share a frame still paints (whole-word analysis, nonzero, median / least over the words);',
  'time: blendText ÷ the sum of its distinct letter pairs blended one by one.\n',
].join('\n'));
table(['font pair', 'fonts', 'words', 'letter pairs clean at the pen origin', 'letters clean as drawn', 'words clean (quality)', 'words clean (analysis)', 'shared ink kept, median / least', 'word ÷ Σ letters, median / max'], [
  ...byFontPair.map(([fp, s]) => [fp, formats(fp), ...summaryCells(s)]),
  ['overall', '', ...summaryCells(overall)],
]);

console.log('Every word (ms: medians; Σ letters: the distinct letter pairs blended one by one; assembly: blendTextSolved with every letter pre-solved, i.e. moving letters into place, the letters-meet check and the quality record):\n');
table(['group', 'font pair', 'words', 'letters / distinct pairs', 'letters clean as drawn', 'word clean (quality / analysis)', 'ends overlap', 'shared ink kept (at t)', "letters' own least", 'blendText ms', 'Σ letters ms', 'ratio', 'assembly ms', '(Σ + assembly) ÷ Σ', 'letter pairs checked together (letters on the intrinsic path)'],
  ok.map((r) => [r.group, r.fontPair, `${r.from} → ${r.to}${r.pairing === 'lcs' ? ' (lcs)' : ''}${r.align !== 'start' ? ` (${r.align})` : ''}`, `${r.letters} / ${r.distinctPairs}`, frac(r.placedClean, r.placed),
    `${yesNo(r.qualityClean)} / ${yesNo(r.analysisClean)}`, pct(r.overlap), r.sharedKept === null ? 'n/a' : `${pct(r.sharedKept)} (${r.sharedKeptAt!.toFixed(2)})`, pct(r.lettersSharedKept),
    r.wordMs, r.lettersMs, `${r.ratio.toFixed(2)}×`, r.assemblyMs, `${r.structuralRatio.toFixed(2)}×`, `${r.checkedTogether} (${r.intrinsicLetters})`]));

const failedWords = words.filter((r) => r.failed !== null);
if (failedWords.length) console.log(`Word pairs that threw:\n\n${failedWords.map((r) => `- ${r.fontPair}: ${r.from} → ${r.to}: ${r.failed}`).join('\n')}\n`);

const ownFailing = pairsOnly.filter((l) => !l.ownAnalysisClean);
console.log(`Letter pairs not clean at the pen origin (their own blend(), ${ownFailing.length} of ${pairsOnly.length}):\n`);
if (ownFailing.length) table(['font pair', 'letters', 'quality.clean', 'guard kept'], ownFailing.map((l) => [l.fontPair, l.letters, yesNo(l.ownClean), l.ownChosen ?? 'the least-work blend']));
else console.log('none\n');

const failing = placedRecords.filter((l) => !l.clean).sort((x, y) => y.crossingFrames - x.crossingFrames || (x.word < y.word ? -1 : 1));
console.log(`Letters not clean as drawn in their word (${failing.length} of ${placedRecords.length}), most crossing frames first:\n`);
if (failing.length) {
  table(['font pair', 'word', 'letters', 'kind', 'frames crossing', 'first at t', 'clean at the pen origin', 'parts with own time window', 'travel', 'guard kept'],
    failing.map((l) => {
      const own = letterRecords.get(l.key)!;
      return [l.fontPair, l.word.slice(l.word.indexOf(':') + 2), l.letters, l.kind, `${l.crossingFrames}/19`, l.firstCrossingAt ?? '–', l.kind === 'pair' ? yesNo(own.ownAnalysisClean) : '–', l.windowed, l.travel.toFixed(0), own.ownChosen ?? (l.kind === 'pair' ? 'the least-work blend' : '–')];
    }));
  const moved = failing.filter((l) => letterRecords.get(l.key)!.ownAnalysisClean !== false);
  console.log(`Of these, ${moved.length} are clean at the pen origin and cross only as moved into the word; ${moved.filter((l) => l.windowed > 0).length} of those have parts with a time window of their own, ${moved.filter((l) => Math.abs(l.travel) > 1).length} travel along the baseline.\n`);
} else console.log('none\n');

const falseClean = ok.filter((r) => r.qualityClean === true && r.analysisClean === false);
console.log(`Words whose quality record says clean but whose drawn frames cross (${falseClean.length}): ${falseClean.map((r) => `${r.fontPair} "${r.from}" → "${r.to}"`).join(', ') || 'none'}\n`);

const meets = ok.filter((r) => r.meeting.length > 0);
console.log(`Words where two letters meet in a frame (${meets.length}):\n`);
if (meets.length) table(['font pair', 'words', 'letters that meet', 'quality.clean'], meets.map((r) => [r.fontPair, `${r.from} → ${r.to}`, r.meeting.join('; '), yesNo(r.qualityClean)]));
else console.log('none\n');

const ten = ok.filter((r) => r.letters === 10);
const checks = [
  ...ten.map((r) => [`${r.fontPair} "${r.from}" → "${r.to}" (10 letters) ≤ ${TARGET.tenLetterRatio} × Σ letters (measured; (Σ + assembly) ÷ Σ)`, `${r.ratio.toFixed(2)}× (${r.structuralRatio.toFixed(2)}×)`, r.ratio <= TARGET.tenLetterRatio] as const),
  ['every letter pair clean at the pen origin', `${overall.ownClean}/${overall.own}`, overall.ownClean === overall.own] as const,
  ['every letter clean as drawn', `${overall.placedClean}/${overall.placed}`, overall.placedClean === overall.placed] as const,
];
console.log('Targets (issue 23):\n');
table(['target', 'measured', 'met'], checks.map(([what, v, met]) => [what, v, met ? 'yes' : 'no']));

// ---------------------------------------------------------------------------------------------
// Contact sheet: the worst letters as drawn (their group of the word, moved into place), and the
// words where letters meet (frames of the whole word, one under another).

const OUT = process.env.TEXT_OUT ? resolve(process.env.TEXT_OUT) : null;
if (OUT) mkdirSync(OUT, { recursive: true });
const SHEET = OUT ? resolve(OUT, 'text-sheet.png') : resolve(process.cwd(), 'bench/results/text-worst.png');
const esc = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;');
{
  const FRAMES = 7, size = 110, title = 22, rowH = size + 22 + title, wordH = 70;
  // One row per distinct letter pair, the occurrence with the most crossing frames.
  const worst: PlacedRecord[] = [];
  for (const l of failing) if (!worst.some((x) => x.key === l.key) && worst.length < 8) worst.push(l);
  const rows: string[] = [];
  let y = 0;
  for (const l of worst) {
    const inner = contactSheet(placedDocs.get(l)!, { frames: FRAMES, lines: false, size, fill: '#1f2937', background: '#ffffff', title: l.letters })
      .replace(/^<svg[^>]*>/, '').replace(/<\/svg>\s*$/, '');
    rows.push(`<g transform="translate(0 ${y})"><text x="6" y="16" font-family="DejaVu Sans, sans-serif" font-size="13" fill="#111">${esc(`${l.word}, ${l.letters} as drawn: ${l.crossingFrames}/19 frames cross, first at t = ${l.firstCrossingAt}; travel ${l.travel.toFixed(0)}`)}</text><g transform="translate(0 ${title})">${inner}</g></g>`);
    y += rowH;
  }
  const width = FRAMES * size;
  for (const r of meets.slice(0, 4)) {
    const doc = wordDocs.get(`${r.fontPair}: "${r.from}" → "${r.to}"`)!;
    const [vx, vy, vw, vh] = doc.viewBox!;
    const k = Math.min((width - 12) / vw, wordH / vh);
    rows.push(`<g transform="translate(0 ${y})"><text x="6" y="16" font-family="DejaVu Sans, sans-serif" font-size="13" fill="#111">${esc(`${r.fontPair} "${r.from}" → "${r.to}", t = 0, ¼, ½, ¾, 1: letters meet: ${r.meeting.slice(0, 3).join('; ')}`)}</text>`);
    [0, 0.25, 0.5, 0.75, 1].forEach((t, i) => {
      rows.push(`<g transform="translate(6 ${title + i * wordH}) scale(${k}) translate(${-vx} ${-vy})"><path d="${pathAt(doc, t, { intrinsic })}" fill="${t === 0 || t === 1 ? '#1f2937' : '#475569'}" fill-rule="${doc.fillRule}"/></g>`);
    });
    rows.push('</g>');
    y += title + 5 * wordH + 10;
  }
  if (rows.length) {
    const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${y}" viewBox="0 0 ${width} ${y}"><rect width="${width}" height="${y}" fill="#ffffff"/>${rows.join('')}</svg>\n`;
    writeFileSync(SHEET.replace(/\.png$/, '.svg'), svg);
    writeFileSync(SHEET, new Resvg(svg, { font: { loadSystemFonts: true, defaultFontFamily: 'DejaVu Sans' } }).render().asPng());
    console.log(`Contact sheet of the ${worst.length} worst letters as drawn and ${Math.min(4, meets.length)} words where letters meet: ${SHEET}\n`);
  }
}

const results = {
  runs: RUNS, warmup: WARMUP, inkLinesPerEm: INK_LINES_PER_EM, targets: Object.fromEntries(checks.map(([w, v, met]) => [w, { measured: v, met }])),
  skippedFonts: [...absent].map((k) => FONTS[k].label), fonts: Object.fromEntries(Object.entries(FONTS).map(([k, f]) => [k, { label: f.label, family: f.family, source: f.source }])),
  byFontPair: Object.fromEntries(byFontPair), overall, words, letters, placed: placedRecords,
};
if (OUT) {
  writeFileSync(resolve(OUT, 'text.json'), `${JSON.stringify({ date: new Date().toISOString(), node: process.version, platform: `${process.platform} ${process.arch}`, ...results }, null, 2)}\n`);
  console.log(`results written to ${resolve(OUT, 'text.json')}`);
} else writeResults('text', results);
