// `shapeblend outline INPUT`: the cubic path data shapeblend reads from an input, to check it.
// Reference: src/svg/serialize.ts (contoursToPathData).

import { contoursToPathData } from '../../svg/serialize.js';
import { UsageError } from '../cli-error.js';
import { integerFlag, parseCommandArgs, stringFlag, type Command } from '../command.js';
import { type InputArg, loadInputArgs } from '../input-args.js';
import { writeStdout } from '../io.js';
import { printUsage } from '../usage.js';

/** Runs `outline`; see `shapeblend outline --help`. */
export const runOutline: Command = async (argv, ctx) => {
  const { values, positionals } = parseCommandArgs('outline', argv, {
    d: { type: 'string' },
    digits: { type: 'string' },
    'fill-rule': { type: 'string' },
  });
  if (values.help) {
    printUsage('outline');
    return 0;
  }
  const digitsFlag = stringFlag(values, 'digits');
  const digits = digitsFlag === undefined ? undefined : integerFlag('digits', digitsFlag, 0, 0, 20);
  const fr = stringFlag(values, 'fill-rule') ?? 'nonzero';
  const d = stringFlag(values, 'd');
  if (fr !== 'nonzero' && fr !== 'evenodd') throw new UsageError(`--fill-rule "${fr}": expected "nonzero" or "evenodd"`);
  let arg: InputArg;
  if (d !== undefined) {
    if (positionals.length > 0) throw new UsageError(`unexpected argument "${positionals[0]}" (outline takes INPUT or --d)`);
    arg = { d, flag: '--d' };
  } else {
    if (positionals.length !== 1) throw new UsageError(positionals.length === 0 ? 'missing INPUT (see "shapeblend outline --help")' : `unexpected argument "${positionals[1]}" (outline takes one INPUT)`);
    arg = { arg: positionals[0] };
  }
  const [input] = await loadInputArgs([arg], fr);
  for (const w of input.warnings) ctx.warn(w);
  await writeStdout(`${contoursToPathData(input.shape.contours, digits)}\n`);
  return 0;
};
