// Batch progress: a redrawn bar on a terminal, plain lines otherwise, and the final summary.
// Reference: ECMA-48 control functions (CR, EL "erase in line": ESC [ 2 K).

import type { PairResult } from './run-pair.js';

/** How progress is shown. */
export type ProgressMode = 'bar' | 'lines';

/** Reports results as they come in. */
export class Progress {
  private done = 0;
  private written = 0;
  private skipped = 0;
  private failed = 0;
  private last = '';

  /**
   * @param total number of entries
   * @param mode 'bar': one line redrawn on `err` (a terminal); 'lines': a line per entry on `out`
   */
  constructor(
    private readonly total: number,
    private readonly mode: ProgressMode,
    private readonly out: NodeJS.WritableStream,
    private readonly err: NodeJS.WritableStream,
    private readonly warn: (m: string) => void,
  ) {
    if (mode === 'bar') this.draw();
  }

  /** Records one entry's result; `name` is its output as written in the manifest. */
  report(r: PairResult, name: string, failure?: string): void {
    this.done++;
    this.last = name;
    this.clearBar();
    for (const w of r.warnings) this.warn(`${name}: ${w}`);
    if (r.status === 'written') {
      this.written++;
      if (this.mode === 'lines') this.out.write(`written  ${name}  (${(r.ms / 1000).toFixed(2)} s)\n`);
    } else if (r.status === 'skipped') {
      this.skipped++;
      if (this.mode === 'lines') this.out.write(`skipped  ${name}  (up to date)\n`);
    } else {
      this.failed++;
      this.err.write(`FAILED   ${failure ?? name}\n`);
    }
    if (this.mode === 'bar') this.draw();
  }

  /** Clears the bar (before the summary). */
  finish(): void {
    this.clearBar();
  }

  private clearBar(): void {
    if (this.mode === 'bar') this.err.write('\r\x1b[2K');
  }

  private draw(): void {
    const width = 24;
    const filled = this.total === 0 ? width : Math.round((this.done / this.total) * width);
    const bar = '█'.repeat(filled) + '░'.repeat(width - filled);
    const name = this.last.length > 40 ? `…${this.last.slice(-39)}` : this.last;
    this.err.write(`[${bar}] ${this.done}/${this.total}  ${this.written} written, ${this.skipped} up to date, ${this.failed} failed  ${name}`);
  }
}
