// The fuzz class "files that are not what they claim" (issue 25): devices, FIFOs, folders, links
// to them, files over the input limit, endless streams, and SVG documents that reference such
// files from the inside (<image>, <feImage>, with any prefix, href spelling, placement, or hidden
// in a DOCTYPE entity), which the usvg normaliser must never open.
//
// Every case is built in microseconds from a set of files made once (hostileFileSet) and must
// end at once: a path in a typed InputError (`input-not-regular`, `input-too-large`,
// `file-unreadable`) or in its bytes when it is a small regular file; an SVG in a document
// without anything that loads a file, which resvg then normalises without opening one (a FIFO
// left unopened is what proves it: opening it would block the case, which the long run reports
// as a hang; /dev/zero would show as memory).
//
// Wiring (test/fuzz/targets.ts, long-run.ts, fuzz.test.ts; not edited here):
//   const files = hostileFileSet();                      // once, in a temporary folder (Linux: mkfifo)
//   ['hostile-file', 2, hostileFiles(files).map((c) => () => hostileFileCase(c))]
//   and, in fuzz.test.ts only (it is async): fc.asyncProperty(endlessStreams, endlessStreamCase)
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, statSync, symlinkSync, truncateSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Readable } from 'node:stream';
import fc from 'fast-check';
import { XMLParser } from 'fast-xml-parser';
import { InputError } from '../../src/cli/cli-error.js';
import { selfContainedSvg } from '../../src/cli/input/normalize-svg.js';
import { MAX_FONT_BYTES, MAX_INPUT_BYTES, readInputFile, readStreamText } from '../../src/cli/input/read-input-file.js';
import { readSvg } from '../../src/cli/input/read-svg.js';
import type { Outcome } from './targets.js';

const require = createRequire(import.meta.url);

/** The files the cases point at, made once. */
export interface HostileFileSet {
  readonly dir: string;
  /** Paths that are not regular files, or are large (refused under a limit below their size). */
  readonly refused: readonly string[];
  /** Small regular files: each must be read whole (under a limit of at least their size). */
  readonly regular: readonly string[];
  /** What an SVG may reference: the refused paths, plus a FIFO that blocks whoever opens it. */
  readonly references: readonly string[];
}

/**
 * Makes the hostile files in a fresh temporary folder: a FIFO with no writer, a folder, links
 * to /dev/zero, /dev/urandom and the FIFO, sparse files one byte over the input and font limits
 * (nothing written), and two small regular files.
 */
export function hostileFileSet(dir = mkdtempSync(join(tmpdir(), 'shapeblend-hostile-'))): HostileFileSet {
  const fifo = join(dir, 'no-writer.fifo');
  const made = spawnSync('mkfifo', [fifo]);
  if (made.status !== 0) throw new Error(`mkfifo failed: ${made.stderr}`);
  const folder = join(dir, 'folder.svg');
  mkdirSync(folder);
  const links: string[] = [];
  for (const [name, target] of [['zero.svg', '/dev/zero'], ['urandom.ttf', '/dev/urandom'], ['fifo-link.svg', fifo]] as const) {
    symlinkSync(target, join(dir, name));
    links.push(join(dir, name));
  }
  const big = join(dir, 'big.svg');
  writeFileSync(big, '<svg xmlns="http://www.w3.org/2000/svg">');
  truncateSync(big, MAX_INPUT_BYTES + 1);
  const bigFont = join(dir, 'big.woff2');
  writeFileSync(bigFont, '');
  truncateSync(bigFont, MAX_FONT_BYTES + 1);
  const small = join(dir, 'small.svg');
  writeFileSync(small, '<svg xmlns="http://www.w3.org/2000/svg"><rect width="1" height="1"/></svg>');
  const empty = join(dir, 'empty.svg');
  writeFileSync(empty, '');
  const refused = ['/dev/zero', '/dev/urandom', '/dev/null', fifo, folder, ...links, big, bigFont];
  return { dir, refused, regular: [small, empty], references: [...refused, `${dir}/missing.png`] };
}

/** One case: a path given as an input (with the limit it is read under), or an SVG document. */
export type HostileFileCase =
  | { readonly kind: 'path'; readonly path: string; readonly limit: number }
  | { readonly kind: 'svg'; readonly text: string };

/** How an SVG may point at a file: the href's spelling. */
const hrefSpelling = fc.constantFrom(
  (p: string) => p, (p: string) => `file://${p}`, (p: string) => ` ${p} `, (p: string) => `${p}#frag`,
  (p: string) => p.replace(/\//g, '&#47;'), (p: string) => `../../../../../../..${p}`,
);
/** The element and attribute that load it. */
const loader = fc.constantFrom(
  (h: string) => `<image href="${h}" width="4" height="4"/>`,
  (h: string) => `<image xlink:href="${h}" width="4" height="4"/>`,
  (h: string) => `<svg:image xlink:href="${h}" width="4" height="4"/>`,
  (h: string) => `<filter id="f"><feImage href="${h}"/></filter><rect filter="url(#f)" width="4" height="4"/>`,
  (h: string) => `<image href="${h}" width="4" height="4"><title>t</title></image>`,
  (h: string) => `<use href="${h}#x"/>`,
);
/** Where in the document it sits. */
const placement = fc.constantFrom(
  (m: string) => m,
  (m: string) => `<defs>${m}</defs>`,
  (m: string) => `<pattern id="p" width="4" height="4">${m}</pattern><rect fill="url(#p)" width="4" height="4"/>`,
  (m: string) => `<mask id="k">${m}</mask><rect mask="url(#k)" width="4" height="4"/>`,
  (m: string) => `<symbol id="s">${m}</symbol><use href="#s"/>`,
  (m: string) => `<svg x="1" y="1" width="8" height="8">${m}</svg>`,
  (m: string) => `<g transform="scale(2)"><g>${m}</g></g>`,
);

/** An SVG that goes through the normaliser (a <style>) and references `path` from inside. */
function svgReferencing(path: string, spell: (p: string) => string, load: (h: string) => string, place: (m: string) => string, viaEntity: boolean): string {
  const markup = place(load(spell(path)));
  const head = '<svg xmlns="http://www.w3.org/2000/svg" xmlns:svg="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" viewBox="0 0 10 10">';
  const body = '<style>.a { fill: #123 }</style><rect class="a" width="5" height="5"/>';
  if (!viaEntity) return `${head}${body}${markup}</svg>`;
  // The markup as an internal entity, its "<" as a character reference: an XML processor that
  // expands it makes elements of it.
  const value = markup.replace(/&/g, '&#38;').replace(/</g, '&#60;').replace(/"/g, '&#34;');
  return `<!DOCTYPE svg [<!ENTITY hostile "${value}">]>${head}${body}&hostile;</svg>`;
}

/** The cases over a set of hostile files. */
export function hostileFiles(set: HostileFileSet): fc.Arbitrary<HostileFileCase> {
  const limit = fc.constantFrom(MAX_INPUT_BYTES, MAX_FONT_BYTES, 16);
  return fc.oneof(
    fc.tuple(fc.constantFrom(...set.refused, ...set.regular), limit).map(([path, l]): HostileFileCase => ({ kind: 'path', path, limit: l })),
    fc.tuple(fc.constantFrom(...set.references), hrefSpelling, loader, placement, fc.boolean())
      .map(([p, s, l, pl, e]): HostileFileCase => ({ kind: 'svg', text: svgReferencing(p, s, l, pl, e) })),
  );
}

/** resvg, when the optional dependency is installed (loaded once, synchronously). */
let resvg: { Resvg: new (svg: string, o?: object) => { toString(): string } } | null | undefined;
function loadResvg() {
  if (resvg === undefined) {
    try {
      resvg = require('@resvg/resvg-js') as typeof resvg;
    } catch {
      resvg = null;
    }
  }
  return resvg;
}

/** The first element or reference in `safe` that could make usvg load a file, or null. */
function loadingPart(safe: string): string | null {
  const tree = new XMLParser({ preserveOrder: true, ignoreAttributes: false, attributeNamePrefix: '', trimValues: false, processEntities: true }).parse(safe) as unknown[];
  const stack = [...tree] as Array<Record<string, unknown>>;
  while (stack.length > 0) {
    const n = stack.pop()!;
    const tag = Object.keys(n).find((k) => k !== ':@');
    if (tag === undefined || tag.startsWith('#')) continue;
    if (tag.startsWith('!') || tag.startsWith('?')) return `<${tag}>`;
    const local = tag.slice(tag.lastIndexOf(':') + 1).toLowerCase();
    if (local === 'image' || local === 'feimage') return `<${tag}>`;
    for (const [k, v] of Object.entries((n[':@'] ?? {}) as Record<string, unknown>)) {
      if (/(^|:)href$/i.test(k) && !String(v).trim().startsWith('#')) return `${k}="${String(v)}"`;
    }
    stack.push(...((n[tag] as Array<Record<string, unknown>>) ?? []));
  }
  return null;
}

/** Runs a case: see the module's comment for what passes. */
export function hostileFileCase(c: HostileFileCase): Outcome {
  if (c.kind === 'path') {
    // What the file really is decides the verdict: anything but a regular file within the limit is refused.
    let size: number | null = null;
    try {
      const st = statSync(c.path);
      if (st.isFile() && st.size <= c.limit) size = st.size;
    } catch { /* missing: refused */ }
    try {
      const bytes = readInputFile(c.path, 'case', c.limit);
      if (size === null) return { kind: 'violation', what: `${c.path} was read (${bytes.length} bytes) instead of refused under the limit ${c.limit}` };
      if (bytes.length !== size) return { kind: 'violation', what: `${c.path}: ${bytes.length} bytes read of ${size}` };
      return { kind: 'result' };
    } catch (e) {
      if (e instanceof InputError && ['input-not-regular', 'input-too-large', 'file-unreadable'].includes(e.code)) {
        if (size !== null) return { kind: 'violation', what: `${c.path} (${size} bytes, a regular file) was refused: ${e.message}` };
        if (!e.message.startsWith('case: ')) return { kind: 'violation', what: `the message does not name the file: ${e.message}` };
        return { kind: 'typed', code: e.code };
      }
      return { kind: 'violation', what: `${c.path}: untyped ${(e as Error)?.name}: ${String((e as Error)?.message ?? e).slice(0, 200)}` };
    }
  }
  let safe: string | null;
  try {
    safe = selfContainedSvg(c.text);
  } catch (e) {
    return { kind: 'violation', what: `selfContainedSvg threw ${(e as Error)?.name}: ${String((e as Error)?.message ?? e).slice(0, 200)}` };
  }
  if (safe === null) return { kind: 'typed', code: 'unparsed' };
  const part = loadingPart(safe);
  if (part !== null) return { kind: 'violation', what: `the text given to resvg still loads a file: ${part}` };
  const r = loadResvg();
  if (!r) return { kind: 'result' };
  let normalized: string;
  try {
    // What normalizeSvg does, synchronously: a FIFO opened here would block this case.
    normalized = new r.Resvg(safe, { font: { loadSystemFonts: false }, logLevel: 'off' }).toString();
  } catch {
    return { kind: 'typed', code: 'resvg-refused' };
  }
  try {
    readSvg(normalized, 'case.svg');
    return { kind: 'result' };
  } catch (e) {
    if (e instanceof InputError) return { kind: 'typed', code: e.code };
    return { kind: 'violation', what: `readSvg of the normalised text: untyped ${(e as Error)?.name}: ${String((e as Error)?.message ?? e).slice(0, 200)}` };
  }
}

/** An endless (or merely long) stdin: chunk size and whether it ever ends. */
export const endlessStreams: fc.Arbitrary<{ chunk: number; chunks: number | null }> = fc.record({
  chunk: fc.constantFrom(1, 4096, 65536, 1 << 20),
  chunks: fc.option(fc.integer({ min: 0, max: 64 }), { nil: null }),
});

/**
 * Reads a stream of `chunks` chunks of `chunk` bytes (null: for ever) as stdin is read: it must
 * give the text when it fits the limit, else `input-too-large` once the limit is passed, having
 * kept no more than the limit in memory.
 */
export async function endlessStreamCase(s: { chunk: number; chunks: number | null }): Promise<Outcome> {
  const limit = 4 << 20;
  const block = Buffer.alloc(s.chunk, 0x20);
  let sent = 0;
  const stream = new Readable({
    read() {
      if (s.chunks !== null && sent >= s.chunks) return void this.push(null);
      sent++;
      this.push(block);
    },
  });
  const total = s.chunks === null ? Infinity : s.chunk * s.chunks;
  try {
    const text = await readStreamText(stream, '<stdin>', limit);
    if (total > limit) return { kind: 'violation', what: `${total} bytes accepted past the limit ${limit}` };
    return text.length === total ? { kind: 'result' } : { kind: 'violation', what: `${text.length} characters read of ${total}` };
  } catch (e) {
    if (e instanceof InputError && e.code === 'input-too-large' && total > limit) {
      // Reading stops at the limit: at most one chunk past it was produced (the one that crossed).
      if ((sent - 1) * s.chunk > limit + 16 * s.chunk) return { kind: 'violation', what: `${sent} chunks pulled before the refusal` };
      return { kind: 'typed', code: e.code };
    }
    return { kind: 'violation', what: `untyped ${(e as Error)?.name}: ${String((e as Error)?.message ?? e).slice(0, 200)}` };
  }
}
