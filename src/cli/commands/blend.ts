// `shapeblend blend FROM TO [-o OUT.json]`: one blend document from two inputs; with more inputs
// or --loop, a sequence FROM → TO → … (→ FROM) of blend documents (blendSequence's format).
// Reference: docs/design.md §10.4; src/blend/blend.ts.

import { blendFlagOptions, blendOptionsFromFlags } from '../blend-flags.js';
import { blendInputSequence, blendMeta } from '../blend-inputs.js';
import { loadInputArgs } from '../input-args.js';
import { MAX_SEQUENCE_STEPS } from '../../format/decode-sequence.js';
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
    loop: { type: 'boolean' },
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
  const out = stringFlag(values, 'output');
  const metaFile = stringFlag(values, 'meta');
  // More inputs, or --loop: a sequence, FROM → TO → … (→ FROM).
  const loop = values.loop === true;
  if (rest.length > 0 || loop) {
    if (metaFile !== undefined) throw new UsageError('--meta records one pair; a sequence (more than two inputs, or --loop) has no sidecar yet');
    if (timeout !== undefined) throw new UsageError('--pair-timeout bounds one pair; it is not available for a sequence (more than two inputs, or --loop) yet');
    const all: InputArg[] = [...args, ...rest.map((arg) => ({ arg }))];
    const steps = loop ? all.length : all.length - 1;
    if (steps > MAX_SEQUENCE_STEPS) throw new UsageError(`${all.length} inputs make ${steps} steps, more than a sequence may hold (${MAX_SEQUENCE_STEPS})`);
    const named: NamedFile[] = [];
    all.forEach((a, i) => {
      if (!('arg' in a) || a.arg === '-') return;
      const spec = parseInputSpec(a.arg);
      if (spec.kind === 'svg' || spec.kind === 'glyph') named.push({ name: `${a.arg} (input ${i + 1})`, file: spec.file });
    });
    if (out !== undefined && out !== '-') refuseOverwritingInputs([{ name: `-o ${out}`, file: out }], named);
    const inputs = await loadInputArgs(all, options.fillRule ?? 'nonzero');
    for (const x of inputs) for (const w of x.warnings) ctx.warn(w);
    const seq = blendInputSequence(inputs, options, loop, values['raw-coordinates'] === true);
    await writeOutput(out, `${JSON.stringify(seq, null, values.pretty ? 2 : undefined)}\n`);
    seq.steps.forEach((d, i) => {
      const notice = intrinsicNotice(d);
      if (notice) ctx.warn(`${out === undefined || out === '-' ? 'the sequence' : out}, step ${i}: ${notice}`);
    });
    return 0;
  }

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
