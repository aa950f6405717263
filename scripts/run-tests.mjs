// The test command (`npm test`): type-checks, runs every vitest suite, then prints the plain
// closing line `N passed, N failed[, N skipped]` that CI reads (vitest's own summary is not
// recognised there). Exit code: 0 only if the type-check and every test passed. Where Chromium is
// missing and CI is not set, the browser suites skip (test/helpers/browser.ts) and a one-line
// notice before the closing line says so and how to install it.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, existsSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';

const run = (cmd, args) => spawnSync(cmd, args, { stdio: 'inherit', shell: false });

// A fresh clone has no node_modules: install exactly what the lock file says first.
if (!existsSync('node_modules/.bin/vitest')) {
  const ci = run('npm', ['ci', '--no-audit', '--no-fund']);
  if (ci.status !== 0) {
    console.log('0 passed, 1 failed');
    process.exit(1);
  }
}

// The built dist/ is what the packaging and CLI tests exercise under plain Node. It comes first:
// the type-check includes examples/ that import 'shapeblend/…' by name, which resolves through
// package.json's exports to the built declarations (absent in a fresh clone).
const build = run('npm', ['run', 'build', '--silent']);
const buildOk = build.status === 0;
if (!buildOk) console.error('build failed');

const tsc = run('npx', ['tsc', '-p', 'tsconfig.json', '--noEmit']);
const typecheckOk = tsc.status === 0;
if (!typecheckOk) console.error('type-check failed');

const out = join(mkdtempSync(join(tmpdir(), 'shapeblend-test-')), 'results.json');
const vt = run('npx', ['vitest', 'run', '--reporter=default', '--reporter=json', `--outputFile.json=${out}`, ...process.argv.slice(2)]);

let passed = 0, failed = 0, skipped = 0;
if (existsSync(out)) {
  const r = JSON.parse(readFileSync(out, 'utf8'));
  passed = r.numPassedTests;
  failed = r.numFailedTests;
  skipped = r.numPendingTests + r.numTodoTests;
  // A file that failed without a failing test (it did not load, or a beforeAll threw and its
  // tests were reported skipped) counts as one failure.
  for (const f of r.testResults) if (f.status === 'failed' && !f.assertionResults.some((a) => a.status === 'failed')) failed++;
} else {
  failed++;
}
rmSync(dirname(out), { recursive: true, force: true });
if (!typecheckOk) failed++;
if (!buildOk) failed++;
// The same path and install command as test/helpers/browser.ts (CHROMIUM, INSTALL_CHROMIUM).
const chromium = process.env.SHAPEBLEND_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromium) && !process.env.CI) {
  console.log(`notice: no Chromium at ${chromium}, so the browser suites were skipped; install it with: apt-get install -y chromium`);
}
console.log(`${passed} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ''}`);
process.exit(vt.status === 0 && typecheckOk && buildOk && failed === 0 ? 0 : 1);
