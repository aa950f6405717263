// The demo's Web Worker: runs blend() (the least-work search) and the analysis off the page's
// thread, so sliders stay responsive while a blend is computed; in text mode, the layout of two
// words and their letter-by-letter blend (text-insight.ts).

import { blendInsight, type BlendInsight, type InsightOptions, type InsightShape } from './blend-insight.js';
import type { TextRequest } from './text-insight.js';

/** A request from the page. `id` is echoed so the page can drop answers it no longer wants. */
export type WorkerRequest =
  | { readonly id: number; readonly kind: 'shapes'; readonly from: InsightShape; readonly to: InsightShape; readonly options: InsightOptions }
  | ({ readonly id: number; readonly kind: 'text' } & TextRequest);

/** The answer: the insight, or the error message blend() (or the text layout) threw. */
export type WorkerResponse =
  | { readonly id: number; readonly ok: true; readonly insight: BlendInsight }
  | { readonly id: number; readonly ok: false; readonly error: string };

// The DOM lib types `self` as a Window; in a dedicated worker it is the worker's global scope.
const scope = self as unknown as {
  addEventListener(type: 'message', fn: (e: MessageEvent<WorkerRequest>) => void): void;
  postMessage(message: WorkerResponse): void;
};

const failed = (id: number, err: unknown): WorkerResponse => ({ id, ok: false, error: err instanceof Error ? `${err.name}: ${err.message}` : String(err) });

scope.addEventListener('message', (e) => {
  const req = e.data;
  if (req.kind === 'text') {
    // Text mode's code (fontkit, opentype.js: most of this worker's weight) is loaded the first
    // time words are asked for, so the outline pairs start as fast as before. The page sends one
    // request at a time (worker-client.ts), so an answer that waits for it cannot overtake another.
    import('./text-insight.js').then(({ textInsight }) => textInsight(req)).then(
      (insight) => scope.postMessage({ id: req.id, ok: true, insight }),
      (err: unknown) => scope.postMessage(failed(req.id, err)),
    );
    return;
  }
  try {
    scope.postMessage({ id: req.id, ok: true, insight: blendInsight(req.from, req.to, req.options) });
  } catch (err) {
    scope.postMessage(failed(req.id, err));
  }
});
