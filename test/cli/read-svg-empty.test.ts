// readSvg names the place of a parse error as precisely as the validator gives it.
import { describe, expect, test } from 'vitest';
import { readSvg } from '../../src/cli/input/read-svg.js';
import { InputError } from '../../src/cli/cli-error.js';

describe('readSvg on empty and truncated files', () => {
  test('an empty SVG file reports its place as the file and line (was: "1:undefined")', () => {
    for (const text of ['', '   \n', '<?xml version="1.0"?>']) {
      let err: unknown;
      try {
        readSvg(text, 'empty.svg');
      } catch (e) {
        err = e;
      }
      expect(err).toBeInstanceOf(InputError);
      expect((err as Error).message).toMatch(/^empty\.svg:1: not well-formed XML: /);
      expect((err as Error).message).not.toMatch(/undefined/);
    }
  });

  test('a truncated tag reports line and column', () => {
    expect(() => readSvg('<svg', 'cut.svg')).toThrow(/^cut\.svg:1:1: not well-formed XML/);
  });
});
