// @vitest-environment happy-dom
// Issue 26, item 1, for Vue: ShapeBlend given a document that needs the intrinsic vertex path and
// no `intrinsic` loads shapeblend/player/intrinsic once mounted and draws pathAt(doc, t,
// { intrinsic }); a server render (renderToString) does not throw and shows staticFrame's
// stand-in (exact at the ends, the nearer end in between), which hydrates without a warning.
import { mount } from '@vue/test-utils';
import { createSSRApp, h, nextTick } from 'vue';
import { renderToString } from 'vue/server-renderer';
import { afterEach, expect, test, vi } from 'vitest';
import { easings, pathAt } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { loadIntrinsic } from '../../src/player/load-intrinsic.js';
import { ShapeBlend } from '../../src/vue/index.js';
import { carbonLock, wave } from '../helpers/intrinsic-docs.js';
import { clock } from '../helpers/player-doubles.js';

const mounted: Array<{ unmount(): void }> = [];
afterEach(() => {
  for (const w of mounted.splice(0)) w.unmount();
  vi.restoreAllMocks();
});
function mountSB(props: Record<string, unknown>) {
  const w = mount(ShapeBlend, { props: props as never, attachTo: document.body });
  mounted.push(w);
  return w;
}
const dOf = (w: { find(s: string): { attributes(n: string): string | undefined } }) => w.find('path').attributes('d');
const ssr = (props: Record<string, unknown>) => renderToString(createSSRApp({ render: () => h(ShapeBlend, props as never) }));

/** Waits (a bounded number of ticks, no clock) until `f` holds. */
async function until(f: () => boolean): Promise<void> {
  for (let i = 0; i < 50 && !f(); i++) await new Promise((r) => setTimeout(r, 0));
}

test('renderToString of an intrinsic document without `intrinsic` does not throw: the stand-in frame', async () => {
  for (const [p, t] of [[0, 0], [1, 1], [0.3, 0], [0.8, 1]] as const) {
    expect(await ssr({ data: carbonLock, progress: p })).toContain(`d="${pathAt(carbonLock, t, { intrinsic })}"`);
  }
});

test('mounted, it loads the module and draws pathAt(doc, progress, { intrinsic })', async () => {
  const w = mountSB({ data: carbonLock, progress: 0.4 });
  const want = pathAt(carbonLock, 0.4, { intrinsic });
  await until(() => dOf(w) === want);
  expect(dOf(w)).toBe(want);
  for (const p of [0.1, 0.55, 0.9]) {
    await w.setProps({ progress: p });
    await nextTick();
    expect(dOf(w)).toBe(pathAt(carbonLock, p, { intrinsic }));
  }
});

test('a playing intrinsic document plays the intrinsic frames', async () => {
  await loadIntrinsic();
  const c = clock();
  const w = mountSB({ data: wave, duration: 1000, scheduler: c.sch, reducedMotion: 'never' });
  await until(() => c.pending.size === 1);
  c.advance(0);
  for (const ms of [250, 250, 200]) {
    c.advance(ms);
    expect(dOf(w)).toBe(pathAt(wave, easings.easeInOut(c.sch.now() / 1000), { intrinsic }));
  }
});

test('server markup at an in-between progress hydrates without a warning, then shows the true frame', async () => {
  await loadIntrinsic();
  const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
  const error = vi.spyOn(console, 'error').mockImplementation(() => {});
  const props = { data: carbonLock, progress: 0.4 };
  const host = document.createElement('div');
  host.innerHTML = await ssr(props);
  document.body.append(host);
  expect(host.querySelector('path')!.getAttribute('d')).toBe(pathAt(carbonLock, 0, { intrinsic }));
  const app = createSSRApp({ render: () => h(ShapeBlend, props as never) });
  app.mount(host);
  const want = pathAt(carbonLock, 0.4, { intrinsic });
  await until(() => host.querySelector('path')!.getAttribute('d') === want);
  expect(host.querySelector('path')!.getAttribute('d')).toBe(want);
  expect(warn).not.toHaveBeenCalled();
  expect(error).not.toHaveBeenCalled();
  app.unmount();
  host.remove();
});
