// The import rules of src/ as a pure function of a file's path and text, so that the rule itself
// can be tested on imports that do not exist (docs/design.md §10).
import { relative, resolve, dirname } from 'node:path';

/**
 * The core's layers, lowest first. A module may import its own layer's area and any area of a
 * lower layer, never a higher one; areas that share a layer (the leaves) import nothing of each
 * other. Type-only imports obey the same order.
 */
export const CORE_LAYERS: readonly (readonly string[])[] = [
  ['geom', 'format', 'motion', 'types'], // leaves: numeric helpers, the document, the vertex paths
  ['shape'],
  ['svg'],
  ['bspline'],
  ['work'],
  ['prepare'],
  ['correspond'],
  ['frame'],
  ['analyze'],
  ['overlap'], // overlapping contours united (paper.js), above the analysis that finds them
  ['pair'],
  ['blend'],
  ['index', 'kernel'], // the package's core entry points
];

const RANK = new Map(CORE_LAYERS.flatMap((areas, rank) => areas.map((a) => [a, rank] as const)));

/** The runtime and its wrappers: which areas (and packages) each may import. */
const RUNTIME: Readonly<Record<string, readonly string[]>> = {
  // Dependency-free: only itself, the document format and the shared vertex paths.
  player: ['player', 'format', 'motion'],
  react: ['react', 'player', 'format', 'pkg:react', 'pkg:react/jsx-runtime'],
  vue: ['vue', 'player', 'format', 'pkg:vue'],
  // The custom element: the player only (and the browser's own APIs).
  element: ['element', 'player'],
  // Export to other engines: sampled by the player, so usable wherever it is.
  export: ['export', 'player', 'format', 'motion'],
};

/** Packages the core must never import (framework runtimes; font parsing is the CLI's). */
const CORE_FORBIDDEN_PACKAGES = /^pkg:(react|vue|opentype\.js)(\/|$)/;

export interface Import { readonly spec: string; readonly typeOnly: boolean }

/** The static and dynamic imports (and re-exports) of a module's text. */
export function importsOf(text: string): Import[] {
  const out: Import[] = [];
  const re = /^\s*(import|export)\s+(type\s+)?(?:[^'";]*?\s+from\s+)?['"]([^'"]+)['"]/gm;
  for (const m of text.matchAll(re)) out.push({ spec: m[3], typeOnly: Boolean(m[2]) });
  for (const m of text.matchAll(/import\(\s*['"]([^'"]+)['"]\s*\)/g)) out.push({ spec: m[1], typeOnly: false });
  return out;
}

/** Top-level area of a path inside src/ ('player', 'svg', 'index', …). */
export function areaOf(src: string, absPath: string): string {
  return relative(src, absPath).split('/')[0].replace(/\.(d\.)?(ts|tsx|js)$/, '');
}

/**
 * Every import of `file` (absolute, inside `src`) that breaks the layering, as messages
 * ("bspline/x.ts imports ../blend/y.js: bspline (layer 3) may not import blend (layer 10)").
 */
export function layeringViolations(src: string, file: string, text: string): string[] {
  const from = areaOf(src, file);
  const name = relative(src, file);
  const out: string[] = [];
  for (const imp of importsOf(text)) {
    const target = imp.spec.startsWith('.') ? areaOf(src, resolve(dirname(file), imp.spec)) : `pkg:${imp.spec}`;
    const why = violation(from, target);
    if (why) out.push(`${name} imports ${imp.spec}: ${why}`);
  }
  return out;
}

function violation(from: string, target: string): string | null {
  if (from === target) return null;
  const allowed = RUNTIME[from];
  if (allowed) return allowed.includes(target) ? null : `${from} may import only ${allowed.join(', ')}`;
  if (from === 'cli') return null; // the command line sits on top of everything
  // The build plugin runs in Node on top of the CLI's loaders; it never imports a runtime wrapper
  // or a bundler (its types are structural, so it works under Vite, Rollup and Rolldown alike).
  if (from === 'vite') {
    return ['player', 'react', 'vue', 'element', 'export'].includes(target) || /^pkg:(vite|rollup|rolldown|react|vue)(\/|$)/.test(target) ? `vite may not import ${target}` : null;
  }
  // Text from fonts sits on the core and on the CLI's font readers (src/cli/input: the sfnt reader,
  // the WOFF decoders, overlap removal); it draws nothing, so it imports no runtime wrapper.
  if (from === 'text') {
    return ['player', 'react', 'vue', 'element', 'export', 'vite'].includes(target) || /^pkg:(react|vue)(\/|$)/.test(target) ? `text may not import ${target}` : null;
  }
  const rank = RANK.get(from);
  if (rank === undefined) return `${from} is not a known area of src/ (add it to CORE_LAYERS)`;
  if (target.startsWith('pkg:')) return CORE_FORBIDDEN_PACKAGES.test(target) ? `the core may not import ${target.slice(4)}` : null;
  const targetRank = RANK.get(target);
  if (targetRank === undefined) return `the core may not import ${target} (runtime, components or command line)`;
  if (targetRank < rank) return null;
  return targetRank === rank
    ? `${from} and ${target} share layer ${rank} and may not import each other`
    : `${from} (layer ${rank}) may not import ${target} (layer ${targetRank})`;
}

