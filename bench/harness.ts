// Small timing helpers for the benchmarks: median of repeated runs after warm-up, tables, and
// the results file. Timings are wall-clock medians on a shared machine: read the ratios, which
// compare figures measured in the same run, rather than the absolute numbers.
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';

/** Median wall time of fn in milliseconds: `warmup` untimed calls, then `runs` timed ones. */
export function timeMs(fn: () => unknown, runs = 7, warmup = 2): number {
  for (let i = 0; i < warmup; i++) fn();
  const t: number[] = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    fn();
    t.push(performance.now() - t0);
  }
  t.sort((a, b) => a - b);
  return t[t.length >> 1];
}

export function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
}

export function quantile(xs: readonly number[], q: number): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(q * s.length))] : NaN;
}

/** Prints a Markdown table. */
export function table(headers: string[], rows: Array<Array<string | number>>): void {
  const fmt = (v: string | number) => (typeof v === 'number' ? (Number.isInteger(v) ? String(v) : v.toPrecision(3)) : v);
  console.log(`| ${headers.join(' | ')} |`);
  console.log(`|${headers.map(() => '---').join('|')}|`);
  for (const r of rows) console.log(`| ${r.map(fmt).join(' | ')} |`);
  console.log('');
}

/** Writes bench/results/<name>.json with the machine and time of the run. */
export function writeResults(name: string, data: unknown): void {
  const dir = resolve(process.cwd(), 'bench/results');
  mkdirSync(dir, { recursive: true });
  const meta = { date: new Date().toISOString(), node: process.version, platform: `${process.platform} ${process.arch}` };
  writeFileSync(resolve(dir, `${name}.json`), `${JSON.stringify({ ...meta, ...(data as object) }, null, 2)}\n`);
  console.log(`results written to bench/results/${name}.json`);
}
