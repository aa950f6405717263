// `shapeblend render DOC.json -o SHEET.svg|SHEET.png`: a contact sheet of frames.
// Reference: src/cli/render/contact-sheet.ts; @resvg/resvg-js (optional) for PNG.

import { CliError, UsageError } from '../cli-error.js';
import { integerFlag, parseCommandArgs, positiveFlag, stringFlag, type Command, onePositional } from '../command.js';
import { writeOutput } from '../io.js';
import { refuseOverwritingInputs } from '../output-guard.js';
import { readDocument } from '../read-document.js';
import { contactSheet } from '../render/contact-sheet.js';
import { CSS_COLOR } from '../../export/options.js';
import { printUsage } from '../usage.js';

/** The part of @resvg/resvg-js used here (typed locally: it is an optional dependency). */
interface ResvgModule {
  Resvg: new (svg: string, options?: Record<string, unknown>) => { render(): { asPng(): Uint8Array; width: number; height: number } };
}

/** Runs `render`; see `shapeblend render --help`. */
export const runRender: Command = async (argv) => {
  const { values, positionals } = parseCommandArgs('render', argv, {
    output: { type: 'string', short: 'o' },
    frames: { type: 'string' },
    lines: { type: 'boolean' },
    size: { type: 'string' },
    columns: { type: 'string' },
    fill: { type: 'string' },
    background: { type: 'string' },
    scale: { type: 'string' },
  });
  if (values.help) {
    printUsage('render');
    return 0;
  }
  const file = onePositional('render', positionals, 'DOC.json');
  const out = stringFlag(values, 'output');
  if (out === undefined) throw new UsageError('missing -o SHEET.svg (or SHEET.png, or "-" for SVG on stdout)');
  const png = /\.png$/i.test(out);
  const frames = integerFlag('frames', stringFlag(values, 'frames'), 5, 2, 60);
  const size = positiveFlag('size', stringFlag(values, 'size'), 200);
  const columnsFlag = stringFlag(values, 'columns');
  const columns = columnsFlag === undefined ? undefined : integerFlag('columns', columnsFlag, 1, 1, 1000);
  const scale = positiveFlag('scale', stringFlag(values, 'scale'), 1);
  const color = (name: string, fallback: string) => {
    const v = stringFlag(values, name) ?? fallback;
    if (!CSS_COLOR.test(v)) throw new UsageError(`--${name} "${v}": expected a colour like #1f2937, red or rgb(0,0,0)`);
    return v;
  };
  const fill = color('fill', '#1f2937');
  const background = color('background', 'white');
  if (out !== '-') refuseOverwritingInputs([{ name: `-o ${out}`, file: out }], file === '-' ? [] : [{ name: `${file} (DOC.json)`, file }]);

  const { doc, name } = await readDocument(file);
  const svg = contactSheet(doc, { frames, lines: values.lines === true, size, columns, fill, background, title: `${name}: ${frames} frames`, ink: true });
  if (!png) {
    await writeOutput(out, svg);
    return 0;
  }
  const resvg = await loadResvg();
  const image = new resvg.Resvg(svg, { fitTo: { mode: 'zoom', value: scale }, font: { loadSystemFonts: true } }).render();
  await writeOutput(out, image.asPng());
  return 0;
};

async function loadResvg(): Promise<ResvgModule> {
  const name = '@resvg/resvg-js'; // optional dependency: resolved at run time only
  try {
    const mod = (await import(name)) as Partial<ResvgModule> & { default?: Partial<ResvgModule> };
    const Resvg = mod.Resvg ?? mod.default?.Resvg;
    if (!Resvg) throw new Error('no Resvg export');
    return { Resvg };
  } catch (e) {
    throw new CliError(1, 'png-unavailable', `PNG output needs the optional dependency @resvg/resvg-js, which is not installed or has no binary for this platform (${(e as Error).message.split('\n')[0]}); write an .svg sheet instead`, { cause: e });
  }
}
