// Text inputs FONT:"TEXT" through the built CLI (issue 23): two texts blend letter by letter into
// the document shapeblend/text's blendText writes, --jobs N writes the same bytes, --pairing and
// --align, a text with any other input as two whole shapes, sequences, batch entries, inspect's
// line of letter pairs, and the typed errors (exit 2 naming the font and the character, exit 1
// for a text that does not read).
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { beforeAll, describe, expect, test } from 'vitest';
import { decodeDocument } from '../../src/format/decode.js';
import type { BlendDocumentV1, BlendSequenceV1 } from '../../src/format/types.js';
import { BlendInputError } from '../../src/shape/blend-input-error.js';
import { errorOfReply, replyOfError } from '../../src/cli/letter-pool.js';
import { textBlendError } from '../../src/cli/blend-inputs.js';
import { blendText, blendTextSequence, MAX_TEXT_LETTERS, shapeFromText, TextError } from '../../src/text/node.js';
import { cli, cliAsync, cliMain, courierWoff, ensureBuilt, tempDir, tinosWoff } from './run-cli.js';

beforeAll(ensureBuilt, 120_000);

// The fonts under short names, so that messages are what a user sees.
const dir = tempDir();
writeFileSync(join(dir, 'Courier.woff'), readFileSync(courierWoff));
writeFileSync(join(dir, 'Tinos.woff'), readFileSync(tinosWoff));
const run = (args: readonly string[]) => cli(args, { cwd: dir });
const runAsync = (args: readonly string[]) => cliAsync(args, { cwd: dir });
const bytes = { Courier: readFileSync(join(dir, 'Courier.woff')), Tinos: readFileSync(join(dir, 'Tinos.woff')) };
/** The text as shapeblend/text lays it out (the oracle of the CLI's documents). */
const laid = (font: 'Courier' | 'Tinos', text: string) => shapeFromText(bytes[font], text, { name: `${font}.woff` });

describe('blend \'FONT:"TEXT"\' \'FONT:"TEXT"\'', () => {
  test('two texts blend letter by letter: the document blendText writes, byte for byte, with the texts and their pairing', () => {
    const r = run(['blend', 'Courier.woff:"lo"', 'Tinos.woff:"ol"']);
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    const want = blendText(laid('Courier', 'lo'), laid('Tinos', 'ol'));
    expect(r.stdout).toBe(`${JSON.stringify(want)}\n`);
    const doc = decodeDocument(r.stdout);
    expect(doc.text).toEqual({ from: 'lo', to: 'ol', pairing: 'position', letters: [{ from: 0, to: 0, contours: expect.any(Number) }, { from: 1, to: 1, contours: expect.any(Number) }] });
    // The glyphs' frame: one em of 1000 units high, as wide as the wider text.
    const [x, y, w, h] = doc.viewBox!;
    expect([x, y, h]).toEqual([0, 0, 1000]);
    expect(w).toBeCloseTo(Math.max(laid('Courier', 'lo').width, laid('Tinos', 'ol').width), 3);
  });

  test('--jobs N: letter pairs solved in worker threads give the same bytes as one thread (a pair, and a sequence with --loop)', async () => {
    const pair = ['blend', 'Courier.woff:"lo"', 'Tinos.woff:"ol"'];
    // ab → ba → ab: each letter pair twice, solved once.
    const seq = ['blend', 'Courier.woff:"ab"', 'Courier.woff:"ba"', '--loop', '--no-guard'];
    const [one, three, seqOne, seqTwo] = await Promise.all([runAsync(pair), runAsync([...pair, '--jobs', '3']), runAsync(seq), runAsync([...seq, '-j', '2'])]);
    for (const r of [one, three, seqOne, seqTwo]) expect(r.status, r.stderr).toBe(0);
    expect(three.stdout).toBe(one.stdout);
    expect(seqTwo.stdout).toBe(seqOne.stdout);
    // The sequence is blendTextSequence's (letter pairs solved once for all steps).
    const texts = [laid('Courier', 'ab'), laid('Courier', 'ba')];
    expect(seqOne.stdout).toBe(`${JSON.stringify(blendTextSequence(texts, { guard: false, loop: true }))}\n`);
    const steps = (JSON.parse(seqOne.stdout) as BlendSequenceV1).steps;
    expect(steps.map((d) => [d.text?.from, d.text?.to])).toEqual([['ab', 'ba'], ['ba', 'ab']]);
  }, 40_000);

  test('--pairing lcs and --align center reach blendText (also through --pair-timeout\'s worker); inspect lists the letter pairs', () => {
    const out = join(dir, 'sign.json');
    const r = run(['blend', 'Courier.woff:"Sign"', 'Courier.woff:"Sing"', '--pairing', 'lcs', '--align', 'center', '--no-guard', '--pair-timeout', '20', '-o', out]);
    expect(r.status, r.stderr).toBe(0);
    const want = blendText(laid('Courier', 'Sign'), laid('Courier', 'Sing'), { pairing: 'lcs', align: 'center', guard: false });
    expect(readFileSync(out, 'utf8')).toBe(`${JSON.stringify(want)}\n`);
    const report = run(['inspect', out]);
    expect(report.stdout).toContain('\ntext: "Sign" → "Sing", by longest common subsequence: S→S i→i g→∅ n→n ∅→g\n');
    expect((JSON.parse(run(['inspect', out, '--json']).stdout) as { text: unknown }).text).toEqual(want.text);
  });

  test('a text and a glyph blend as two whole shapes; --pairing, --align and --jobs are refused for them (exit 1)', () => {
    const r = run(['blend', 'Courier.woff:"o"', 'Tinos.woff:c', '--no-guard']);
    expect(r.status, r.stderr).toBe(0);
    const doc = decodeDocument(r.stdout) as BlendDocumentV1;
    expect(doc.text).toBeUndefined();
    const refused = run(['blend', 'Courier.woff:"o"', 'Tinos.woff:c', '--pairing', 'lcs', '--jobs', '2']);
    expect(refused.status).toBe(1);
    expect(refused.stderr).toBe('shapeblend: usage error: --pairing, --jobs are for texts blended letter by letter, and Tinos.woff:c is not a text: write a text as FONT:"TEXT", e.g. \'Tinos.ttf:"Hello"\'\n');
    expect(run(['blend', 'Courier.woff:"o"', 'Tinos.woff:"c"', '--align', 'middle']).stderr).toMatch(/--align "middle": expected "start", "center" or "end"/);
    expect(run(['blend', 'Courier.woff:"o"', 'Tinos.woff:"c"', '--jobs', '2', '--pair-timeout', '5']).status).toBe(1);
    expect(run(['blend', 'Courier.woff:"o"', 'Tinos.woff:"c"', '--paint', 'stroke']).stderr).toMatch(/usage error: --paint stroke: text is filled/);
  });

  test('outline prints a text\'s letters as one shape', () => {
    const r = run(['outline', 'Courier.woff:"l o"', '--digits', '1']);
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout.match(/M/g)?.length).toBe(laid('Courier', 'l o').contours.length);
  });
});

test('blend --help documents FONT:"TEXT", its escapes and limit, and --pairing, --align, --jobs', () => {
  const help = run(['blend', '--help']).stdout;
  expect(help).toContain('FONT.ttf:"TEXT"');
  expect(help).toContain('Inside the quotes \\" is a quote');
  expect(help).toContain('\\\\ a backslash and \\U+ with 4 to 6 hex digits a code point');
  expect(help).toContain(`${MAX_TEXT_LETTERS} letters`);
  for (const flag of ['--pairing P', '--align A', '-j, --jobs N']) expect(help).toContain(flag);
});

describe('text errors name the font and the character', () => {
  test('an empty text: exit 2 [text-empty]', () => {
    const r = run(['blend', 'Courier.woff:""', 'Tinos.woff:"a"']);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe('shapeblend: error [text-empty]: Courier.woff: the text is empty\n');
  });

  test(`a text over MAX_TEXT_LETTERS (${MAX_TEXT_LETTERS}) letters: exit 2 [text-too-long]`, () => {
    const long = 'a'.repeat(MAX_TEXT_LETTERS + 1);
    const r = run(['blend', 'Courier.woff:"a"', `Tinos.woff:"${long}"`]);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe(`shapeblend: error [text-too-long]: Tinos.woff: the text "${'a'.repeat(40)}…" has ${MAX_TEXT_LETTERS + 1} letters, more than the limit of ${MAX_TEXT_LETTERS}\n`);
  });

  test('a character the font lacks: exit 2 [text-no-glyph] naming the code point and the letter', () => {
    const r = run(['blend', 'Courier.woff:"a"', 'Tinos.woff:"ab中"']);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe('shapeblend: error [text-no-glyph]: Tinos.woff: the font has no glyph for U+4E2D "中" (letter 3 of "ab中")\n');
  });

  test('a damaged font: exit 2 [font-parse] naming the file', () => {
    writeFileSync(join(dir, 'Broken.ttf'), Buffer.from('not a font at all, not at all'));
    const r = run(['blend', 'Broken.ttf:"a"', 'Tinos.woff:"a"']);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/^shapeblend: error \[font-parse\]: Broken\.ttf: /);
  });

  test('an unknown escape: exit 1 naming the character in the argument; \\U+ and \\" read', () => {
    const r = run(['blend', 'Courier.woff:"a\\qb"', 'Tinos.woff:"a"']);
    expect(r.status).toBe(1);
    // C o u r i e r . w o o f : " a \ : the backslash is character 16.
    expect(r.stderr).toMatch(/^shapeblend: usage error: Courier\.woff:"a\\qb": the backslash at character 16 before "q" is not an escape/);
    const ok = run(['outline', 'Courier.woff:"\\"\\U+0041"']);
    expect(ok.status, ok.stderr).toBe(0);
    expect(ok.stdout.match(/M/g)?.length).toBe(laid('Courier', '"A').contours.length);
  });
});

describe('letter pairs in worker threads', () => {
  test('a worker\'s failure is the typed error it was in the worker: BlendInputError, TextError', () => {
    const e = errorOfReply(replyOfError(0, new BlendInputError('not-finite', 'from.contours[0].points[3]', 'expected a finite number, got NaN')) as never);
    expect(e).toBeInstanceOf(BlendInputError);
    expect(e).toMatchObject({ code: 'not-finite', path: 'from.contours[0].points[3]', message: 'from.contours[0].points[3]: expected a finite number, got NaN' });
    const t = errorOfReply(replyOfError(1, new TextError('bad-option', 'option "paint": no', 2)) as never);
    expect(t).toBeInstanceOf(TextError);
    expect(t).toMatchObject({ code: 'bad-option', letter: 2, message: 'option "paint": no' });
  });

  test('the built pool rejects with the worker\'s error when a letter pair cannot be solved', async () => {
    const pool = (await import(pathToFileURL(join(cliMain, '../letter-pool.js')).href)) as typeof import('../../src/cli/letter-pool.js');
    const o = laid('Courier', 'o').letters[0];
    const bad = { contours: o.shape!.contours.map((c) => ({ ...c, points: c.points.map((v, i) => (i === 3 ? Number.NaN : v)) })), fillRule: 'nonzero' as const };
    const jobs = [{ key: 'fine', from: o.shape, to: o.shape }, { key: 'bad', from: o.shape, to: bad }];
    const err = await pool.solveLetters(jobs, { guard: false }, 2).then(() => null, (e: unknown) => e as Error & { code?: string });
    expect(err?.name).toBe('BlendInputError');
    expect(err?.code).toBe('not-finite');
    // The command names it as it names the same failure in one thread: exit 2 [blend].
    expect(textBlendError(err, 'a.woff:"o"', 'b.woff:"o"')).toMatchObject({ exitCode: 2, code: 'blend', message: `a.woff:"o" → b.woff:"o": ${err!.message}` });
    const solved = await pool.solveLetters([jobs[0]], { guard: false }, 4);
    expect([...solved.keys()]).toEqual(['fine']);
  });
});

describe('batch entries of texts', () => {
  test('"from"/"to" texts with "pairing" in options; up to date on the second run; "pairing" for a glyph entry fails', async () => {
    const b = tempDir();
    writeFileSync(join(b, 'Courier.woff'), bytes.Courier);
    writeFileSync(join(b, 'manifest.json'), JSON.stringify([
      { from: 'Courier.woff:"Sign"', to: 'Courier.woff:"Sing"', out: 'out/sign.json', options: { pairing: 'lcs', guard: false } },
      { from: 'Courier.woff:o', to: 'Courier.woff:c', out: 'out/oc.json', options: { pairing: 'lcs' } },
      { from: 'Courier.woff:"ab"', to: 'Courier.woff:"abc"', out: 'out/abc.json', options: { align: 'center', guard: false } },
    ]));
    const first = await cliAsync(['batch', 'manifest.json', '-j', '1'], { cwd: b });
    expect(first.status).toBe(2);
    expect(first.stderr).toMatch(/out\/oc\.json \(entry 2, \$\[1\]\): \[manifest-option\] \$\[1\]\.options\.pairing: is for two texts/);
    const want = blendText(laid('Courier', 'Sign'), laid('Courier', 'Sing'), { pairing: 'lcs', guard: false });
    expect(readFileSync(join(b, 'out/sign.json'), 'utf8')).toBe(`${JSON.stringify(want)}\n`);
    // The document records the alignment, so a centred entry is up to date too; asked for another, it is made again.
    expect(JSON.parse(readFileSync(join(b, 'out/abc.json'), 'utf8')).text.align).toBe('center');
    const again = await cliAsync(['batch', 'manifest.json', '-j', '1'], { cwd: b });
    expect(again.stdout).toMatch(/2 up to date/);
    writeFileSync(join(b, 'manifest.json'), JSON.stringify([{ from: 'Courier.woff:"ab"', to: 'Courier.woff:"abc"', out: 'out/abc.json', options: { align: 'end', guard: false } }]));
    const moved = await cliAsync(['batch', 'manifest.json', '-j', '1'], { cwd: b });
    expect(moved.stdout).toMatch(/written  out\/abc\.json/);
    expect(JSON.parse(readFileSync(join(b, 'out/abc.json'), 'utf8')).text.align).toBe('end');
  });
});
