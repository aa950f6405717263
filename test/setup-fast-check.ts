// Property tests run with a fixed seed in `npm test`, so a run is reproducible and CI never
// fails on a draw it cannot repeat; set FC_SEED to explore other draws (a failure prints its seed).
import fc from 'fast-check';

fc.configureGlobal({ seed: Number(process.env.FC_SEED ?? 20261213) });
