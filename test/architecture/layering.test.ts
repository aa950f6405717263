// Imports flow one way (architecture.md §11.2): the player is dependency-free and never pulls
// in the precomputation core; the framework components import only the player; the core never
// imports the runtime, the components or the CLI.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve, dirname } from 'node:path';
import { describe, expect, test } from 'vitest';

const src = resolve(import.meta.dirname, '../../src');

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? files(p) : /\.(ts|tsx)$/.test(f) ? [p] : [];
  });
}

interface Import { spec: string; typeOnly: boolean }
function importsOf(file: string): Import[] {
  const text = readFileSync(file, 'utf8');
  const out: Import[] = [];
  const re = /^\s*(import|export)\s+(type\s+)?(?:[^'";]*?\s+from\s+)?['"]([^'"]+)['"]/gm;
  for (const m of text.matchAll(re)) out.push({ spec: m[3], typeOnly: Boolean(m[2]) });
  for (const m of text.matchAll(/import\(\s*['"]([^'"]+)['"]\s*\)/g)) out.push({ spec: m[1], typeOnly: false });
  return out;
}

/** Top-level area of a file or import target inside src/ ('player', 'svg', …). */
function area(absPath: string): string {
  return relative(src, absPath).split('/')[0].replace(/\.tsx?$/, '');
}

const CORE = new Set(['geom', 'svg', 'shape', 'bspline', 'work', 'correspond', 'blend', 'format', 'analyze', 'index', 'types']);

describe('import layering', () => {
  const all = files(src);
  test('there are source files to check', () => {
    expect(all.length).toBeGreaterThan(5);
  });
  for (const file of all) {
    const from = area(file);
    test(`${relative(src, file)} respects the layering`, () => {
      for (const imp of importsOf(file)) {
        const isRelative = imp.spec.startsWith('.');
        const target = isRelative ? area(resolve(dirname(file), imp.spec)) : `pkg:${imp.spec}`;
        if (from === 'player') {
          // Only the player itself and the (dependency-free) document format.
          const ok = target === 'player' || target === 'format';
          expect(ok, `player imports ${imp.spec}`).toBe(true);
        } else if (from === 'format') {
          // The format is dependency-free at run time, so the player may use its decoder.
          expect(target === 'format' || imp.typeOnly, `format imports ${imp.spec} at run time`).toBe(true);
        } else if (from === 'react') {
          expect(['react', 'player', 'pkg:react', 'pkg:react/jsx-runtime', 'format'].includes(target), `react imports ${imp.spec}`).toBe(true);
        } else if (from === 'vue') {
          expect(['vue', 'player', 'pkg:vue', 'format'].includes(target), `vue imports ${imp.spec}`).toBe(true);
        } else if (CORE.has(from)) {
          // The one exception: the player's dependency-free intrinsic path, shared so that the
          // core's analysis evaluates frames exactly as the player draws them.
          const sharedIntrinsic = target === 'player' && /player\/intrinsic\.js$/.test(imp.spec);
          expect(['player', 'react', 'vue', 'cli'].includes(target) && !sharedIntrinsic, `core module imports ${imp.spec}`).toBe(false);
          expect(target.startsWith('pkg:react') || target.startsWith('pkg:vue') || target === 'pkg:opentype.js', `core imports ${imp.spec}`).toBe(false);
        }
      }
    });
  }
});
