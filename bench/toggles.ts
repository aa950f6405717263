// The toggle corpus (issue 21, "In-betweens a designer would draw"): pairs an interface swaps
// between, read from icon sets installed from npm (exact versions pinned in package.json): "-off"
// and slashed variants, badges (bell → bell with a dot, folder → folder-plus), menu → close,
// media controls, plus / minus / x / check, chevrons the other way, lock → unlock, outline →
// filled, and line icons drawn as filled outlines (Carbon, Fluent regular, Material Symbols
// outlined, CoreUI free, Bootstrap Icons) next to solid icons and stroked ones (Lucide, Tabler
// outline, Feather, Heroicons outline; read as centre lines, as bench/icon-sets.ts reads its
// STROKE pairs). Every pair records its half: within each kind the pairs alternate tune /
// held-out (see split), so both halves hold every kind. Paths are relative to node_modules.
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';

/**
 * What kind of toggle a pair is. 'off': an icon and its slashed / "-off" variant (either way);
 * 'badge': the icon with a dot, a plus or a mark added; 'fill': an outline icon and its filled
 * variant; 'theme': two different line icons drawn as filled outlines (cat → dog, sun → moon).
 */
export type ToggleKind = 'off' | 'badge' | 'menu-close' | 'media' | 'symbols' | 'chevron' | 'lock' | 'fill' | 'theme';

export const KINDS: readonly ToggleKind[] = ['off', 'badge', 'menu-close', 'media', 'symbols', 'chevron', 'lock', 'fill', 'theme'];

/** The icon set (one folder of one package) a pair comes from; 'fill' pairs name the set of their outline end. */
export type ToggleSet =
  | 'carbon' | 'fluent' | 'material-symbols' | 'coreui' | 'bootstrap' | 'fa-regular'
  | 'fa-solid' | 'mdi' | 'heroicons-solid' | 'tabler-filled'
  | 'lucide' | 'tabler-outline' | 'feather' | 'heroicons-outline';

/**
 * How a set draws: 'outlined' = line icons drawn as filled outlines (a line of constant width,
 * as a ring with its hole); 'solid' = filled shapes; 'stroke' = fill="none" and a stroke (read
 * as centre lines).
 */
export type Style = 'outlined' | 'solid' | 'stroke';

export const SET_STYLE: Record<ToggleSet, Style> = {
  carbon: 'outlined', fluent: 'outlined', 'material-symbols': 'outlined', coreui: 'outlined', bootstrap: 'outlined', 'fa-regular': 'outlined',
  'fa-solid': 'solid', mdi: 'solid', 'heroicons-solid': 'solid', 'tabler-filled': 'solid',
  lucide: 'stroke', 'tabler-outline': 'stroke', feather: 'stroke', 'heroicons-outline': 'stroke',
};

/** tune: tuned on; held-out: reported, never tuned on. */
export type ToggleHalf = 'tune' | 'held-out';

export interface TogglePair {
  /** "set/from→to" (the set's short tag), or "tag/from→tag/to" when the ends come from two folders. */
  name: string;
  kind: ToggleKind;
  set: ToggleSet;
  /** 'fill' pairs (outline → filled) are 'outlined' → 'solid': `style` is the from end's. */
  style: Style;
  /** Both ends are line icons (outlined or stroke): the pairs whose line weight is judged. */
  lineIcon: boolean;
  /** File paths relative to node_modules. */
  from: string;
  to: string;
  half: ToggleHalf;
}

const NODE_MODULES = resolve(process.cwd(), 'node_modules');

// ---------------------------------------------------------------------------------------------
// Folders

const CARBON = (n: string) => `@carbon/icons/svg/32/${n}.svg`;
const FLUENT = (n: string) => `@fluentui/svg-icons/icons/${n}_24_regular.svg`;
const FLUENT_FILLED = (n: string) => `@fluentui/svg-icons/icons/${n}_24_filled.svg`;
const MS = (n: string) => `@material-symbols/svg-400/outlined/${n}.svg`;
const CORE = (n: string) => `@coreui/icons/svg/free/cil-${n}.svg`;
const BI = (n: string) => `bootstrap-icons/icons/${n}.svg`;
const FA_REG = (n: string) => `@fortawesome/fontawesome-free/svgs/regular/${n}.svg`;
const FA = (n: string) => `@fortawesome/fontawesome-free/svgs/solid/${n}.svg`;
const MDI = (n: string) => `@mdi/svg/svg/${n}.svg`;
const HERO = (n: string) => `heroicons/24/solid/${n}.svg`;
const TABLER = (n: string) => `@tabler/icons/icons/filled/${n}.svg`;
const LUCIDE = (n: string) => `lucide-static/icons/${n}.svg`;
const TABLER_LINE = (n: string) => `@tabler/icons/icons/outline/${n}.svg`;
const FEATHER = (n: string) => `feather-icons/dist/icons/${n}.svg`;
const HERO_LINE = (n: string) => `heroicons/24/outline/${n}.svg`;

const FILE: Record<ToggleSet, (n: string) => string> = {
  carbon: CARBON, fluent: FLUENT, 'material-symbols': MS, coreui: CORE, bootstrap: BI, 'fa-regular': FA_REG,
  'fa-solid': FA, mdi: MDI, 'heroicons-solid': HERO, 'tabler-filled': TABLER,
  lucide: LUCIDE, 'tabler-outline': TABLER_LINE, feather: FEATHER, 'heroicons-outline': HERO_LINE,
};

/** Short names of the folders, for pair names ("carbon/menu→close"). */
const TAGS: Array<[prefix: string, tag: string, suffix: string]> = [
  ['@carbon/icons/svg/32/', 'carbon', '.svg'],
  ['@fluentui/svg-icons/icons/', 'fluent', '_24_regular.svg'],
  ['@fluentui/svg-icons/icons/', 'fluent-filled', '_24_filled.svg'],
  ['@material-symbols/svg-400/outlined/', 'ms', '.svg'],
  ['@coreui/icons/svg/free/cil-', 'coreui', '.svg'],
  ['bootstrap-icons/icons/', 'bi', '.svg'],
  ['@fortawesome/fontawesome-free/svgs/regular/', 'fa-regular', '.svg'],
  ['@fortawesome/fontawesome-free/svgs/solid/', 'fa', '.svg'],
  ['@mdi/svg/svg/', 'mdi', '.svg'],
  ['heroicons/24/solid/', 'hero', '.svg'],
  ['@tabler/icons/icons/filled/', 'tabler', '.svg'],
  ['lucide-static/icons/', 'lucide', '.svg'],
  ['@tabler/icons/icons/outline/', 'tabler-line', '.svg'],
  ['feather-icons/dist/icons/', 'feather', '.svg'],
  ['heroicons/24/outline/', 'hero-line', '.svg'],
];

function shortName(path: string): [string, string] {
  const t = TAGS.find(([prefix, , suffix]) => path.startsWith(prefix) && path.endsWith(suffix));
  if (!t) throw new Error(`toggles: no tag for ${path}`);
  return [t[1], path.slice(t[0].length, path.length - t[2].length)];
}

// ---------------------------------------------------------------------------------------------
// Provenance

export interface ToggleProvenance {
  package: string;
  /** Installed version (node_modules/<package>/package.json). */
  version: string;
  /** The package.json `license` field. */
  license: string;
  /** The icons' licence, as the package's LICENSE / README states it. */
  iconLicence: string;
  folders: string[];
  sets: ToggleSet[];
}

function provenance(pkg: string, iconLicence: string, folders: string[], sets: ToggleSet[]): ToggleProvenance {
  const j = JSON.parse(readFileSync(resolve(NODE_MODULES, pkg, 'package.json'), 'utf8')) as { version: string; license?: unknown };
  return { package: pkg, version: j.version, license: typeof j.license === 'string' ? j.license : JSON.stringify(j.license ?? null), iconLicence, folders, sets };
}

/** Where the icons come from, read at run time from the installed packages. */
export function toggleProvenance(): ToggleProvenance[] {
  return [
    provenance('@carbon/icons', 'Apache-2.0 (LICENSE, IBM)', ['svg/32'], ['carbon']),
    provenance('@fluentui/svg-icons', 'MIT (package.json; Microsoft\'s fluentui-system-icons repository, MIT)', ['icons (*_24_regular, *_24_filled)'], ['fluent']),
    provenance('@material-symbols/svg-400', 'Apache-2.0 (LICENSE, Google Material Symbols)', ['outlined'], ['material-symbols']),
    provenance('@coreui/icons', 'CC-BY-4.0 for the free icons (LICENSE: "CoreUI Icons Free … CC BY 4.0"; code MIT); attribution required', ['svg/free'], ['coreui']),
    provenance('bootstrap-icons', 'MIT (LICENSE, The Bootstrap Authors)', ['icons'], ['bootstrap']),
    provenance('@fortawesome/fontawesome-free', 'CC-BY-4.0 (LICENSE.txt: "Icons: CC BY 4.0"); attribution required', ['svgs/regular', 'svgs/solid'], ['fa-regular', 'fa-solid']),
    provenance('@mdi/svg', 'Apache-2.0 (Pictogrammers Free License, "Icons: Apache 2.0")', ['svg'], ['mdi']),
    provenance('heroicons', 'MIT (LICENSE, Tailwind Labs)', ['24/solid', '24/outline'], ['heroicons-solid', 'heroicons-outline']),
    provenance('@tabler/icons', 'MIT (LICENSE, Paweł Kuna)', ['icons/filled', 'icons/outline'], ['tabler-filled', 'tabler-outline']),
    provenance('lucide-static', 'ISC (LICENSE; icons derived from Feather MIT)', ['icons'], ['lucide']),
    provenance('feather-icons', 'MIT (LICENSE, Cole Bemis)', ['dist/icons'], ['feather']),
  ];
}

// ---------------------------------------------------------------------------------------------
// The pairs, by kind (within a kind, sets in a fixed order so that alternation spreads them)

type Row = { kind: ToggleKind; set: ToggleSet; from: string; to: string };

/** [set, from name, to name] within the set's folder; a full path (containing '/') is taken as it is. */
type Spec = [ToggleSet, string, string];

const kind = (k: ToggleKind, specs: Spec[]): Row[] => specs.map(([set, a, b]) => ({
  kind: k, set, from: a.includes('/') ? a : FILE[set](a), to: b.includes('/') ? b : FILE[set](b),
}));

const ROWS: Row[] = [
  // Slashed and "-off" variants, both ways (wifi-off → wifi, volume-off → volume, mute → volume:
  // the switch on). Fluent's eye_off and wifi_off and Material Symbols' notifications_off cross
  // themselves in the files (a slash drawn over the outline in one path): not in the corpus.
  ...kind('off', [
    ['carbon', 'notification', 'notification--off'], ['fluent', 'alert', 'alert_off'], ['fa-regular', 'bell', 'bell-slash'],
    ['bootstrap', 'bell', 'bell-slash'], ['mdi', 'bell', 'bell-off'], ['heroicons-solid', 'bell', 'bell-slash'], ['lucide', 'bell', 'bell-off'],
    ['carbon', 'microphone', 'microphone--off'], ['fluent', 'mic', 'mic_off'], ['material-symbols', 'mic', 'mic_off'],
    ['bootstrap', 'mic', 'mic-mute'], ['fa-solid', 'microphone', 'microphone-slash'], ['tabler-outline', 'microphone', 'microphone-off'], ['feather', 'mic', 'mic-off'],
    ['carbon', 'view', 'view--off'], ['fa-regular', 'eye', 'eye-slash'], ['material-symbols', 'visibility', 'visibility_off'],
    ['bootstrap', 'eye', 'eye-slash'], ['mdi', 'eye', 'eye-off'], ['fa-solid', 'eye', 'eye-slash'], ['lucide', 'eye', 'eye-off'], ['heroicons-outline', 'eye', 'eye-slash'],
    ['carbon', 'wifi--off', 'wifi'], ['fluent', 'speaker_mute', 'speaker_2'], ['material-symbols', 'wifi_off', 'wifi'], ['coreui', 'wifi-signal-off', 'wifi-signal-4'],
    ['bootstrap', 'wifi-off', 'wifi'], ['mdi', 'wifi-off', 'wifi'], ['tabler-outline', 'wifi-off', 'wifi'], ['feather', 'wifi-off', 'wifi'],
    ['carbon', 'volume--mute', 'volume--up'], ['fluent', 'speaker_off', 'speaker_2'], ['material-symbols', 'volume_off', 'volume_up'], ['coreui', 'volume-off', 'volume-high'],
    ['bootstrap', 'volume-mute', 'volume-up'], ['mdi', 'volume-off', 'volume-high'], ['fa-solid', 'volume-xmark', 'volume-high'], ['lucide', 'volume-x', 'volume-2'],
    ['carbon', 'video', 'video--off'], ['fluent', 'video', 'video_off'], ['material-symbols', 'videocam', 'videocam_off'], ['fa-solid', 'video', 'video-slash'], ['feather', 'video', 'video-off'],
  ]),
  // Badges: a dot, a plus or a mark added to the icon.
  ...kind('badge', [
    ['carbon', 'notification', 'notification--new'], ['fluent', 'alert', 'alert_badge'], ['material-symbols', 'notifications', 'notifications_unread'],
    ['coreui', 'bell', 'bell-exclamation'], ['mdi', 'bell', 'bell-badge'], ['lucide', 'bell', 'bell-dot'], ['tabler-outline', 'bell', 'bell-plus'],
    ['carbon', 'folder', 'folder--add'], ['fluent', 'folder', 'folder_add'], ['material-symbols', 'folder', 'create_new_folder'],
    ['bootstrap', 'folder', 'folder-plus'], ['mdi', 'folder', 'folder-plus'], ['heroicons-solid', 'folder', 'folder-plus'], ['lucide', 'folder', 'folder-plus'], ['feather', 'folder', 'folder-plus'],
    ['carbon', 'bookmark', 'bookmark--add'], ['fluent', 'bookmark', 'bookmark_add'], ['material-symbols', 'bookmark', 'bookmark_add'], ['heroicons-outline', 'folder', 'folder-plus'],
  ]),
  ...kind('menu-close', [
    ['carbon', 'menu', 'close'], ['fluent', 'navigation', 'dismiss'], ['material-symbols', 'menu', 'close'], ['coreui', 'menu', 'x'],
    ['bootstrap', 'list', 'x-lg'], ['mdi', 'menu', 'close'], ['fa-solid', 'bars', 'xmark'], ['heroicons-solid', 'bars-3', 'x-mark'],
    ['lucide', 'menu', 'x'], ['tabler-outline', 'menu-2', 'x'], ['feather', 'menu', 'x'], ['heroicons-outline', 'bars-3', 'x-mark'],
  ]),
  // Media controls: play → pause, play → stop, next → previous.
  ...kind('media', [
    ['carbon', 'play', 'pause'], ['fluent', 'play', 'pause'], ['material-symbols', 'play_arrow', 'pause'], ['coreui', 'media-play', 'media-pause'],
    ['bootstrap', 'play', 'pause'], ['fa-solid', 'play', 'pause'], ['tabler-filled', 'player-play', 'player-pause'], ['lucide', 'play', 'pause'],
    ['carbon', 'play', 'stop'], ['coreui', 'media-play', 'media-stop'], ['mdi', 'play', 'stop'], ['feather', 'play', 'pause'],
    ['material-symbols', 'skip_next', 'skip_previous'], ['fluent', 'next', 'previous'], ['tabler-outline', 'player-play', 'player-pause'],
  ]),
  // Plus → minus, plus → x, check → x.
  ...kind('symbols', [
    ['carbon', 'add', 'subtract'], ['fluent', 'add', 'subtract'], ['material-symbols', 'add', 'remove'], ['coreui', 'plus', 'minus'], ['bootstrap', 'plus-lg', 'dash-lg'],
    ['carbon', 'checkmark', 'close'], ['fluent', 'checkmark', 'dismiss'], ['material-symbols', 'check', 'close'], ['coreui', 'check', 'x'], ['bootstrap', 'check-lg', 'x-lg'],
    ['material-symbols', 'add', 'close'], ['mdi', 'plus', 'close'], ['fa-solid', 'plus', 'xmark'], ['lucide', 'plus', 'x'], ['tabler-outline', 'plus', 'x'],
    ['lucide', 'check', 'x'], ['feather', 'plus', 'minus'],
  ]),
  // A chevron and the same chevron the other way.
  ...kind('chevron', [
    ['carbon', 'chevron--down', 'chevron--up'], ['fluent', 'chevron_down', 'chevron_up'], ['material-symbols', 'keyboard_arrow_down', 'keyboard_arrow_up'], ['coreui', 'chevron-bottom', 'chevron-top'],
    ['bootstrap', 'chevron-down', 'chevron-up'], ['mdi', 'chevron-down', 'chevron-up'], ['fa-solid', 'chevron-down', 'chevron-up'], ['heroicons-solid', 'chevron-down', 'chevron-up'],
    ['lucide', 'chevron-down', 'chevron-up'], ['tabler-outline', 'chevron-down', 'chevron-up'], ['feather', 'chevron-left', 'chevron-right'], ['heroicons-outline', 'chevron-left', 'chevron-right'],
  ]),
  ...kind('lock', [
    ['carbon', 'locked', 'unlocked'], ['fluent', 'lock_closed', 'lock_open'], ['material-symbols', 'lock', 'lock_open'], ['coreui', 'lock-locked', 'lock-unlocked'],
    ['bootstrap', 'lock', 'unlock'], ['mdi', 'lock', 'lock-open-variant'], ['fa-solid', 'lock', 'unlock'], ['heroicons-solid', 'lock-closed', 'lock-open'],
    ['lucide', 'lock-keyhole', 'lock-keyhole-open'], ['tabler-outline', 'lock', 'lock-open'], ['feather', 'lock', 'unlock'], ['heroicons-outline', 'lock-closed', 'lock-open'],
  ]),
  // An outline icon and its filled variant (heart → filled heart).
  ...kind('fill', [
    ['carbon', 'favorite', 'favorite--filled'], ['fluent', 'heart', FLUENT_FILLED('heart')], ['material-symbols', 'favorite', 'favorite-fill'], ['bootstrap', 'heart', 'heart-fill'],
    ['mdi', 'heart-outline', 'heart'], ['fa-regular', 'heart', FA('heart')],
    ['carbon', 'star', 'star--filled'], ['fluent', 'star', FLUENT_FILLED('star')], ['material-symbols', 'star', 'star-fill'], ['bootstrap', 'star', 'star-fill'],
    ['mdi', 'star-outline', 'star'], ['fa-regular', 'star', FA('star')],
    ['carbon', 'notification', 'notification--filled'], ['fluent', 'bookmark', FLUENT_FILLED('bookmark')], ['material-symbols', 'bookmark', 'bookmark-fill'], ['bootstrap', 'bell', 'bell-fill'],
  ]),
  // Two different line icons drawn as filled outlines. (Carbon has no cat or dog; Fluent does.)
  ...kind('theme', [
    ['fluent', 'animal_cat', 'animal_dog'], ['carbon', 'sun', 'moon'], ['material-symbols', 'light_mode', 'dark_mode'], ['coreui', 'sun', 'moon'], ['bootstrap', 'sun', 'moon'],
    ['fluent', 'weather_sunny', 'weather_moon'], ['carbon', 'bicycle', 'car'], ['material-symbols', 'mail', 'mark_email_unread'], ['coreui', 'envelope-closed', 'envelope-open'], ['bootstrap', 'house', 'building'],
    ['fluent', 'weather_cloudy', 'weather_rain'], ['carbon', 'email', 'email--new'], ['material-symbols', 'cloud', 'rainy'], ['coreui', 'bike', 'car-alt'],
  ]),
];

/**
 * Names the pairs and splits them: within each kind, in list order, the pairs alternate tune /
 * held-out; the first pair of the k-th kind (KINDS order) is tune when k is even and held-out
 * when k is odd, so that odd-sized kinds do not all lean towards tune. Deterministic: the split
 * depends only on the order of the list above.
 */
function split(rows: readonly Row[]): TogglePair[] {
  const seen = new Map<ToggleKind, number>();
  return rows.map((r) => {
    const k = seen.get(r.kind) ?? 0;
    seen.set(r.kind, k + 1);
    const half: ToggleHalf = (KINDS.indexOf(r.kind) + k) % 2 === 0 ? 'tune' : 'held-out';
    const [ta, a] = shortName(r.from);
    const [tb, b] = shortName(r.to);
    const style = SET_STYLE[r.set];
    return {
      name: ta === tb ? `${ta}/${a}→${b}` : `${ta}/${a}→${tb}/${b}`,
      kind: r.kind, set: r.set, style, lineIcon: r.kind !== 'fill' && style !== 'solid',
      from: r.from, to: r.to, half,
    };
  });
}

/** The toggle corpus, each pair with its half. */
export const TOGGLE_PAIRS: readonly TogglePair[] = split(ROWS);

/** Corpus files missing from node_modules (none when the devDependencies are installed). */
export function missingToggleFiles(): string[] {
  const files = new Set(TOGGLE_PAIRS.flatMap((p) => [p.from, p.to]));
  return [...files].filter((f) => !existsSync(resolve(NODE_MODULES, f)));
}
