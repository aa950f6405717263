// paper.js reads its environment from the global `self` when it loads. In Node there is none, and
// then paper.js requires jsdom (when a project has it installed, as most test set-ups do) to make a
// browser window it does not need for path booleans: about a second of start-up for every CLI run
// and every import of the kernel. Importing this module first gives paper.js, in Node only, the
// plain environment it makes for itself when jsdom is missing; `paper-environment-end.ts`, imported
// right after paper.js, takes the global away again. Browsers and workers have `self`: nothing
// changes there. (A bundler that drops side-effect-only imports, as "sideEffects" lets it, drops
// this one too: harmless, since bundles for browsers have `self`.)
// Reference: paper.js 0.12.20, dist/node/self.js (the fallback environment without jsdom).

const g = globalThis as { self?: unknown; process?: { platform?: string; version?: string } };

/** Whether this module set `globalThis.self` (and paper-environment-end.ts must remove it). */
export const SET_SELF = typeof g.self === 'undefined';
if (SET_SELF) {
  g.self = { navigator: { userAgent: `Node.js (${g.process?.platform ?? 'unknown'}; U; rv:${g.process?.version ?? ''})` } };
}
