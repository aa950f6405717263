// The README's text snippet (examples/snippets/text.ts), run as a user runs it: bundled with its
// imports left to Node, so `shapeblend/text` is the package's own built entry (dist/text/node.js).
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { build } from 'esbuild';
import { expect, test } from 'vitest';
import { decodeDocument } from '../../src/format/decode.js';

const repo = resolve(import.meta.dirname, '../..');

test('README text snippet: "Sign in" → "Signed" by common letters, centred, from two .woff2 files', async () => {
  // Inside the repository (.tmp/, ignored by git, not shipped), where the package resolves itself by name.
  mkdirSync(join(repo, '.tmp'), { recursive: true });
  const dir = mkdtempSync(join(repo, '.tmp/readme-text-'));
  const snippet = join(dir, 'snippet.mjs');
  await build({ entryPoints: [join(repo, 'examples/snippets/text.ts')], bundle: true, packages: 'external', platform: 'node', format: 'esm', outfile: snippet, logLevel: 'silent' });
  const main = join(dir, 'main.mjs');
  writeFileSync(main, `import { signedHeadline } from ${JSON.stringify(snippet)};\nconst f = (n) => 'node_modules/@fontsource/' + n + '/files/' + n + '-latin-400-normal.woff2';\nprocess.stdout.write(JSON.stringify(signedHeadline(f('inter'), f('inter'))));\n`);
  try {
    const doc = decodeDocument(execFileSync(process.execPath, [main], { cwd: repo, encoding: 'utf8', maxBuffer: 64 << 20 }));
    expect(doc.text).toMatchObject({ from: 'Sign in', to: 'Signed', pairing: 'lcs' });
    expect(doc.quality?.clean).toBe(true);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}, 60_000);
