// shapeblend/element on a server: importing the element and its define entry under plain Node
// (no HTMLElement, no customElements, no document) must not throw, and defineShapeBlend does
// nothing there. The built files are checked the same way in a child Node process.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test } from 'vitest';

test('the environment has no DOM and no custom elements registry', () => {
  expect(typeof HTMLElement).toBe('undefined');
  expect(typeof customElements).toBe('undefined');
  expect(typeof document).toBe('undefined');
});

test('importing shapeblend/element and shapeblend/element/define in Node does not throw; defineShapeBlend returns undefined', async () => {
  const m = await import('../../src/element/index.js');
  const d = await import('../../src/element/define.js');
  expect(typeof m.ShapeBlendElement).toBe('function');
  expect(m.ShapeBlendElement.observedAttributes).toContain('src');
  expect(m.defineShapeBlend()).toBeUndefined();
  expect(d.defineShapeBlend).toBe(m.defineShapeBlend);
  expect(new m.ShapeBlendElementError('fetch-failed', 'a.json', 'HTTP 404', 404).message).toBe('<shape-blend> src "a.json": HTTP 404');
});

const dist = resolve(import.meta.dirname, '../../dist/element');
test.skipIf(!existsSync(resolve(dist, 'define.js')))('the built entries import in a plain Node process (after npx tsc -p tsconfig.build.json)', () => {
  const out = execFileSync(process.execPath, ['--input-type=module', '-e', `const m = await import(${JSON.stringify(resolve(dist, 'define.js'))}); console.log(typeof m.ShapeBlendElement, String(m.defineShapeBlend()));`], { encoding: 'utf8' });
  expect(out.trim()).toBe('function undefined');
});
