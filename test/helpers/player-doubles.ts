// Shared by the player and component tests: golden documents, a manual clock, a recording 2-D context, a recording path sink.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import type { PathSink, Scheduler } from '../../src/player/index.js';

export const load = (f: string): BlendDocumentV1 => JSON.parse(readFileSync(resolve(import.meta.dirname, '../fixtures/format/v1', f), 'utf8'));

/** A manual clock: `advance(ms)` runs the pending frame callbacks; `requests` counts requests. */
export function clock() {
  let now = 0;
  let next = 1;
  const pending = new Map<number, (t: number) => void>();
  const stats = { requests: 0 };
  const sch: Scheduler = {
    request: (cb) => (stats.requests++, pending.set(next, cb), next++),
    cancel: (id) => void pending.delete(id),
    now: () => now,
  };
  const advance = (ms: number, steps = 1) => {
    for (let s = 0; s < steps; s++) {
      now += ms / steps;
      const cbs = [...pending.values()];
      pending.clear();
      for (const cb of cbs) cb(now);
    }
  };
  return { sch, advance, pending, stats };
}

/** Every call made on a fake CanvasRenderingContext2D, and the canvas it belongs to. */
export function recordingContext(canvas: HTMLCanvasElement) {
  const calls: Array<[string, ...unknown[]]> = [];
  const props: Record<string, unknown> = {};
  const rec = (name: string) => (...a: unknown[]) => void calls.push([name, ...a]);
  const ctx = new Proxy(
    { canvas },
    {
      get: (t, k) => (k === 'canvas' ? t.canvas : typeof k === 'string' && k in props ? props[k] : typeof k === 'string' ? rec(k) : undefined),
      set: (_t, k, v) => ((props[k as string] = v), calls.push(['set ' + String(k), v]), true),
      has: (_t, k) => k === 'canvas' || typeof k === 'string',
    },
  );
  return { ctx: ctx as unknown as CanvasRenderingContext2D, calls, props };
}

/** Makes every canvas's getContext('2d') return a recording context; returns the recordings. */
export function mockCanvas(proto: { getContext: unknown }) {
  const made: Array<ReturnType<typeof recordingContext>> = [];
  const original = proto.getContext;
  proto.getContext = function (this: HTMLCanvasElement, kind: string) {
    if (kind !== '2d') return null;
    const r = recordingContext(this);
    made.push(r);
    return r.ctx;
  };
  return { made, restore: () => void (proto.getContext = original) };
}

/** A path sink that records every call as [letter, ...numbers] (M, C, Z). */
export function recorder(): PathSink & { calls: Array<[string, ...number[]]> } {
  const calls: Array<[string, ...number[]]> = [];
  return {
    calls,
    moveTo: (x, y) => calls.push(['M', x, y]),
    bezierCurveTo: (a, b, c, d, x, y) => calls.push(['C', a, b, c, d, x, y]),
    closePath: () => calls.push(['Z']),
  };
}
