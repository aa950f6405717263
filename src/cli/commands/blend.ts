// `shapeblend blend FROM TO [-o OUT.json]`: one blend document from two inputs; with more inputs
// or --loop, a sequence FROM → TO → … (→ FROM) of blend documents (blendSequence's format).
// Texts (FONT:"TEXT") blend letter by letter; with --jobs N their letter pairs are solved in N
// worker threads first (src/cli/letter-pool.ts).
// Reference: docs/design.md §10.4; src/blend/blend.ts; src/text/blend-text.ts.

import type { BlendOptions } from '../../blend/blend-options.js';
import { blendFlagOptions, blendOptionsFromFlags } from '../blend-flags.js';
import { blendInputSequence, blendMeta, blendTextInputs, blendTextInputSequence, sequenceNames, textBlendError, textLetterJobs, type TextChoices } from '../blend-inputs.js';
import type { LoadedInput } from '../input/load-input.js';
import { loadInputArgs } from '../input-args.js';
import { MAX_SEQUENCE_STEPS } from '../../format/decode-sequence.js';
import { UsageError } from '../cli-error.js';
import { integerFlag, parseCommandArgs, secondsFlag, stringFlag, type Command } from '../command.js';
import { parseInputSpec } from '../input/load-input.js';
import type { InputArg } from '../input-args.js';
import { writeOutput, writeOutputFile } from '../io.js';
import { refuseOverwritingInputs, type NamedFile } from '../output-guard.js';
import { timedBlend } from '../timed-blend.js';
import { printUsage } from '../usage.js';
import { intrinsicNotice } from '../intrinsic-notice.js';
import { solveLetters } from '../letter-pool.js';
import { textChoice } from '../text-flags.js';

/** Most worker threads of --jobs (as batch's). */
const MAX_JOBS = 256;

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
    pairing: { type: 'string' },
    align: { type: 'string' },
    jobs: { type: 'string', short: 'j' },
    ...blendFlagOptions(),
  });
  if (values.help) {
    printUsage('blend');
    return 0;
  }
  const options = blendOptionsFromFlags(values);
  const timeout = secondsFlag('pair-timeout', stringFlag(values, 'pair-timeout'));
  const text: TextChoices = {};
  for (const key of ['pairing', 'align'] as const) {
    const v = stringFlag(values, key);
    if (v !== undefined) Object.assign(text, { [key]: textChoice(key, v, (msg) => new UsageError(`--${key} "${v}": ${msg}`)) });
  }
  const jobsValue = stringFlag(values, 'jobs');
  const jobs = jobsValue === undefined ? undefined : integerFlag('jobs', jobsValue, 1, 1, MAX_JOBS);
  if (jobs !== undefined && timeout !== undefined) throw new UsageError('--jobs and --pair-timeout: a time limit bounds one pair blended in one worker thread; give one of them');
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
  // --pairing, --align and --jobs are about letters: every input must be a text. Text is filled
  // and its letters pair by themselves: said before any font is read (and before --jobs solves
  // letter pairs that blendText would then refuse).
  const given: InputArg[] = [...args, ...rest.map((arg) => ({ arg }))];
  const notText = given.find((a) => !('arg' in a) || a.arg === '-' || parseInputSpec(a.arg).kind !== 'text');
  const textFlags = [...Object.keys(text).map((k) => `--${k}`), ...(jobs !== undefined ? ['--jobs'] : [])];
  if (textFlags.length > 0 && notText) {
    const name = 'arg' in notText ? (notText.arg === '-' ? '- (stdin)' : notText.arg) : notText.flag;
    throw new UsageError(`${textFlags.join(', ')} ${textFlags.length === 1 ? 'is' : 'are'} for texts blended letter by letter, and ${name} is not a text: write a text as FONT:"TEXT", e.g. 'Tinos.ttf:"Hello"'`);
  }
  if (!notText && options.paint === 'stroke') throw new UsageError('--paint stroke: text is filled; "stroke" blends centre lines');
  if (!notText && options.anchors !== undefined && options.anchors.length > 0) {
    throw new UsageError('--anchor pins points of one shape pair: it is not for texts (blend two letters as FONT:G inputs to anchor them)');
  }
  // More inputs, or --loop: a sequence, FROM → TO → … (→ FROM).
  const loop = values.loop === true;
  if (rest.length > 0 || loop) {
    if (metaFile !== undefined) throw new UsageError('--meta records one pair; a sequence (more than two inputs, or --loop) has no sidecar yet');
    if (timeout !== undefined) throw new UsageError('--pair-timeout bounds one pair; it is not available for a sequence (more than two inputs, or --loop) yet');
    const all = given;
    const steps = loop ? all.length : all.length - 1;
    if (steps > MAX_SEQUENCE_STEPS) throw new UsageError(`${all.length} inputs make ${steps} steps, more than a sequence may hold (${MAX_SEQUENCE_STEPS})`);
    const named: NamedFile[] = [];
    all.forEach((a, i) => {
      if (!('arg' in a) || a.arg === '-') return;
      const spec = parseInputSpec(a.arg);
      if (spec.kind === 'svg' || spec.kind === 'glyph' || spec.kind === 'text') named.push({ name: `${a.arg} (input ${i + 1})`, file: spec.file });
    });
    if (out !== undefined && out !== '-') refuseOverwritingInputs([{ name: `-o ${out}`, file: out }], named);
    const inputs = await loadInputArgs(all, options.fillRule ?? 'nonzero');
    for (const x of inputs) for (const w of x.warnings) ctx.warn(w);
    const seq = jobs !== undefined
      ? blendTextInputSequence(inputs, options, loop, text, await solvedInWorkers(inputs, options, loop, text, jobs, sequenceNames(inputs)))
      : blendInputSequence(inputs, options, loop, values['raw-coordinates'] === true, text);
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
    if (spec.kind === 'svg' || spec.kind === 'glyph' || spec.kind === 'text') inputs.push({ name: `${a.arg} (${i === 0 ? 'FROM' : 'TO'})`, file: spec.file });
  });
  const outputs: NamedFile[] = [];
  if (out !== undefined && out !== '-') outputs.push({ name: `-o ${out}`, file: out });
  if (metaFile !== undefined) outputs.push({ name: `--meta ${metaFile}`, file: metaFile });
  refuseOverwritingInputs(outputs, inputs);

  // --pair-timeout bounds the reading too: the inputs are loaded where they are blended.
  const { doc, from, to } = jobs !== undefined
    ? await textsInWorkers(args, options, text, jobs, ctx.warn)
    : await timedBlend(args, options.fillRule ?? 'nonzero', options, values['raw-coordinates'] === true, timeout, ctx.warn, text);
  await writeOutput(out, `${JSON.stringify(doc, null, values.pretty ? 2 : undefined)}\n`);
  const notice = intrinsicNotice(doc);
  if (notice) ctx.warn(`${out === undefined || out === '-' ? 'the document' : out}: ${notice}`);
  if (metaFile !== undefined) {
    const meta = blendMeta(from, to, doc, out === undefined || out === '-' ? null : out);
    await writeOutputFile(metaFile, `${JSON.stringify(meta, null, 2)}\n`);
  }
  return 0;
};

/**
 * Two texts read here, their distinct letter pairs solved in `jobs` worker threads, the
 * document put together here: the document of one thread, byte for byte.
 */
async function textsInWorkers(args: readonly InputArg[], options: BlendOptions, text: TextChoices, jobs: number, warn: (message: string) => void) {
  const [from, to] = await loadInputArgs(args, 'nonzero');
  for (const w of [...from.warnings, ...to.warnings]) warn(w);
  const solved = await solvedInWorkers([from, to], options, false, text, jobs, [from.label, to.label]);
  return { doc: blendTextInputs(from, to, options, text, solved), from, to };
}

/** The texts' distinct letter pairs solved in `jobs` worker threads; a failure named as the blend in this thread names it. */
async function solvedInWorkers(inputs: readonly LoadedInput[], options: BlendOptions, loop: boolean, text: TextChoices, jobs: number, names: [string, string]) {
  const letters = textLetterJobs(inputs, options, loop, text);
  try {
    return await solveLetters(letters, options, jobs);
  } catch (e) {
    throw textBlendError(e, ...names);
  }
}
