// The icon-set corpus: designer-style morph pairs (same theme, or a fun transformation) from
// icon sets shapeblend does not bundle, read straight from their npm packages in node_modules
// (exact versions pinned in package.json, so the corpus is reproducible), split into a tune half
// and a held-out half, plus a fresh set added later. FILLED pairs are outlines the blend is for;
// STROKE pairs are line icons (fill="none" and a stroke), read as centre lines.
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { readSvg, type SvgContour } from '../src/cli/input/read-svg.js';
import { buildShape } from '../src/shape/build-shape.js';
import { paintedDepths } from '../src/shape/painted-depths.js';
import type { CubicContour } from '../src/shape/types.js';
import { contoursToPathData } from '../src/svg/serialize.js';

/** Which set a pair comes from; 'cross' = its two icons come from different sets. */
export type IconSet =
  | 'fontawesome-solid' | 'mdi' | 'heroicons-solid' | 'tabler-filled' | 'simple-icons'
  | 'lucide' | 'tabler-outline' | 'feather' | 'heroicons-outline' | 'cross';

export type Category = 'animals' | 'weather' | 'objects' | 'shapes' | 'ui' | 'logos';

/** tune: tuned on; held-out: reported, never tuned on; fresh: added later, after the held-out half had been read. */
export type Half = 'tune' | 'held-out' | 'fresh';

export interface IconPair {
  name: string;
  set: IconSet;
  /** File paths relative to node_modules. */
  from: string;
  to: string;
  category: Category;
  half: Half;
}

const NODE_MODULES = resolve(process.cwd(), 'node_modules');

// ---------------------------------------------------------------------------------------------
// Provenance

export interface IconSetProvenance {
  /** The npm package. */
  package: string;
  /** Its installed version (from node_modules/<package>/package.json). */
  version: string;
  /** The package.json `license` field. */
  license: string;
  /** The licence of the icons themselves, as the package's LICENSE / README states it. */
  iconLicence: string;
  /** The folders of the corpus files inside the package. */
  folders: string[];
  /** Which sets of the corpus it supplies. */
  sets: IconSet[];
}

function packageJson(pkg: string): { version: string; license?: unknown } {
  return JSON.parse(readFileSync(resolve(NODE_MODULES, pkg, 'package.json'), 'utf8')) as { version: string; license?: unknown };
}

function provenance(pkg: string, iconLicence: string, folders: string[], sets: IconSet[]): IconSetProvenance {
  const j = packageJson(pkg);
  return { package: pkg, version: j.version, license: typeof j.license === 'string' ? j.license : JSON.stringify(j.license ?? null), iconLicence, folders, sets };
}

/** Where the icons come from, read at run time from the installed packages. */
export const ICON_SET_PROVENANCE: IconSetProvenance[] = [
  provenance('@fortawesome/fontawesome-free', 'CC-BY-4.0 (LICENSE.txt: "Icons: CC BY 4.0" for the SVG and JS files; fonts OFL-1.1, code MIT); attribution required', ['svgs/solid'], ['fontawesome-solid', 'cross']),
  provenance('@mdi/svg', 'Apache-2.0 (LICENSE: Pictogrammers Free License, "Icons: Apache 2.0"; a few icons under their own licences)', ['svg'], ['mdi', 'cross']),
  provenance('heroicons', 'MIT (LICENSE, Tailwind Labs)', ['24/solid', '24/outline'], ['heroicons-solid', 'heroicons-outline', 'cross']),
  provenance('@tabler/icons', 'MIT (LICENSE, Paweł Kuna)', ['icons/filled', 'icons/outline'], ['tabler-filled', 'tabler-outline', 'cross']),
  provenance('simple-icons', 'CC0-1.0 (LICENSE.md); the logos are the brands\' trademarks (DISCLAIMER.md), some with their own licence data', ['icons'], ['simple-icons', 'cross']),
  provenance('lucide-static', 'ISC (LICENSE; the icons derived from Feather are MIT, Cole Bemis)', ['icons'], ['lucide']),
  provenance('feather-icons', 'MIT (LICENSE, Cole Bemis)', ['dist/icons'], ['feather']),
];

// ---------------------------------------------------------------------------------------------
// Loader

export type Paint = 'fill' | 'stroke';

export interface LoadedIcon {
  /** The whole icon as one path-data string, mapped onto the common 0 … 1000 box. */
  d: string;
  /** The file's own viewBox [minX, minY, width, height] (before the mapping). */
  viewBox: [number, number, number, number];
  paint: Paint;
  /** Contours in `d`. */
  contours: number;
  /** readSvg's warnings, and contours the merge into one path turns into holes (see loadIcon). */
  warnings: string[];
}

export interface IconLoadError {
  error: string;
  /** readSvg's error code ('svg-no-shapes', 'xml', …), when it gave one. */
  code: string | null;
  paint: Paint;
}

export type IconLoad = LoadedIcon | IconLoadError;

export const isLoaded = (x: IconLoad): x is LoadedIcon => !('error' in x);

/** The side of the common box every icon is mapped onto. */
export const BOX = 1000;

/**
 * Reads node_modules/<relPath> with the project's SVG reader (transforms resolved, filled
 * shapes only) and returns the whole icon as one path-data string in a 0 … 1000 box: scaled
 * uniformly by 1000 / max(viewBox width, height), the viewBox origin moved to 0.
 *
 * One path under fill-rule nonzero (what blend() reads by default) paints what the file paints
 * when elements are evenodd too: their contours are re-oriented (within each evenodd element,
 * even depth one way, odd depth the other). Contours that lie inside another element's contour and
 * wind against it become holes in one path although the SVG paints both: warned, not changed.
 *
 * A file readSvg refuses (stroke icons with fill="none" are 'svg-no-shapes') gives `{ error }`
 * with readSvg's message; nothing is thrown for it.
 */
export function loadIcon(relPath: string): IconLoad {
  let text: string;
  try {
    text = readFileSync(resolve(NODE_MODULES, relPath), 'utf8');
  } catch (e) {
    return { error: `${relPath}: cannot read: ${(e as Error).message}`, code: 'file-unreadable', paint: 'fill' };
  }
  let paint = paintOf(text);
  try {
    const r = readSvg(text, relPath);
    paint = r.paint;
    if (r.viewBox === null) return { error: `${relPath}: no viewBox and no width/height: no box to map onto 0 … ${BOX}`, code: 'no-viewbox', paint };
    const [x0, y0, w, h] = r.viewBox;
    const s = BOX / Math.max(w, h);
    const warnings = [...r.warnings];
    const element = r.contours.map((c) => c.element.index);
    const contours = evenOddAsNonzero(r.contours);
    warnings.push(...crossElementHoles(relPath, contours, element));
    const mapped = contours.map((c) => ({ closed: c.closed, points: c.points.map((v, k) => (v - (k % 2 ? y0 : x0)) * s) }));
    return { d: contoursToPathData(mapped), viewBox: [x0, y0, w, h], paint, contours: mapped.length, warnings };
  } catch (e) {
    const code = (e as { code?: unknown }).code;
    return { error: (e as Error).message, code: typeof code === 'string' ? code : null, paint };
  }
}

/**
 * The contours, those of evenodd elements oriented so that nonzero paints what evenodd does:
 * within each such element, even nesting depth counter-clockwise (positive area), odd depth
 * clockwise. Contours of nonzero elements are kept as they are.
 */
function evenOddAsNonzero(read: readonly SvgContour[]): CubicContour[] {
  const out: CubicContour[] = read.map((c) => c.contour);
  const elements = new Set(read.filter((c) => c.fillRule === 'evenodd').map((c) => c.element.index));
  for (const e of elements) {
    const idx = read.flatMap((c, i) => (c.element.index === e ? [i] : []));
    buildShape(idx.map((i) => out[i]), 'evenodd').contours.forEach((c, k) => {
      if (c.closed && c.area !== 0 && (c.area > 0) !== (c.depth % 2 === 0)) out[idx[k]] = { closed: true, points: reversePoints(c.points) };
    });
  }
  return out;
}

function reversePoints(p: readonly number[]): number[] {
  const out: number[] = [];
  for (let i = p.length - 2; i >= 0; i -= 2) out.push(p[i], p[i + 1]);
  return out;
}

/** Holes of the merged path whose outline is another element's (the SVG paints them; one path does not). */
function crossElementHoles(relPath: string, contours: CubicContour[], element: number[]): string[] {
  const painted = paintedDepths(buildShape(contours, 'nonzero'));
  const n = painted.contours.filter((c, i) => c.depth % 2 === 1 && c.parent >= 0 && element[i] !== element[c.parent]).length;
  return n ? [`${relPath}: ${n} contour${n > 1 ? 's lie' : ' lies'} inside another element's contour winding against it: a hole in the merged path, painted in the SVG`] : [];
}

const SHAPE_TAG = /<(?:svg:)?(path|rect|circle|ellipse|line|polyline|polygon)\b[^>]*>/g;

/** Attributes of a start tag, with `style="…"` declarations over them. */
function tagAttrs(tag: string): Record<string, string> {
  const a: Record<string, string> = {};
  for (const m of tag.matchAll(/([\w:-]+)\s*=\s*(?:"([^"]*)"|'([^']*)')/g)) a[m[1]] = m[2] ?? m[3];
  for (const decl of (a.style ?? '').split(';')) {
    const i = decl.indexOf(':');
    if (i > 0) a[decl.slice(0, i).trim().toLowerCase()] = decl.slice(i + 1).trim();
  }
  return a;
}

/**
 * 'stroke' when the root, or every shape that paints anything, has fill="none" and a stroke.
 * Read from the raw attributes of the root and the shape elements (groups are not looked at).
 */
function paintOf(text: string): Paint {
  const root = tagAttrs(/<(?:svg:)?svg\b[^>]*>/.exec(text)?.[0] ?? '');
  const none = (v: string | undefined) => v !== undefined && v.trim().toLowerCase() === 'none';
  const stroked = (v: string | undefined) => v !== undefined && !none(v);
  if (none(root.fill) && stroked(root.stroke)) return 'stroke';
  const shapes = [...text.matchAll(SHAPE_TAG)].map((m) => tagAttrs(m[0])).map((a) => ({ fill: a.fill ?? root.fill, stroke: a.stroke ?? root.stroke }));
  const painting = shapes.filter((s) => !(none(s.fill) && !stroked(s.stroke)));
  return painting.length > 0 && painting.every((s) => none(s.fill) && stroked(s.stroke)) ? 'stroke' : 'fill';
}

// ---------------------------------------------------------------------------------------------
// The pairs

const FA = (n: string) => `@fortawesome/fontawesome-free/svgs/solid/${n}.svg`;
const MDI = (n: string) => `@mdi/svg/svg/${n}.svg`;
const HERO = (n: string) => `heroicons/24/solid/${n}.svg`;
const HERO_LINE = (n: string) => `heroicons/24/outline/${n}.svg`;
const TABLER = (n: string) => `@tabler/icons/icons/filled/${n}.svg`;
const TABLER_LINE = (n: string) => `@tabler/icons/icons/outline/${n}.svg`;
const SI = (n: string) => `simple-icons/icons/${n}.svg`;
const LUCIDE = (n: string) => `lucide-static/icons/${n}.svg`;
const FEATHER = (n: string) => `feather-icons/dist/icons/${n}.svg`;

/** Short names of the folders, for pair names ("fa/cat→dog", "fa/heart→hero/star"). */
const TAGS: Array<[string, string]> = [
  ['@fortawesome/fontawesome-free/svgs/solid/', 'fa'], ['@mdi/svg/svg/', 'mdi'],
  ['heroicons/24/solid/', 'hero'], ['heroicons/24/outline/', 'hero-line'],
  ['@tabler/icons/icons/filled/', 'tabler'], ['@tabler/icons/icons/outline/', 'tabler-line'],
  ['simple-icons/icons/', 'si'], ['lucide-static/icons/', 'lucide'], ['feather-icons/dist/icons/', 'feather'],
];

function shortName(path: string): [string, string] {
  const t = TAGS.find(([prefix]) => path.startsWith(prefix));
  if (!t) throw new Error(`icon-sets: no tag for ${path}`);
  return [t[1], path.slice(t[0].length).replace(/\.svg$/, '')];
}

type Row = Omit<IconPair, 'name' | 'half'>;

/** Pairs of one set and category, as [from, to] icon names. */
const rows = (set: IconSet, file: (n: string) => string, category: Category, pairs: Array<[string, string]>): Row[] =>
  pairs.map(([a, b]) => ({ set, category, from: file(a), to: file(b) }));

/** One pair across two sets. */
const cross = (category: Category, from: string, to: string): Row => ({ set: 'cross', category, from, to });

const FILLED_ROWS: Row[] = [
  // Font Awesome Free 7, solid (viewBoxes 320 … 640 wide, 512 high).
  ...rows('fontawesome-solid', FA, 'animals', [['cat', 'dog'], ['fish', 'frog'], ['dove', 'crow'], ['horse', 'hippo']]),
  ...rows('fontawesome-solid', FA, 'weather', [['sun', 'moon'], ['cloud', 'cloud-rain'], ['snowflake', 'bolt'], ['cloud-sun', 'cloud-moon']]),
  ...rows('fontawesome-solid', FA, 'objects', [['lock', 'unlock'], ['bell', 'bell-slash'], ['mug-hot', 'wine-glass'], ['rocket', 'plane']]),
  ...rows('fontawesome-solid', FA, 'shapes', [['square', 'circle'], ['pentagon', 'hexagon'], ['diamond', 'octagon'], ['circle', 'star']]),
  ...rows('fontawesome-solid', FA, 'ui', [['play', 'pause'], ['plus', 'minus'], ['check', 'xmark'], ['volume-high', 'volume-xmark']]),
  // Material Design Icons, none of test/fixtures/icons/pairs.json (mdi/square has no closing Z).
  ...rows('mdi', MDI, 'animals', [['cat', 'dog'], ['rabbit', 'turtle'], ['bird', 'fish'], ['bee', 'butterfly']]),
  ...rows('mdi', MDI, 'weather', [['weather-sunny', 'weather-night'], ['weather-cloudy', 'weather-pouring'], ['weather-snowy', 'weather-lightning'], ['umbrella', 'umbrella-closed']]),
  ...rows('mdi', MDI, 'objects', [['lock-outline', 'lock-open-variant-outline'], ['coffee', 'glass-wine'], ['lightbulb', 'lightbulb-on'], ['bicycle', 'motorbike']]),
  ...rows('mdi', MDI, 'shapes', [['square', 'circle'], ['triangle', 'hexagon'], ['rhombus', 'octagon'], ['pentagon', 'star-four-points']]),
  ...rows('mdi', MDI, 'ui', [['play', 'pause'], ['plus', 'minus'], ['check', 'close'], ['skip-next', 'skip-previous']]),
  // Heroicons 2, 24 × 24 solid (many paths are fill-rule evenodd; no animals in the set).
  ...rows('heroicons-solid', HERO, 'weather', [['sun', 'moon'], ['cloud', 'bolt'], ['fire', 'sparkles'], ['moon', 'cloud']]),
  ...rows('heroicons-solid', HERO, 'objects', [['lock-closed', 'lock-open'], ['bell', 'bell-slash'], ['gift', 'cake'], ['key', 'wrench']]),
  ...rows('heroicons-solid', HERO, 'shapes', [['stop', 'star'], ['heart', 'star'], ['squares-2x2', 'square-2-stack'], ['cube', 'circle-stack']]),
  ...rows('heroicons-solid', HERO, 'ui', [['play', 'pause'], ['plus', 'minus'], ['check-circle', 'x-circle'], ['play-circle', 'pause-circle']]),
  // Tabler Icons 3, filled (the files carry an invisible fill="none" 24 × 24 path, which the reader skips).
  ...rows('tabler-filled', TABLER, 'animals', [['pig', 'paw'], ['butterfly', 'bat'], ['spider', 'bug'], ['bug', 'butterfly']]),
  ...rows('tabler-filled', TABLER, 'weather', [['sun', 'moon'], ['cloud', 'droplet'], ['sunrise', 'sunset'], ['flame', 'droplet']]),
  ...rows('tabler-filled', TABLER, 'objects', [['lock', 'key'], ['bell', 'bell-x'], ['mug', 'bottle'], ['zeppelin', 'ufo']]),
  ...rows('tabler-filled', TABLER, 'shapes', [['square', 'circle'], ['triangle', 'hexagon'], ['pentagon', 'octagon'], ['heart', 'star']]),
  ...rows('tabler-filled', TABLER, 'ui', [['player-play', 'player-pause'], ['circle-plus', 'circle-minus'], ['circle-check', 'circle-x'], ['player-skip-forward', 'player-skip-back']]),
  // Simple Icons: brand logos, many-subpath ones alternating with simpler ones.
  ...rows('simple-icons', SI, 'logos', [
    ['react', 'vuedotjs'], ['github', 'gitlab'], ['python', 'rust'], ['apple', 'android'],
    ['docker', 'linux'], ['firefox', 'googlechrome'], ['postgresql', 'mysql'], ['typescript', 'javascript'],
    ['debian', 'ubuntu'], ['nodedotjs', 'deno'], ['kubernetes', 'figma'], ['angular', 'svelte'],
    ['spotify', 'youtube'], ['bitcoin', 'ethereum'], ['discord', 'mastodon'], ['nasa', 'spacex'],
  ]),
  // Across sets.
  cross('shapes', FA('heart'), HERO('star')),
  cross('shapes', MDI('square'), FA('circle')),
  cross('animals', MDI('cat'), TABLER('paw')),
  cross('animals', FA('dove'), SI('bluesky')),
  cross('weather', FA('sun'), HERO('moon')),
  cross('weather', TABLER('cloud'), MDI('weather-pouring')),
  cross('objects', TABLER('lock'), HERO('lock-open')),
  cross('objects', FA('apple-whole'), SI('apple')),
  cross('ui', HERO('play'), FA('pause')),
  cross('ui', HERO('check'), TABLER('x')),
  cross('logos', SI('github'), FA('cat')),
  cross('logos', SI('firefox'), MDI('fire')),
];

/**
 * A third, fresh set of filled pairs, chosen (designer-style, as above) and added after the
 * held-out half's failures had been read for the README: measured, never tuned on, so that it
 * still says how the blend does on pairs nobody here has looked at.
 */
const FRESH_ROWS: Row[] = [
  ...rows('fontawesome-solid', FA, 'animals', [['spider', 'bug'], ['crow', 'kiwi-bird']]),
  ...rows('fontawesome-solid', FA, 'objects', [['ghost', 'skull'], ['car', 'truck'], ['tree', 'seedling'], ['heart', 'heart-crack'], ['apple-whole', 'lemon'], ['feather', 'leaf'], ['house', 'building']]),
  ...rows('mdi', MDI, 'animals', [['owl', 'penguin'], ['fish', 'jellyfish']]),
  ...rows('mdi', MDI, 'objects', [['cactus', 'flower'], ['car', 'truck'], ['home', 'castle'], ['heart', 'heart-broken'], ['leaf', 'tree'], ['snowflake', 'fire']]),
  ...rows('heroicons-solid', HERO, 'objects', [['home', 'building-office'], ['heart', 'hand-thumb-up'], ['camera', 'video-camera'], ['envelope', 'envelope-open'], ['bookmark', 'book-open'], ['light-bulb', 'bolt']]),
  ...rows('tabler-filled', TABLER, 'objects', [['heart', 'heart-broken'], ['camera', 'video'], ['bell', 'bell-ringing'], ['mood-smile', 'mood-sad'], ['sun', 'star'], ['apple', 'heart']]),
  ...rows('simple-icons', SI, 'logos', [['discord', 'twitch'], ['youtube', 'netflix'], ['npm', 'yarn'], ['vite', 'webpack'], ['go', 'rust'], ['spotify', 'discord']]),
  cross('animals', FA('ghost'), MDI('ghost')),
  cross('shapes', HERO('heart'), TABLER('heart')),
  cross('weather', MDI('cloud'), FA('cloud')),
  cross('weather', TABLER('sun'), HERO('sun')),
];

const STROKE_ROWS: Row[] = [
  ...rows('lucide', LUCIDE, 'animals', [['cat', 'dog'], ['bird', 'fish'], ['rabbit', 'turtle']]),
  ...rows('lucide', LUCIDE, 'weather', [['sun', 'moon'], ['cloud', 'cloud-rain'], ['snowflake', 'flame']]),
  ...rows('lucide', LUCIDE, 'objects', [['lock', 'lock-open'], ['house', 'tent']]),
  ...rows('lucide', LUCIDE, 'shapes', [['square', 'circle'], ['heart', 'star']]),
  ...rows('lucide', LUCIDE, 'ui', [['play', 'pause'], ['plus', 'minus'], ['check', 'x']]),
  ...rows('tabler-outline', TABLER_LINE, 'animals', [['cat', 'dog'], ['fish', 'spider']]),
  ...rows('tabler-outline', TABLER_LINE, 'weather', [['sun', 'moon'], ['cloud', 'cloud-rain'], ['snowflake', 'flame']]),
  ...rows('tabler-outline', TABLER_LINE, 'objects', [['lock', 'lock-open'], ['home', 'tent']]),
  ...rows('tabler-outline', TABLER_LINE, 'shapes', [['square', 'circle'], ['heart', 'star']]),
  ...rows('tabler-outline', TABLER_LINE, 'ui', [['player-play', 'player-pause'], ['plus', 'minus'], ['check', 'x']]),
  ...rows('feather', FEATHER, 'weather', [['sun', 'moon'], ['cloud', 'cloud-rain'], ['cloud-snow', 'cloud-lightning']]),
  ...rows('feather', FEATHER, 'objects', [['lock', 'unlock'], ['bell', 'bell-off']]),
  ...rows('feather', FEATHER, 'shapes', [['square', 'circle'], ['heart', 'star']]),
  ...rows('feather', FEATHER, 'ui', [['play', 'pause'], ['plus', 'minus'], ['check', 'x'], ['volume-2', 'volume-x']]),
  ...rows('heroicons-outline', HERO_LINE, 'weather', [['sun', 'moon']]),
  ...rows('heroicons-outline', HERO_LINE, 'objects', [['lock-closed', 'lock-open']]),
  ...rows('heroicons-outline', HERO_LINE, 'ui', [['play', 'pause'], ['plus', 'minus']]),
];

/**
 * Names the pairs and splits them: within each (set, category) group, in list order, the pairs
 * alternate tune / held-out; the first pair of the g-th group (in order of first appearance) is
 * tune when g is even and held-out when g is odd, so that odd-sized groups do not all lean
 * towards tune. Deterministic: the split depends only on the order of the lists above.
 */
function split(list: readonly Row[]): IconPair[] {
  const groups = new Map<string, { index: number; seen: number }>();
  return list.map((r) => {
    const key = `${r.set}/${r.category}`;
    let g = groups.get(key);
    if (!g) groups.set(key, (g = { index: groups.size, seen: 0 }));
    return named(r, (g.index + g.seen++) % 2 === 0 ? 'tune' : 'held-out');
  });
}

/** A row with its name ("set/a→b", or "set/a→set/b" across sets) and half. */
function named(r: Row, half: Half): IconPair {
  const [ta, a] = shortName(r.from);
  const [tb, b] = shortName(r.to);
  return { name: ta === tb ? `${ta}/${a}→${b}` : `${ta}/${a}→${tb}/${b}`, ...r, half };
}

/** Filled icons: outlines, what blend() is for (tune and held-out halves, then the fresh set). */
export const FILLED_PAIRS: IconPair[] = [...split(FILLED_ROWS), ...FRESH_ROWS.map((r) => named(r, 'fresh'))];

/** Line icons (fill="none", a stroke), blended as centre lines. */
export const STROKE_PAIRS: IconPair[] = split(STROKE_ROWS);

/** Corpus files missing from node_modules (none when the devDependencies are installed). */
export function missingFiles(): string[] {
  const files = new Set([...FILLED_PAIRS, ...STROKE_PAIRS].flatMap((p) => [p.from, p.to]));
  return [...files].filter((f) => !existsSync(resolve(NODE_MODULES, f)));
}
