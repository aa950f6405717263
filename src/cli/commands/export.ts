// `shapeblend export DOC.json --to css|smil|lottie|vectordrawable|avd|skia`: a blend document
// (or a sequence) as an animation other engines play (CSS keyframes of `d`, SMIL in a standalone
// SVG, Lottie JSON, an Android VectorDrawable or AnimatedVectorDrawable, a React Native Skia
// module of keyframe paths).
// Reference: src/export (toCssKeyframes, toSmil, toLottie).

import { ExportError } from '../../export/export-error.js';
import { toAnimatedVectorDrawable, toCssKeyframes, toLottie, toSkia, toSmil, toVectorDrawable, type ExportOptions, type Sampling } from '../../export/index.js';
import { CSS_COLOR, type EasingName } from '../../export/options.js';
import { easings } from '../../player/easing.js';
import { InputError, locateError, UsageError } from '../cli-error.js';
import { integerFlag, onePositional, parseCommandArgs, positiveFlag, stringFlag, type Command } from '../command.js';
import { writeOutput } from '../io.js';
import { refuseOverwritingInputs } from '../output-guard.js';
import { readDocumentOrSequence } from '../read-document.js';
import { printUsage } from '../usage.js';

/** Each engine as --to names it: the text it writes and the sampling behind it. */
const EXPORTS = {
  // An output named *.css gets the stylesheet alone; anything else the standalone SVG.
  css: (doc: ExportInput, o: ExportOptions, out: string | undefined) => { const r = toCssKeyframes(doc, o); return { ...r, text: out !== undefined && /\.css$/i.test(out) ? r.css : r.svg }; },
  smil: (doc: ExportInput, o: ExportOptions) => { const r = toSmil(doc, o); return { ...r, text: r.svg }; },
  lottie: (doc: ExportInput, o: ExportOptions) => { const r = toLottie(doc, o); return { ...r, text: r.json }; },
  vectordrawable: (doc: ExportInput, o: ExportOptions) => { const r = toVectorDrawable(doc, o); return { ...r, text: r.xml }; },
  avd: (doc: ExportInput, o: ExportOptions) => { const r = toAnimatedVectorDrawable(doc, o); return { ...r, text: r.xml }; },
  skia: (doc: ExportInput, o: ExportOptions) => { const r = toSkia(doc, o); return { ...r, text: r.module }; },
};
type Target = keyof typeof EXPORTS;
type ExportInput = Parameters<typeof toSmil>[0];

/** The engines, as --to names them. */
const TARGETS = Object.keys(EXPORTS) as Target[];
/** The player's easing names (what --easing takes). */
const EASINGS = Object.keys(easings) as EasingName[];

/** The flag each export option comes from (for the messages of options the library refuses). */
const FLAG_OF: Record<string, string> = {
  'options.duration': '--duration', 'options.frames': '--frames', 'options.tolerance': '--tolerance', 'options.easing': '--easing',
  'options.iterations': '--iterations', 'options.steps': '--step-durations', 'options.color': '--color', 'options.name': '--name', 'options.width': '--width', 'options.frameRate': '--fps',
};

/** Runs `export`; see `shapeblend export --help`. */
export const runExport: Command = async (argv, ctx) => {
  const { values, positionals } = parseCommandArgs('export', argv, {
    to: { type: 'string' },
    out: { type: 'string', short: 'o' },
    output: { type: 'string' },
    frames: { type: 'string' },
    duration: { type: 'string' },
    tolerance: { type: 'string' },
    easing: { type: 'string' },
    iterations: { type: 'string' },
    direction: { type: 'string' },
    color: { type: 'string' },
    name: { type: 'string' },
    width: { type: 'string' },
    fps: { type: 'string' },
    'step-durations': { type: 'string' },
  });
  if (values.help) {
    printUsage('export');
    return 0;
  }
  const file = onePositional('export', positionals, 'DOC.json');
  const to = stringFlag(values, 'to');
  if (to === undefined) throw new UsageError(`missing --to ${TARGETS.join('|')} (see "shapeblend export --help")`);
  if (!(TARGETS as readonly string[]).includes(to)) throw new UsageError(`--to "${to}": expected ${TARGETS.join(', ')}`);
  const outFlag = stringFlag(values, 'out'), outputFlag = stringFlag(values, 'output');
  if (outFlag !== undefined && outputFlag !== undefined) throw new UsageError('give the output once: --out FILE (or -o, --output)');
  const out = outFlag ?? outputFlag;

  const o: ExportOptions = {};
  const frames = stringFlag(values, 'frames');
  if (frames !== undefined) o.frames = integerFlag('frames', frames, 0, 2, 100000);
  const duration = stringFlag(values, 'duration');
  if (duration !== undefined) o.duration = positiveFlag('duration', duration, 1000);
  const tolerance = stringFlag(values, 'tolerance');
  if (tolerance !== undefined) o.tolerance = positiveFlag('tolerance', tolerance, 0.25);
  const width = stringFlag(values, 'width');
  if (width !== undefined) o.width = positiveFlag('width', width, 1);
  const fps = stringFlag(values, 'fps');
  if (fps !== undefined) {
    if (to !== 'lottie') throw new UsageError(`--fps is for --to lottie (${to === 'skia' ? 'Reanimated draws at the display\'s rate' : to === 'css' || to === 'smil' ? 'CSS and SMIL have no frame rate' : 'Android animators have no frame rate'})`);
    o.frameRate = positiveFlag('fps', fps, 60);
  }
  const easing = stringFlag(values, 'easing');
  if (easing !== undefined) {
    if (!(EASINGS as string[]).includes(easing)) throw new UsageError(`--easing "${easing}": expected ${EASINGS.join(', ')}`);
    o.easing = easing as EasingName;
  }
  const iterations = stringFlag(values, 'iterations');
  if (iterations !== undefined) o.iterations = iterations === 'infinite' ? 'infinite' : positiveFlag('iterations', iterations, 1);
  const direction = stringFlag(values, 'direction');
  if (direction !== undefined) {
    if (direction !== 'alternate' && direction !== 'normal') throw new UsageError(`--direction "${direction}": expected alternate or normal`);
    o.alternate = direction === 'alternate';
  }
  const color = stringFlag(values, 'color');
  if (color !== undefined) {
    const android = to === 'vectordrawable' || to === 'avd';
    const ok = to === 'lottie' ? /^#(?:[0-9a-fA-F]{3}|[0-9a-fA-F]{6})$/.test(color)
      : android ? /^#(?:[0-9a-fA-F]{3,4}|[0-9a-fA-F]{6}|[0-9a-fA-F]{8})$/.test(color) : CSS_COLOR.test(color);
    const expected = to === 'lottie' ? 'a colour as #rgb or #rrggbb (Lottie)' : android ? 'an Android colour: #RGB, #ARGB, #RRGGBB or #AARRGGBB' : 'a colour like #1f2937, red or rgb(31,41,55)';
    if (!ok) throw new UsageError(`--color "${color}": expected ${expected}`);
    o.color = color;
  }
  const stepDurations = stringFlag(values, 'step-durations');
  if (stepDurations !== undefined) o.steps = stepDurations.split(',').map((x, i) => ({ duration: positiveFlag(`step-durations (entry ${i + 1})`, x.trim(), 1000) }));
  const name = stringFlag(values, 'name');
  if (name !== undefined) o.name = name;
  if (out !== undefined && out !== '-') refuseOverwritingInputs([{ name: `--out ${out}`, file: out }], file === '-' ? [] : [{ name: `${file} (DOC.json)`, file }]);

  const { doc, name: shown } = await readDocumentOrSequence(file);
  let made: { text: string; sampling: Sampling };
  try {
    made = EXPORTS[to as Target](doc, o, out);
    if (to === 'avd') {
      const r = made as ReturnType<typeof EXPORTS.avd>;
      if (r.restartOnEnd) ctx.warn(`${out ?? 'the drawable'}: an endless morph of ${r.sampling.keyframes.length} keyframes cannot repeat itself in a vector drawable (a <set> has no repeat count): the file holds one cycle of ${r.totalMs} ms; restart it when it ends (Animatable2.registerAnimationCallback)`);
    }
  } catch (e) {
    if (e instanceof ExportError && e.code === 'bad-option') throw new UsageError(`${FLAG_OF[e.path] ?? e.path}: ${e.message.slice(e.path.length + 2)}`, { cause: e });
    if (e instanceof ExportError) throw new InputError(`export-${e.code}`, `${shown}: ${e.message}`, { cause: e });
    throw locateError(e, shown);
  }
  const { text } = made;
  const deviation = made.sampling.maxDeviationPx;
  const tol = o.tolerance ?? 0.25;
  if (o.frames !== undefined && deviation > tol) {
    ctx.warn(`--frames ${o.frames}: between keyframes the ${to} animation strays up to ${Number(deviation.toPrecision(3))} px from the true frames (more than --tolerance ${tol}); leave out --frames to place as many as needed`);
  }
  await writeOutput(out, text);
  return 0;
};
