// `shapeblend blend FROM TO [-o OUT.json]`: one blend document from two inputs.
// Reference: docs/design.md §10.4; src/blend/blend.ts.

import { blendFlagOptions, blendOptionsFromFlags } from '../blend-flags.js';
import { blendMeta } from '../blend-inputs.js';
import { UsageError } from '../cli-error.js';
import { parseCommandArgs, secondsFlag, stringFlag, type Command } from '../command.js';
import { parseInputSpec } from '../input/load-input.js';
import type { InputArg } from '../input-args.js';
import { writeOutput, writeOutputFile } from '../io.js';
import { refuseOverwritingInputs, type NamedFile } from '../output-guard.js';
import { timedBlend } from '../timed-blend.js';
import { printUsage } from '../usage.js';
import { intrinsicNotice } from '../intrinsic-notice.js';

/** Runs `blend`; see `shapeblend blend --help`. */
export const runBlend: Command = async (argv, ctx) => {
  const { values, positionals } = parseCommandArgs('blend', argv, {
    output: { type: 'string', short: 'o' },
    'from-d': { type: 'string' },
    'to-d': { type: 'string' },
    meta: { type: 'string' },
    pretty: { type: 'boolean' },
    'raw-coordinates': { type: 'boolean' },
    'pair-timeout': { type: 'string' },
    ...blendFlagOptions(),
  });
  if (values.help) {
    printUsage('blend');
    return 0;
  }
  const options = blendOptionsFromFlags(values);
  const timeout = secondsFlag('pair-timeout', stringFlag(values, 'pair-timeout'));
  const rest = [...positionals];
  const take = (flag: 'from-d' | 'to-d', name: string): InputArg => {
    const d = stringFlag(values, flag);
    if (d !== undefined) return { d, flag: `--${flag}` };
    const arg = rest.shift();
    if (arg === undefined) throw new UsageError(`missing ${name} (usage: shapeblend blend FROM TO [-o OUT.json]; see --help)`);
    return { arg };
  };
  const args = [take('from-d', 'FROM'), take('to-d', 'TO')];
  if (rest.length > 0) throw new UsageError(`unexpected argument "${rest[0]}" (blend takes FROM and TO; see "shapeblend blend --help")`);
  const out = stringFlag(values, 'output');
  const metaFile = stringFlag(values, 'meta');

  // Before any work: no output may be an input, or the other output.
  const inputs: NamedFile[] = [];
  args.forEach((a, i) => {
    if (!('arg' in a) || a.arg === '-') return;
    const spec = parseInputSpec(a.arg);
    if (spec.kind === 'svg' || spec.kind === 'glyph') inputs.push({ name: `${a.arg} (${i === 0 ? 'FROM' : 'TO'})`, file: spec.file });
  });
  const outputs: NamedFile[] = [];
  if (out !== undefined && out !== '-') outputs.push({ name: `-o ${out}`, file: out });
  if (metaFile !== undefined) outputs.push({ name: `--meta ${metaFile}`, file: metaFile });
  refuseOverwritingInputs(outputs, inputs);

  // --pair-timeout bounds the reading too: the inputs are loaded where they are blended.
  const { doc, from, to } = await timedBlend(args, options.fillRule ?? 'nonzero', options, values['raw-coordinates'] === true, timeout, ctx.warn);
  await writeOutput(out, `${JSON.stringify(doc, null, values.pretty ? 2 : undefined)}\n`);
  const notice = intrinsicNotice(doc);
  if (notice) ctx.warn(`${out === undefined || out === '-' ? 'the document' : out}: ${notice}`);
  if (metaFile !== undefined) {
    const meta = blendMeta(from, to, doc, out === undefined || out === '-' ? null : out);
    await writeOutputFile(metaFile, `${JSON.stringify(meta, null, 2)}\n`);
  }
  return 0;
};
