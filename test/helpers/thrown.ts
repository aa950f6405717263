// The error a call throws, for tests that look at its class, code, path and message.

/** What `f` throws; a test fails here if it throws nothing. */
export function thrown(f: () => unknown): Error {
  try {
    f();
  } catch (e) {
    return e as Error;
  }
  throw new Error('expected an error, but nothing was thrown');
}
