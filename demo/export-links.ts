// The page's download links for the animation files of the blend shown (CSS, SMIL, Lottie,
// Android, React Native Skia). The files are made in a worker (export-worker.ts) whenever the
// blend or the stage's timing changes: the page never waits for an exporter, and a format that
// fails shows its error next to its link while the others stay downloadable. Each file is a Blob
// URL, revoked as soon as the link stops pointing at it.

import { EXPORT_COLOUR, EXPORT_FORMATS, type ExportFormat, type ExportTiming } from './export-formats.js';
import type { ExportRequest, ExportResponse } from './export-worker.js';
import { htmlEl } from './dom.js';

/** What to export: the JSON download's text, its file name without .json, the animation name and the stage's timing. */
export interface ExportJob {
  readonly json: string;
  readonly base: string;
  readonly name: string;
  readonly timing: ExportTiming;
}

export interface ExportLinks {
  /** Makes the files of this job (nothing happens when it is the job already shown). */
  update(job: ExportJob): void;
}

interface Row {
  readonly format: ExportFormat;
  readonly item: HTMLLIElement;
  readonly link: HTMLAnchorElement;
  readonly meta: HTMLSpanElement;
  readonly note: HTMLParagraphElement;
  readonly error: HTMLParagraphElement;
  url: string | null;
}

const kB = (n: number) => `${(n / 1024).toFixed(1)} kB`;

/** Fills `box` with the links and starts the worker. */
export function createExportLinks(box: HTMLElement): ExportLinks {
  const summary = htmlEl('p', 'export-summary');
  const list = htmlEl('ul', 'export-files');
  box.append(htmlEl('h3', undefined, 'Export the animation'), summary, list);
  const rows = new Map<ExportFormat['id'], Row>();
  for (const format of EXPORT_FORMATS) {
    const item = htmlEl('li');
    item.dataset.format = format.id;
    const link = htmlEl('a', 'export-file', format.label);
    link.id = `export-${format.id}`;
    link.title = format.title;
    const meta = htmlEl('span', 'meta');
    const note = htmlEl('p', 'export-note');
    const error = htmlEl('p', 'export-error');
    note.hidden = error.hidden = true;
    error.setAttribute('role', 'alert');
    item.append(link, meta, note, error);
    list.append(item);
    rows.set(format.id, { format, item, link, meta, note, error, url: null });
  }

  const release = (row: Row) => {
    if (row.url) URL.revokeObjectURL(row.url);
    row.url = null;
    row.link.removeAttribute('href');
  };

  const worker = new Worker(new URL('./export-worker.ts', import.meta.url), { type: 'module' });
  let nextId = 1;
  let lastKey = '';
  // One job in the worker at a time, and only the latest wish queued behind it (as the blend client).
  let inFlight: { id: number; job: ExportJob; left: Set<ExportFormat['id']> } | null = null;
  let pending: ExportJob | null = null;

  const settle = () => {
    if (inFlight && inFlight.left.size === 0) {
      inFlight = null;
      if (pending) {
        const job = pending;
        pending = null;
        send(job);
      } else box.dataset.state = 'done';
    }
  };

  const fail = (row: Row, message: string) => {
    release(row);
    row.item.dataset.state = 'error';
    row.link.setAttribute('aria-disabled', 'true');
    row.meta.textContent = 'failed';
    row.error.textContent = message;
    row.error.hidden = false;
  };

  /** Shows the job's file names and timing, with every link waiting for its file. */
  const markPending = (job: ExportJob) => {
    box.dataset.state = 'pending';
    const { duration, easing } = job.timing;
    summary.textContent = `Played as on the stage: ${Number((duration / 1000).toFixed(2))} s each way, ${easing === 'linear' ? 'linear' : 'ease in-out'}, ` +
      `back and forth without end; colour ${EXPORT_COLOUR}.`;
    for (const row of rows.values()) {
      release(row);
      row.item.dataset.state = 'pending';
      row.link.setAttribute('aria-disabled', 'true');
      row.link.download = row.format.fileName(job.base, job.name);
      row.meta.textContent = 'making…';
      row.meta.removeAttribute('title');
      row.note.hidden = row.error.hidden = true;
    }
  };

  function send(job: ExportJob): void {
    const id = nextId++;
    inFlight = { id, job, left: new Set(EXPORT_FORMATS.map((f) => f.id)) };
    markPending(job);
    const msg: ExportRequest = { id, json: job.json, name: job.name, timing: job.timing };
    worker.postMessage(msg);
  }

  worker.addEventListener('message', (e: MessageEvent<ExportResponse>) => {
    const r = e.data;
    if (!inFlight || r.id !== inFlight.id) return;
    inFlight.left.delete(r.format);
    const row = rows.get(r.format);
    // A newer job is waiting: this file is already out of date, and its link stays "making…".
    if (row && !pending) {
      if (r.ok) {
        release(row);
        const blob = new Blob([r.text], { type: row.format.mime });
        row.url = URL.createObjectURL(blob);
        row.link.href = row.url;
        row.link.removeAttribute('aria-disabled');
        row.item.dataset.state = 'ready';
        row.meta.textContent = [kB(blob.size), r.detail].filter(Boolean).join(' · ');
        row.meta.title = `made in ${r.ms.toFixed(0)} ms, in a Web Worker`;
        row.note.textContent = r.note ?? '';
        row.note.hidden = !r.note;
      } else fail(row, r.error);
    }
    settle();
  });
  worker.addEventListener('error', (e) => {
    // The worker itself failed (it could not load, say): every file still to come fails with it.
    e.preventDefault();
    if (!inFlight) return;
    for (const id of inFlight.left) fail(rows.get(id)!, `the export worker failed: ${e.message || 'unknown error'}`);
    inFlight.left.clear();
    settle();
  });

  return {
    update(job) {
      const key = `${job.base}\n${job.name}\n${job.timing.duration}\n${job.timing.easing}\n${job.json}`;
      if (key === lastKey) return;
      lastKey = key;
      if (inFlight) {
        pending = job;
        markPending(job);
      } else send(job);
    },
  };
}
