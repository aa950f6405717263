// Copies a few stroke icons (whole SVG files, verbatim) from three icon sets into
// test/fixtures/icons/stroke-icons.json, with the sets' versions and licences, for the demo's
// stroke pairs and the tests. The files are read the way a user's file is (src/cli/input/read-svg.ts):
// shapes with fill="none" and a stroke are centre lines. Run after `npm ci`.
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, resolve } from 'node:path';

const require = createRequire(import.meta.url);
const root = resolve(import.meta.dirname, '..');
const SETS = {
  lucide: { pkg: 'lucide-static', dir: 'icons', license: 'ISC, Lucide Contributors (icons derived from Feather: MIT, Cole Bemis)' },
  tabler: { pkg: '@tabler/icons', dir: 'icons/outline', license: 'MIT, Paweł Kuna' },
  feather: { pkg: 'feather-icons', dir: 'dist/icons', license: 'MIT, Cole Bemis' },
};
/** Pairs a designer would morph between: parts that appear and vanish, open and closed lines. */
const PAIRS = [
  ['lucide/sun', 'lucide/moon'],
  ['lucide/cloud', 'lucide/cloud-rain'],
  ['lucide/lock', 'lucide/lock-open'],
  ['tabler/player-play', 'tabler/player-pause'],
  ['tabler/square', 'tabler/circle'],
  ['feather/check', 'feather/x'],
  ['feather/plus', 'feather/minus'],
  ['feather/heart', 'feather/star'],
];

const pkgDir = (pkg) => dirname(require.resolve(`${pkg}/package.json`));
const sets = Object.fromEntries(Object.entries(SETS).map(([k, s]) => {
  const meta = JSON.parse(readFileSync(resolve(pkgDir(s.pkg), 'package.json'), 'utf8'));
  return [k, { package: s.pkg, version: meta.version, license: s.license }];
}));
const names = [...new Set(PAIRS.flat())];
const icons = names.map((name) => {
  const [set, icon] = name.split('/');
  const file = resolve(pkgDir(SETS[set].pkg), SETS[set].dir, `${icon}.svg`);
  return { name, file: `${SETS[set].pkg}/${SETS[set].dir}/${icon}.svg`, svg: readFileSync(file, 'utf8') };
});
const out = {
  description: 'Stroke icons (fill="none", a stroke) as whole SVG files, verbatim, and pairs to morph between. Used by the demo and the tests.',
  generator: 'scripts/extract-stroke-icons.mjs',
  sets,
  pairs: PAIRS,
  icons,
};
writeFileSync(resolve(root, 'test/fixtures/icons/stroke-icons.json'), `${JSON.stringify(out, null, 1)}\n`);
console.log(`${icons.length} icons, ${PAIRS.length} pairs: ${Object.entries(sets).map(([k, s]) => `${k} ${s.package}@${s.version}`).join(', ')}`);
