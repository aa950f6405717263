// The demo's export worker: makes the animation files of the blend shown (export-formats.ts) off
// the page's thread, since each exporter samples the blend and a large document takes tens of
// milliseconds per format. One answer per format, as soon as it is made, so a slow or failing
// format holds up none of the others.

import { EXPORT_FORMATS, exportOptions, type ExportFormat, type ExportTiming } from './export-formats.js';
import type { BlendDocumentV1 } from '../src/format/types.js';

/** A request from the page. `json` is the text of the JSON download, so every file is made from exactly that document. */
export interface ExportRequest {
  readonly id: number;
  readonly json: string;
  readonly name: string;
  readonly timing: ExportTiming;
}

/** The answer for one format of request `id`: the file's text, or the exporter's error. */
export type ExportResponse =
  | { readonly id: number; readonly format: ExportFormat['id']; readonly ok: true; readonly text: string; readonly note?: string; readonly detail?: string; readonly ms: number }
  | { readonly id: number; readonly format: ExportFormat['id']; readonly ok: false; readonly error: string };

// The DOM lib types `self` as a Window; in a dedicated worker it is the worker's global scope.
const scope = self as unknown as {
  addEventListener(type: 'message', fn: (e: MessageEvent<ExportRequest>) => void): void;
  postMessage(message: ExportResponse): void;
};

const message = (err: unknown) => (err instanceof Error ? `${err.name}: ${err.message}` : String(err));

scope.addEventListener('message', (e) => {
  const { id, json, name, timing } = e.data;
  let doc: BlendDocumentV1 | undefined;
  let parseError = '';
  try {
    doc = JSON.parse(json) as BlendDocumentV1;
  } catch (err) {
    parseError = message(err);
  }
  const options = exportOptions(timing, name);
  for (const f of EXPORT_FORMATS) {
    if (!doc) {
      scope.postMessage({ id, format: f.id, ok: false, error: parseError });
      continue;
    }
    const t0 = performance.now();
    try {
      const made = f.make(doc, options);
      scope.postMessage({ id, format: f.id, ok: true, text: made.text, note: made.note, detail: made.detail, ms: performance.now() - t0 });
    } catch (err) {
      scope.postMessage({ id, format: f.id, ok: false, error: message(err) });
    }
  }
});
