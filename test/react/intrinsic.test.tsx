// @vitest-environment happy-dom
// Issue 26, item 1: a document that needs the intrinsic vertex path, given to <ShapeBlend> without
// `intrinsic`, used to throw "FormatError: $.contours[0].path: needs option intrinsic" while
// rendering (a blank Vite app, a failed `next build`). Now the component loads
// shapeblend/player/intrinsic itself: the frames it draws are pathAt(doc, t, { intrinsic }), and
// a server render (before any module is loaded) shows staticFrame's stand-in, which hydrates
// without a mismatch.
import { act, cleanup, render, waitFor } from '@testing-library/react';
import { hydrateRoot } from 'react-dom/client';
import { renderToString } from 'react-dom/server';
import { afterEach, expect, test, vi } from 'vitest';
import { staticFrame } from '../../src/player/attach-blend.js';
import { easings, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { loadIntrinsic } from '../../src/player/load-intrinsic.js';
import { ShapeBlend } from '../../src/react/index.js';
import { carbonLock, wave } from '../helpers/intrinsic-docs.js';
import { clock, load } from '../helpers/player-doubles.js';

(globalThis as { IS_REACT_ACT_ENVIRONMENT?: boolean }).IS_REACT_ACT_ENVIRONMENT = true;

const square = load('square-to-circle.json');
const dOf = (c: HTMLElement) => c.querySelector('path')!.getAttribute('d');

afterEach(() => {
  cleanup();
  vi.restoreAllMocks();
});

test('the documents need the intrinsic path: the bare player refuses them, naming the option and the entry', () => {
  expect(carbonLock.options.path).toBe('linear');
  expect(carbonLock.contours.map((c) => c.path)).toContain('intrinsic');
  expect(() => pathAt(carbonLock, 0.5)).toThrow(/^\$\.contours\[0\]\.path: needs option intrinsic from shapeblend\/player\/intrinsic$/);
  // The intrinsic frame is not the linear one, so the checks below tell them apart.
  expect(pathAt(carbonLock, 0.4, { intrinsic })).not.toBe(pathAt(carbonLock, 0.4, { path: 'linear' }));
});

test('staticFrame without the module: exact at the ends and where a chain changes documents, the nearer end in between', () => {
  expect(staticFrame(carbonLock, 0)).toEqual({ d: pathAt(carbonLock, 0, { intrinsic }) });
  expect(staticFrame(carbonLock, 1)).toEqual({ d: pathAt(carbonLock, 1, { intrinsic }) });
  expect(staticFrame(carbonLock, 0.4)).toEqual({ d: pathAt(carbonLock, 0, { intrinsic }), pending: true });
  expect(staticFrame(carbonLock, 0.6)).toEqual({ d: pathAt(carbonLock, 1, { intrinsic }), pending: true });
  // A chain: 0.5 is where the second document starts (as createPlayer maps it), exact.
  expect(staticFrame([square, carbonLock], 0.5)).toEqual({ d: pathAt(carbonLock, 0, { intrinsic }) });
  expect(staticFrame([square, carbonLock], 0.6)).toEqual({ d: pathAt(carbonLock, 0, { intrinsic }), pending: true });
  expect(staticFrame([square, carbonLock], 0.9)).toEqual({ d: pathAt(carbonLock, 1, { intrinsic }), pending: true });
  // With the module (or a document that does not need it) the frame is the true one.
  expect(staticFrame(carbonLock, 0.4, { intrinsic })).toEqual({ d: pathAt(carbonLock, 0.4, { intrinsic }) });
  expect(staticFrame(square, 0.4)).toEqual({ d: pathAt(square, 0.4) });
});

test('renderToString of an intrinsic document without `intrinsic` does not throw: the stand-in frame', () => {
  for (const [p, t] of [[0, 0], [1, 1], [0.3, 0], [0.8, 1]] as const) {
    expect(renderToString(<ShapeBlend data={carbonLock} progress={p} />)).toContain(`d="${pathAt(carbonLock, t, { intrinsic })}"`);
  }
  expect(renderToString(<ShapeBlend data={wave} duration={500} loop />)).toContain(`d="${pathAt(wave, 0, { intrinsic })}"`);
});

test('in the browser the component loads the module and draws pathAt(doc, progress, { intrinsic })', async () => {
  const { container, rerender } = render(<ShapeBlend data={carbonLock} progress={0.4} />);
  await waitFor(() => expect(dOf(container)).toBe(pathAt(carbonLock, 0.4, { intrinsic })));
  for (const p of [0.1, 0.55, 0.9]) {
    rerender(<ShapeBlend data={carbonLock} progress={p} />);
    expect(dOf(container)).toBe(pathAt(carbonLock, p, { intrinsic }));
  }
  // The loaded module is the one the entry exports.
  expect(await loadIntrinsic()).toBe(intrinsic);
});

test('a playing intrinsic document plays the intrinsic frames', async () => {
  await loadIntrinsic();
  const c = clock();
  const { container } = render(<ShapeBlend data={wave} duration={1000} scheduler={c.sch} reducedMotion="never" />);
  await waitFor(() => expect(c.pending.size).toBe(1));
  act(() => c.advance(0));
  for (const ms of [250, 250, 200]) {
    act(() => c.advance(ms));
    expect(dOf(container)).toBe(pathAt(wave, easings.easeInOut(c.sch.now() / 1000), { intrinsic }));
  }
});

test('server markup at an in-between progress hydrates without a mismatch, then shows the true frame', async () => {
  await loadIntrinsic(); // loaded already: hydration must still render what the server did
  const errors = vi.spyOn(console, 'error').mockImplementation(() => {});
  const node = <ShapeBlend data={carbonLock} progress={0.4} />;
  const host = document.createElement('div');
  host.innerHTML = renderToString(node);
  document.body.append(host);
  expect(dOf(host)).toBe(pathAt(carbonLock, 0, { intrinsic }));
  const recoverable: unknown[] = [];
  let root: ReturnType<typeof hydrateRoot> | undefined;
  await act(async () => {
    root = hydrateRoot(host, node, { onRecoverableError: (e) => recoverable.push(e) });
  });
  await waitFor(() => expect(dOf(host)).toBe(pathAt(carbonLock, 0.4, { intrinsic })));
  expect(recoverable).toEqual([]);
  expect(errors).not.toHaveBeenCalled();
  act(() => root!.unmount());
  host.remove();
});

test('path="linear" needs no module: the linear frame at once', () => {
  const { container } = render(<ShapeBlend data={carbonLock} progress={0.4} path="linear" />);
  expect(dOf(container)).toBe(pathAt(carbonLock, 0.4, { path: 'linear' }));
});

test('a JSON document with a value the loose type admits but drawing cannot use is a FormatError naming it', () => {
  vi.spyOn(console, 'error').mockImplementation(() => {});
  const bad = { ...carbonLock, contours: carbonLock.contours.map((c, i) => (i === 1 ? { ...c, path: 'intrinsik' } : c)) };
  expect(() => render(<ShapeBlend data={bad} progress={0.5} />)).toThrow(/^\$\.contours\[1\]\.path: bad-value$/);
});
