// Every usage text of the CLI, in one place (docs/design.md §10.4: one printUsage(), as in
// opentype.js's bin/ot).
// Reference: docs/design.md §10.4.

import { GENERATOR } from '../format/generator.js';
import { blendFlagHelp } from './blend-flags.js';

/** The package version, e.g. "0.1.0" (GENERATOR is kept equal to package.json's by a test). */
export const VERSION = GENERATOR.replace(/^shapeblend /, '');

const INPUTS = `Inputs (FROM, TO, and "from"/"to" in a manifest):
  FILE.svg            every filled shape of the file, as one shape: path, rect (rx/ry), circle,
                      ellipse, polyline, polygon, with transform attributes (nested groups
                      composed) applied; fill="none" elements and <line> are skipped
  FILE.svg#ID         one element, or a group and its children; a picked shape with fill="none"
                      gives its (possibly open) curve
  FONT.woff2:G        glyph of character G from a .woff2, .woff, .ttf or .otf font (opentype.js;
  FONT.ttf:U+0047     a .woff2 is decompressed by Google's woff2 decoder first); also by code
                      point, or FONT.otf:name by glyph name. Frame: y down, 1 em = 1000,
                      baseline at y = 800, pen origin at x = 0
  FONT.ttf:"TEXT"     a line of text laid out in the font (its advances and kerning, at most
                      64 letters), in the glyphs' frame: the quotes are part of the argument,
                      so in a shell write 'Tinos.ttf:"Hello"'. Inside the quotes \\" is a quote,
                      \\\\ a backslash and \\U+ with 4 to 6 hex digits a code point (read up to 6
                      digits: before a hex digit write all 6, \\U+0000E9F is "éF"); a backslash
                      before anything else is a usage error naming its character. Two texts
                      blend letter by letter (see "Texts"); a text and another input blend as
                      two whole shapes. An empty text [text-empty], a longer one
                      [text-too-long], a character the font lacks [text-no-glyph]: exit code 2
  -                   an SVG document on standard input
  --from-d D, --to-d D  raw SVG path data instead of FROM / TO ("-" reads it from stdin)
  An input is a regular file of at most 16 MiB (a font: 32 MiB), or stdin (16 MiB): a device,
  a FIFO or a folder is refused [input-not-regular], a larger one too [input-too-large], exit
  code 2. SVG read through resvg's normaliser (for <style>, <use>, <text>) loads no other file:
  <image> is skipped and system fonts are not loaded, so <text> draws nothing.`;

const OUTPUT_FILES = `Output files (-o, --meta, a manifest's "out" and "meta"):
  A regular file is written atomically: a temporary file beside it is renamed over it, so a
  reader sees the old file or the new one. A symbolic link is written through to its target
  the same way (the link stays a link); a dangling link creates its target if the target's
  folder exists. A FIFO, a character device (/dev/null) or /dev/stdout is opened and written,
  never replaced; a full device (/dev/full) is an error [file-unwritable], exit code 2, and so
  is a name ending in "/" (a folder). An output that is the same file as an input (after
  symbolic links, or the same inode) is refused before any work, naming both
  [output-is-input]: exit code 1.`;

const COMMON = `  --quiet             no warnings on stderr
  --debug             print the stack of any error
  -h, --help          this help`;

const TEXTS: Record<string, string> = {
  main: `shapeblend ${VERSION} — least-work shape blending (Sederberg & Greenwood 1995)

Usage:
  shapeblend blend FROM TO [-o OUT.json] [options]   blend two shapes into a document
  shapeblend blend A B C … [--loop] [-o SEQ.json]    a sequence A → B → C (→ A) of blends
  shapeblend batch MANIFEST.json [--jobs N] [--force]  many blends, in parallel
  shapeblend inspect DOC.json [--json]               contours, pairing, work, quality
  shapeblend render DOC.json -o SHEET.svg|.png       contact sheet of frames
  shapeblend outline INPUT [--digits N]              the path data shapeblend reads from an input
  shapeblend export DOC.json --to ENGINE             the blend (or a sequence) as CSS, SMIL, Lottie,
                                                     an Android (animated) vector drawable or Skia
  shapeblend help COMMAND | COMMAND --help           help on one command
  shapeblend --version

Exit codes: 0 ok, 1 usage error, 2 bad input (the message names the file, the place in it and a
code), 3 internal error. Stack traces only with --debug.`,

  blend: `Usage: shapeblend blend FROM TO [-o OUT.json] [options]
       shapeblend blend --from-d "M0 0H10V10H0Z" TO …
       shapeblend blend A B C … [--loop] [-o SEQ.json] [options]

Finds the least-work correspondence between two outlines and writes the blend document
(format "shapeblend" version 1, schema/blend-v1.schema.json) as JSON.

With more than two inputs, or --loop, writes a sequence (format "shapeblend-sequence"
version 1): one blend document per step A → B, B → C, … and with --loop the last input back to
the first, every input drawn in A's frame, each step with the same options. The player entry
shapeblend/player/sequence plays it; "shapeblend export" exports it. At most 64
steps; --meta and --pair-timeout are for one pair.
  --loop              add a last step from the last input back to the first

${INPUTS}

Output:
  -o, --output FILE   where to write the document; "-" or omitted: stdout. See "Output files"
  --meta FILE         also write a sidecar JSON with each input's viewBox and a box containing
                      every frame (the document format has no place for a viewBox)
  --pretty            indent the JSON
  --pair-timeout S    stop reading and blending after S seconds (both then run in a worker
                      thread; reading stdin counts too): exit code 2, [pair-timeout]
                      [default: no limit]

${OUTPUT_FILES}

Texts (every input FONT:"TEXT"): each letter pair is blended as two glyphs are, then moved to
where its text sets it; a letter without a partner shrinks to its centre (or grows from it).
  --pairing P         which letters blend: "position" (the i-th with the i-th) or "lcs" (a
                      longest common subsequence of equal letters stays paired, the letters
                      between by position) [default: position]
  --align A           where the texts line up: "start", "center" or "end" [default: start]
  -j, --jobs N        solve the distinct letter pairs in N worker threads (1–256), then put the
                      document together: the same document, byte for byte [default: in this
                      thread]; not with --pair-timeout
  e.g. shapeblend blend 'Courier.woff2:"Hello"' 'Tinos.ttf:"World"' --pairing lcs -o hw.json

Frame:
  TO is drawn in FROM's frame: its viewBox is mapped onto FROM's as SVG fits a viewBox
  (uniform scale, centred), so icons of sets with different sizes blend at the size they show.
  --raw-coordinates   blend the coordinates as they are in the files

Blend options (see docs/guide/getting-started.md and docs/design.md §3 for the model):
${blendFlagHelp()}

${COMMON}`,

  batch: `Usage: shapeblend batch MANIFEST.json [--jobs N] [--force]

Runs many blends in parallel worker threads. MANIFEST.json is a JSON array of
  { "from": INPUT, "to": INPUT, "out": "out/a-b.json", "options": { … }, "meta": "out/a-b.meta.json" }
with paths relative to the manifest's folder; INPUT as for "shapeblend blend" (FILE.svg,
FILE.svg#ID, FONT.woff:G, FONT.woff:"TEXT" with its quotes escaped in the JSON string:
"from": "Tinos.ttf:\\"Hello\\""). "options" uses blend()'s names: stretch, bend, kink,
kinkExponent, travel, softKnots, maxRun, band (number or null), path, precision, anchors
([{"from": [x, y], "to": [x, y]}] or ["x1,y1:x2,y2"]), fillRule, guard (false turns the quality
guard off), paint ("fill" or "stroke"), and for two texts blendText's pairing ("position" or
"lcs") and align ("start", "center" or "end"; an entry with an align other than "start" is
rebuilt every run). "meta" is optional; "rawCoordinates": true blends the
files' coordinates as they are (by default TO's viewBox is mapped onto FROM's, as for blend).

Each output is written atomically (a temporary file renamed over it; see "Output files" in
"shapeblend blend --help"). An output is skipped when it is newer than its inputs and was
written by this version with the same options, unless --force. A failing entry is reported
with its file and the reason and does not stop the others. Progress: a bar on a terminal
(stderr), else one line per entry; a summary at the end. Temporary files that a killed
earlier run left beside the outputs (.NAME.PID.XXXXXXXX.tmp, of a process no longer running)
are removed first, with a warning.

Before the first entry runs, every entry's files are checked; an entry that fails a check is
reported with its JSON path ($[3].out) and not run: an "out" or "meta" that is absolute or
resolves (after "..", symbolic links and linked folders) outside the manifest's folder
[output-outside]; one that is an input of any entry or the manifest itself [output-is-input],
or another entry's output; one that is not a regular file, or an input that is not one (a
FIFO, a device) [output-not-regular, input-not-regular].

  -j, --jobs N        worker threads [default: the number of CPUs, at most the entries]
  -f, --force         rebuild every output
  --progress MODE     auto (a bar when stderr is a terminal, else lines), bar or lines
                      [default: auto]
  --pair-timeout S    stop an entry still reading or blending after S seconds: its worker
                      thread is terminated, the entry fails [pair-timeout], the others go on
                      [default: no limit]
  --allow-outside     allow outputs outside the manifest's folder (absolute paths, "../")
${COMMON}

Exit code: 0 if every entry was written or up to date; 2 if any entry failed on its input (or
the manifest is unreadable); 3 if any failed internally.`,

  inspect: `Usage: shapeblend inspect DOC.json [--json] [--frames N]

Describes a blend document ("-" reads it from stdin): every contour pair with its source
contours, depth (outline or hole), open/closed, whether it appears or vanishes, its knot and
control point counts and its work; the total work by term; and a quality check of sampled
frames under the document's fill rule (self-crossings, crossings between contours, overlaps of
outlines under nonzero, smallest area relative to the ends, holes keeping their winding, the
share of the ends' shared ink kept and the line-weight drift).

  --json              machine-readable output
  --frames N          frames sampled by the quality check, t = 1/(N+1) … N/(N+1)
                      [default: 19, i.e. t = 0.05, 0.10, …, 0.95]
${COMMON}`,

  render: `Usage: shapeblend render DOC.json -o SHEET.svg [--frames 5] [--lines]

Draws a contact sheet: frames t = 0, 1/(N−1), …, 1 side by side, each labelled with its t,
and under them the pair's ink (the least share of the ends' shared ink kept, and the largest
line-weight drift, over t = 0.05 … 0.95). DOC.json may be "-" (stdin). The output is SVG, or PNG when OUT ends in .png (rasterised by the
optional dependency @resvg/resvg-js).

  -o, --output FILE   SHEET.svg, SHEET.png, or "-" for SVG on stdout
  --frames N          number of frames, 2–60 [default: 5]
  --lines             add a first panel with both ends outlined and a line joining each pair
                      of corresponding knots (the correspondence)
  --size PX           size of one panel [default: 200]
  --columns C         panels per row [default: all in one row]
  --fill COLOR        fill of the frames [default: #1f2937]
  --background COLOR  sheet background, or "none" [default: white]
  --scale S           PNG pixels per SVG unit [default: 1]
${COMMON}`,

  outline: `Usage: shapeblend outline INPUT [--digits N]
       shapeblend outline --d "M…" [--fill-rule R]

Prints the outline shapeblend reads from INPUT (see "shapeblend blend --help" for INPUT) as
SVG path data made of cubic segments, transforms applied, one contour per subpath — to check
what an SVG file or a glyph gives before blending it.

  --digits N          decimal places [default: full precision]
  --d D               raw path data ("-": stdin) instead of INPUT
  --fill-rule R       fill rule of --d: nonzero or evenodd [default: nonzero]
${COMMON}`,

  export: `Usage: shapeblend export DOC.json --to css|smil|lottie|vectordrawable|avd|skia [--out FILE]
       [--frames N] [--duration MS] …

Writes a blend document or a sequence of them ("-" reads it from stdin) as an animation that
other engines play:
  css      a standalone SVG whose <style> holds @keyframes animating the d property (path())
           and a class rule playing them (Chromium, Firefox); with --out FILE.css, the
           stylesheet alone (its first comment names the elements it animates)
  smil     a standalone SVG with <animate attributeName="d"> (every browser, no script)
  lottie   Lottie JSON: a shape layer with path keyframes (lottie-web and other players)
  vectordrawable  an Android VectorDrawable of the first frame (API 21; 24 for evenodd fills)
  avd      an Android AnimatedVectorDrawable in one file (inline aapt:attr): pathData morphed by
           one linear objectAnimator per keyframe interval; an endless morph of more than two
           keyframes holds one cycle (a <set> cannot repeat): restart it when it ends
  skia     an ES module (TypeScript or JavaScript) of keyframe times and paths, one command
           structure, for React Native Skia's usePathInterpolation; timing is the app's
The easing is sampled into the keyframes and the engine interpolates linearly between them.
By default keyframes go where they are needed, until linear interpolation stays within
--tolerance of the true frames; every keyframe is the player's frame at its time. A stroke
document's width is animated, and a part the player does not draw (a vanished part) is hidden.

  --to ENGINE         css, smil, lottie, vectordrawable, avd or skia (required)
  -o, --out FILE      where to write; "-" or omitted: stdout. See "Output files" in
                      "shapeblend blend --help"; an output never overwrites DOC.json
  --frames N          N keyframes, evenly spaced (2–100000) [default: as many as needed]
  --tolerance PX      deviation the default keyframes allow, in output pixels [default: 0.25]
  --duration MS       one run from the first shape to the second [default: 1000]; for a
                      sequence, every step's (a run is the whole sequence)
  --step-durations L  a sequence's step durations, comma-separated milliseconds, one per step
  --easing E          linear, easeIn, easeOut or easeInOut [default: linear]
  --iterations N      runs in all (a run is one way), or infinite [default: infinite]
  --direction D       alternate (every other run backwards) or normal [default: alternate]
  --color C           paint [default: currentColor; Lottie: #000000, which needs #rgb/#rrggbb;
                      Android: #FF000000, as #RGB, #ARGB, #RRGGBB or #AARRGGBB; Skia: #000000]
  --name NAME         CSS class and @keyframes name, Lottie nm [default: shapeblend]
  --width PX          output width (the height keeps the aspect) [default: the view box's
                      width, one unit a pixel; the view box encloses every keyframe]
  --fps N             Lottie frame rate [default: 60]
${COMMON}`,
};

/** The usage text of a command, or of the program when `command` is undefined. */
export function usageText(command?: string): string {
  return `${TEXTS[command ?? 'main'] ?? TEXTS.main}\n`;
}

/** Prints a usage text to stdout. */
export function printUsage(command?: string): void {
  process.stdout.write(usageText(command));
}

/** Names of the commands. */
export const COMMANDS = ['blend', 'batch', 'inspect', 'render', 'outline', 'export'] as const;
