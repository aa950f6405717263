// Imports flow one way (docs/design.md §10): the core's layers from the leaves up to blend();
// the player is dependency-free and never pulls in the core; the components import only the
// player; nothing in the core imports the runtime, the components or the command line.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, test } from 'vitest';
import { CORE_LAYERS, layeringViolations } from './layering.js';

const src = resolve(import.meta.dirname, '../../src');

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? files(p) : /\.(ts|tsx)$/.test(f) ? [p] : [];
  });
}

describe('import layering of src/', () => {
  const all = files(src);
  test('there are source files to check, and every area of src/ is in a layer or the runtime', () => {
    expect(all.length).toBeGreaterThan(5);
    const areas = new Set(all.map((f) => relative(src, f).split('/')[0].replace(/\.tsx?$/, '')));
    const known = new Set([...CORE_LAYERS.flat(), 'player', 'react', 'vue', 'cli', 'element', 'export', 'vite', 'text']);
    expect([...areas].filter((a) => !known.has(a))).toEqual([]);
  });
  for (const file of all) {
    test(`${relative(src, file)} respects the layering`, () => {
      expect(layeringViolations(src, file, readFileSync(file, 'utf8'))).toEqual([]);
    });
  }
});

// The test of the test: the rule must reject a deliberately added backward import of any layer.
describe('the layering rule itself', () => {
  const at = (area: string) => join(src, area, 'probe.ts');
  const layers = CORE_LAYERS.slice(0, -1); // the entry points import; nothing imports them
  const lowestOf = (rank: number) => CORE_LAYERS[rank][0];

  test('every core layer rejects an import of every higher layer, value or type-only', () => {
    for (let lo = 0; lo < CORE_LAYERS.length; lo++) {
      for (let hi = lo + 1; hi < CORE_LAYERS.length; hi++) {
        for (const from of CORE_LAYERS[lo]) {
          const to = lowestOf(hi);
          for (const stmt of [`import { x } from '../${to}/x.js';`, `import type { X } from '../${to}/x.js';`, `export { x } from '../${to}/x.js';`]) {
            const v = layeringViolations(src, at(from), `// probe\n${stmt}\n`);
            expect(v, `${from} → ${to}: ${stmt}`).toHaveLength(1);
          }
        }
      }
    }
  });

  test('every core layer may import every lower layer; leaves may not import each other', () => {
    for (let hi = 1; hi < CORE_LAYERS.length; hi++) {
      for (let lo = 0; lo < hi; lo++) {
        for (const to of CORE_LAYERS[lo]) {
          expect(layeringViolations(src, at(CORE_LAYERS[hi][0]), `import { x } from '../${to}/x.js';`), `${CORE_LAYERS[hi][0]} → ${to}`).toEqual([]);
        }
      }
    }
    expect(layeringViolations(src, at('geom'), "import { y } from '../format/y.js';")).toHaveLength(1);
    expect(layeringViolations(src, at('format'), "import type { Y } from '../motion/y.js';")).toHaveLength(1);
  });

  test('a dynamic import counts, and a file in a subfolder is judged by its area', () => {
    expect(layeringViolations(src, at('shape'), "const m = await import('../blend/blend.js');")).toHaveLength(1);
    expect(layeringViolations(src, join(src, 'bspline', 'deep', 'probe.ts'), "import { y } from '../../correspond/y.js';")).toHaveLength(1);
  });

  test('the core may not import the runtime, the components, the command line or their packages', () => {
    for (const layer of layers) {
      for (const target of ['player', 'react', 'vue', 'cli']) {
        expect(layeringViolations(src, at(layer[0]), `import { y } from '../${target}/y.js';`), `${layer[0]} → ${target}`).toHaveLength(1);
      }
      for (const pkg of ['react', 'vue', 'opentype.js', 'react/jsx-runtime']) {
        expect(layeringViolations(src, at(layer[0]), `import y from '${pkg}';`), `${layer[0]} → ${pkg}`).toHaveLength(1);
      }
    }
  });

  test('the player imports only itself, the format and the vertex paths; the components only the player', () => {
    expect(layeringViolations(src, at('player'), "import { x } from '../format/x.js';\nimport { y } from '../motion/y.js';")).toEqual([]);
    for (const core of ['geom', 'shape', 'bspline', 'frame', 'blend']) {
      expect(layeringViolations(src, at('player'), `import type { X } from '../${core}/x.js';`), `player → ${core}`).toHaveLength(1);
    }
    expect(layeringViolations(src, at('player'), "import x from 'some-package';")).toHaveLength(1);
    expect(layeringViolations(src, at('react'), "import { pathAt } from '../player/index.js';\nimport { useRef } from 'react';")).toEqual([]);
    expect(layeringViolations(src, at('react'), "import { blend } from '../blend/blend.js';")).toHaveLength(1);
    expect(layeringViolations(src, at('vue'), "import { x } from '../frame/x.js';")).toHaveLength(1);
  });

  test('the element and the exporters import only the player (no core); the build plugin no runtime and no bundler', () => {
    expect(layeringViolations(src, at('element'), "import { attachBlend } from '../player/attach-blend.js';")).toEqual([]);
    expect(layeringViolations(src, at('export'), "import { pathAt } from '../player/index.js';\nimport type { X } from '../format/x.js';")).toEqual([]);
    for (const core of ['shape', 'blend', 'analyze']) {
      expect(layeringViolations(src, at('element'), `import { x } from '../${core}/x.js';`), `element → ${core}`).toHaveLength(1);
      expect(layeringViolations(src, at('export'), `import { x } from '../${core}/x.js';`), `export → ${core}`).toHaveLength(1);
    }
    expect(layeringViolations(src, at('element'), "import React from 'react';")).toHaveLength(1);
    expect(layeringViolations(src, at('vite'), "import { blend } from '../blend/blend.js';\nimport { loadInput } from '../cli/input/load-input.js';\nimport { createHash } from 'node:crypto';")).toEqual([]);
    for (const bad of ["import { pathAt } from '../player/index.js';", "import { x } from '../element/x.js';", "import type { Plugin } from 'vite';", "import { rollup } from 'rollup';"]) {
      expect(layeringViolations(src, at('vite'), bad), bad).toHaveLength(1);
    }
  });
});
