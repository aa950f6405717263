// The end of paper-environment.ts: once paper.js has loaded, the global `self` it read is removed.
import { SET_SELF } from './paper-environment.js';

if (SET_SELF) delete (globalThis as { self?: unknown }).self;
