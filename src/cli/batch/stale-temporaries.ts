// Temporary files that an earlier, killed batch run left beside its outputs. writeOutputFile
// writes each output to `.NAME.PID.XXXXXXXX.tmp` and renames it over NAME; a process killed
// between the two (SIGKILL, a power cut) leaves that file, which nothing else would ever remove.
// Reference: src/cli/io.ts (writeOutputFile, tempNamePattern); POSIX kill(2) with signal 0
// (ESRCH: no such process; EPERM: the process exists but belongs to someone else).

import { lstatSync, readdirSync, unlinkSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { tempNamePattern } from '../io.js';
import { outputTarget } from '../output-target.js';
import type { BatchJob } from './manifest.js';

/** Whether process `pid` exists (EPERM: it does, and is someone else's). */
function processExists(pid: number): boolean {
  try {
    process.kill(pid, 0);
    return true;
  } catch (e) {
    return (e as NodeJS.ErrnoException).code === 'EPERM';
  }
}

/**
 * Removes the stale temporary files of the jobs' outputs (`out` and `meta`), and nothing else:
 *
 * - only in the folder each output is written in (its final target's, for a symbolic link);
 * - only names of exactly writeOutputFile's pattern for that output: `.NAME.PID.XXXXXXXX.tmp`;
 * - only regular files (not links, folders or anything else with that name);
 * - only when the process that wrote it is gone: its PID names no running process (or names
 *   this very process, which has written nothing yet), and the file was last modified before
 *   this run started. A concurrent run's file is in the middle of a write and fresh; a PID that
 *   is reused by some other process keeps its file until that process ends, which is safe.
 *
 * @param since the run's start (ms since the epoch)
 * @returns the removed files' paths
 */
export function removeStaleTemporaries(jobs: readonly BatchJob[], since: number): string[] {
  const removed: string[] = [];
  const seen = new Set<string>();
  for (const job of jobs) {
    for (const p of [job.outPath, job.metaPath]) {
      if (p === null) continue;
      let target;
      try {
        target = outputTarget(p);
      } catch {
        continue;
      }
      if (target.kind === 'stream' || seen.has(target.path)) continue;
      seen.add(target.path);
      const dir = dirname(target.path);
      const pattern = tempNamePattern(target.path);
      let names: string[];
      try {
        names = readdirSync(dir);
      } catch {
        continue; // the folder does not exist yet
      }
      for (const name of names) {
        const m = pattern.exec(name);
        if (!m) continue;
        const pid = Number(m[1]);
        const file = join(dir, name);
        try {
          const st = lstatSync(file);
          if (!st.isFile() || !(st.mtimeMs < since)) continue;
          if (pid !== process.pid && processExists(pid)) continue;
          unlinkSync(file);
          removed.push(file);
        } catch { /* gone meanwhile, or not ours to remove */ }
      }
    }
  }
  return removed;
}
