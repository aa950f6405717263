// warmUp(): one blend of a tiny built-in pair, so that an app's first real blend() does not
// also pay for the engine's first run of the pipeline's code (compiling it, collecting type
// feedback, growing the heap). It computes nothing the app keeps and changes no later result.

import { blend } from './blend.js';

/**
 * The pair warmUp() blends: two square rings, one with a rounded corner, overlapping where one
 * is shifted onto the other. Chosen so that one blend runs what a glyph pair's blend runs (V8
 * precise coverage: about 97 % of the functions a blend of Courier Prime → Tinos "a" runs):
 * the parser's L, H, V, Q and Z and decimal numbers, a hole on each side (nesting, pairing of
 * outlines and of holes), soft knots and the lean knot removal, the least-work search over
 * every start, the encoding, and the whole guard: both screening passes of the analysis, the
 * ink judgement with its line weight (the rings are bands), the common ink (polygon-clipping),
 * and that ink laid still under the blend ('shared ink kept still'), judged over the blend
 * below it. test/blend/warm-up.test.ts checks that the guard still takes that path.
 * `softKnots: 1` (one soft knot per extent of outline rather than per tenth) keeps the search's
 * lattices small: the soft-knot code runs, on few knots.
 * @internal
 */
export const WARM_UP_PAIR = {
  from: 'M10.5 10H70Q90 10 90 30V90H10ZM30 30V70H70V30Z',
  to: 'M30 20H110V100H30ZM50 40V80H90V40Z',
  options: { softKnots: 1 },
} as const;

/**
 * Runs blend() once on a tiny built-in pair (WARM_UP_PAIR), synchronously, and discards the
 * document: the code a first blend() runs cold (parsing, B-spline preparation, the search,
 * the encoding and the quality guard with its ink judgement) has then been compiled and run
 * once, so the app's first real blend() starts from there.
 *
 * Call it where a pause does not show: at the start of a worker that will blend, or on idle
 * (requestIdleCallback) before the first blend is asked for. In a fresh Chromium worker it
 * costs about a third of a cold glyph blend and takes about a third off the first blend after
 * it (bench/cold-start.mjs); most of its own time is the quality guard's ink judgement, whose
 * lattice has the same size for any pair. Each call runs the pair again (a few tens of
 * milliseconds once warm). Only apps that call blend() at run time gain from it: drawing
 * stored documents never runs this code.
 *
 * Deterministic and without effect on results: blend() keeps no state from call to call that
 * a document depends on (its caches are per call, its scratch buffers are overwritten before
 * they are read), so every later blend() returns byte-identical JSON with or without it.
 *
 * Returns nothing: time it with performance.now() around the call if needed.
 */
export function warmUp(): void {
  blend(WARM_UP_PAIR.from, WARM_UP_PAIR.to, WARM_UP_PAIR.options);
}
