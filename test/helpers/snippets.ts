// The snippet markers of the README and the docs pages: a fenced block right after
// `<!-- snippet: FILE -->` quotes FILE verbatim (checked by test/package/readme-snippets.test.ts
// and test/docs/docs-site.test.ts).

/** The marked blocks of a Markdown text: the file named by the marker, the block's language and body. */
export function markedSnippets(md: string): Array<{ file: string; lang: string; body: string }> {
  const out: Array<{ file: string; lang: string; body: string }> = [];
  const re = /^<!-- snippet: (\S+) -->\n```([^\n`]*)\n([\s\S]*?)^```$/gm;
  for (let m = re.exec(md); m; m = re.exec(md)) out.push({ file: m[1], lang: m[2].trim(), body: m[3] });
  return out;
}
