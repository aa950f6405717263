// Checks the links and images of a README as npm's package page shows it: there, a relative
// path resolves nowhere, so every image must be an absolute URL, and the package's own figures
// are served by jsDelivr from the published tarball (https://cdn.jsdelivr.net/npm/<name>@<version>/<file>),
// which only works for the version being published and a file that ships. Relative links are
// refused too; in-page anchors must name a heading; links into the GitHub repository must name
// a file or folder that exists in this checkout.
import { existsSync } from 'node:fs';
import { join } from 'node:path';

export interface LinkRules {
  /** The package's name and the version being published (package.json). */
  name: string;
  version: string;
  /** Paths inside the tarball ('docs/figures/lattice.png'), as npm pack lists them. */
  packed: ReadonlySet<string>;
  /** The repository as GitHub serves it ('https://github.com/owner/repo') and this checkout's folder. */
  repository: string;
  checkout: string;
}

export interface Reference {
  line: number;
  kind: 'image' | 'link';
  url: string;
}

/** The text with fenced code blocks and inline code blanked out (newlines kept, so offsets keep their lines). */
function withoutCode(text: string): string {
  const blank = (s: string) => s.replace(/[^\n]/g, ' ');
  return text
    .replace(/^(```|~~~)[^\n]*\n[\s\S]*?^\1[^\n]*$/gm, blank)
    .replace(/(`+)[^`\n][\s\S]*?\1/g, blank)
    .replace(/<!--[\s\S]*?-->/g, blank);
}

/** Every image and link of a Markdown text: inline, reference definitions, and HTML <img src> / <a href>. */
export function references(markdown: string): Reference[] {
  const text = withoutCode(markdown);
  const lineAt = (offset: number) => text.slice(0, offset).split('\n').length;
  const out: Reference[] = [];
  const destination = String.raw`\(\s*<?([^)\s>]*)>?(?:\s+(?:"[^"]*"|'[^']*'))?\s*\)`;
  for (const m of text.matchAll(new RegExp(String.raw`!\[[^\]]*\]` + destination, 'g'))) out.push({ line: lineAt(m.index), kind: 'image', url: m[1] });
  for (const m of text.matchAll(new RegExp(String.raw`(?<!!)\[(?:[^\[\]]|\[[^\]]*\])*\]` + destination, 'g'))) out.push({ line: lineAt(m.index), kind: 'link', url: m[1] });
  for (const m of text.matchAll(/^ {0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s|$)/gm)) out.push({ line: lineAt(m.index), kind: 'link', url: m[1] });
  for (const m of text.matchAll(/<img\b[^>]*?\bsrc\s*=\s*["']([^"']*)["']/gi)) out.push({ line: lineAt(m.index), kind: 'image', url: m[1] });
  for (const m of text.matchAll(/<a\b[^>]*?\bhref\s*=\s*["']([^"']*)["']/gi)) out.push({ line: lineAt(m.index), kind: 'link', url: m[1] });
  return out.sort((a, b) => a.line - b.line);
}

/** GitHub's anchor for a heading: lower case, punctuation dropped, spaces as hyphens; repeats get -1, -2, … */
export function headingAnchors(markdown: string): Set<string> {
  const anchors = new Set<string>();
  const seen = new Map<string, number>();
  for (const m of withoutCodeBlocks(markdown).matchAll(/^#{1,6}\s+(.+?)\s*#*\s*$/gm)) {
    const base = m[1].replace(/`/g, '').toLowerCase().replace(/[^\p{L}\p{N}\s_-]/gu, '').replace(/\s/g, '-');
    const n = seen.get(base) ?? 0;
    seen.set(base, n + 1);
    anchors.add(n === 0 ? base : `${base}-${n}`);
  }
  return anchors;
}

function withoutCodeBlocks(text: string): string {
  return text.replace(/^(```|~~~)[^\n]*\n[\s\S]*?^\1[^\n]*$/gm, (s) => s.replace(/[^\n]/g, ' '));
}

/** One line per reference that would not work on npm's page, naming the line, the URL and why. */
export function linkProblems(markdown: string, file: string, rules: LinkRules): string[] {
  const anchors = headingAnchors(markdown);
  const cdn = `https://cdn.jsdelivr.net/npm/${rules.name}@`;
  const repo = rules.repository.replace(/\/$/, '');
  const problems: string[] = [];
  for (const { line, kind, url } of references(markdown)) {
    const fail = (why: string) => problems.push(`${file}:${line}: ${kind} ${url || '(empty)'}: ${why}`);
    if (url.startsWith(cdn)) {
      const rest = url.slice(cdn.length);
      const slash = rest.indexOf('/');
      const version = slash < 0 ? rest : rest.slice(0, slash);
      const path = slash < 0 ? '' : decodeURIComponent(rest.slice(slash + 1).split(/[?#]/)[0]);
      if (version !== rules.version) fail(`names version ${version}, but package.json's version is ${rules.version}`);
      else if (!rules.packed.has(path)) fail(`${path || 'no file'} is not in the packed tarball (add it to package.json "files")`);
    } else if (url.startsWith(`${repo}/blob/`) || url.startsWith(`${repo}/tree/`)) {
      // …/blob/<ref>/<path>: the path must exist here (a ref other than the checkout's is not checked further).
      const path = decodeURIComponent(url.slice(repo.length).split('/').slice(3).join('/').split(/[?#]/)[0]);
      if (path !== '' && !existsSync(join(rules.checkout, path))) fail(`${path} does not exist in the repository`);
    } else if (/^https?:\/\//i.test(url)) {
      // Another site: fine as it is.
    } else if (url.startsWith('#')) {
      if (kind === 'image') fail('an image must be an absolute URL');
      else if (!anchors.has(decodeURIComponent(url.slice(1)))) fail(`no heading has the anchor ${url}`);
    } else if (kind === 'link' && /^mailto:/i.test(url)) {
      // An address: fine.
    } else if (kind === 'image') {
      fail(`a relative image does not show on npm; use ${cdn}${rules.version}/${url.replace(/^\.?\//, '')}`);
    } else {
      fail(`a relative link does not resolve on npm; use ${repo}/blob/main/${url.replace(/^\.?\//, '')}`);
    }
  }
  return problems;
}
