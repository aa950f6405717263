// The demo's Web Worker: runs blend() (the least-work search) and the analysis off the page's
// thread, so sliders stay responsive while a blend is computed.

import { blendInsight, type BlendInsight, type InsightOptions, type InsightShape } from './blend-insight.js';

/** A request from the page. `id` is echoed so the page can drop answers it no longer wants. */
export interface WorkerRequest {
  readonly id: number;
  readonly from: InsightShape;
  readonly to: InsightShape;
  readonly options: InsightOptions;
}

/** The answer: the insight, or the error message blend() threw. */
export type WorkerResponse =
  | { readonly id: number; readonly ok: true; readonly insight: BlendInsight }
  | { readonly id: number; readonly ok: false; readonly error: string };

// The DOM lib types `self` as a Window; in a dedicated worker it is the worker's global scope.
const scope = self as unknown as {
  addEventListener(type: 'message', fn: (e: MessageEvent<WorkerRequest>) => void): void;
  postMessage(message: WorkerResponse): void;
};

scope.addEventListener('message', (e) => {
  const { id, from, to, options } = e.data;
  try {
    scope.postMessage({ id, ok: true, insight: blendInsight(from, to, options) });
  } catch (err) {
    scope.postMessage({ id, ok: false, error: err instanceof Error ? `${err.name}: ${err.message}` : String(err) });
  }
});
