// The morph import specifiers and the canonical ids they resolve to (src/vite/specifier.ts).
import { describe, expect, test } from 'vitest';
import { canonicalId, isMorphSpecifier, MorphSpecifierError, parseMorphSpecifier, parseQuery, splitInput } from '../../src/vite/specifier.js';

describe('morph specifiers', () => {
  test('an import is a morph when its query has the key "morph", and only then', () => {
    expect(isMorphSpecifier('./a.svg?to=./b.svg&morph')).toBe(true);
    expect(isMorphSpecifier('./a.svg?morph=./b.svg')).toBe(true);
    for (const s of ['./a.svg', './a.svg?raw', './a.svg?morphology=1', './morph.svg', './a.svg?url&to=./morph']) expect(isMorphSpecifier(s), s).toBe(false);
  });

  test('inputs as the CLI writes them: FONT:glyph, FILE#id, the whole file', () => {
    expect(splitInput('./f/Courier.woff2:U+0061')).toEqual({ file: './f/Courier.woff2', pick: ':U+0061' });
    expect(splitInput('./f/Courier.ttf')).toEqual({ file: './f/Courier.ttf', pick: '' });
    expect(splitInput('./sprite.svg#cat')).toEqual({ file: './sprite.svg', pick: '#cat' });
    expect(splitInput('@icons/cat.svg')).toEqual({ file: '@icons/cat.svg', pick: '' });
  });

  test('the two forms, options in order, a "+" kept (URLSearchParams would make it a space), %23 read as #', () => {
    const a = parseMorphSpecifier('./a.woff:U+0061?to=./b.svg%23dog&stretch=2&no-guard&morph');
    expect(a).toEqual({ from: { file: './a.woff', pick: ':U+0061' }, to: { file: './b.svg', pick: '#dog' }, options: [['stretch', '2'], ['no-guard', '']], canonical: false });
    const b = parseMorphSpecifier('./a.woff:U+0061?morph=./b.svg%23dog&stretch=2&no-guard');
    expect(b).toEqual(a);
    expect(parseQuery('a=1+2&b=%2B&c')).toEqual([['a', '1+2'], ['b', '+'], ['c', '']]);
  });

  test('a canonical id names both inputs absolutely and parses back to itself, whatever the characters', () => {
    const id = canonicalId('/p/a b&c.svg', '#x?y', '/p/q+r#.ttf', ':U+0061', [['stretch', '2'], ['anchor', '1,2:3,4'], ['anchor', '5,6:7,8']]);
    expect(id.startsWith('/p/a b&c.svg?morph&')).toBe(true);
    expect(id.slice(id.indexOf('?') + 1)).not.toMatch(/[#+ ]/);
    const p = parseMorphSpecifier(id);
    expect(p).toEqual({ from: { file: '/p/a b&c.svg', pick: '#x?y' }, to: { file: '/p/q+r#.ttf', pick: ':U+0061' }, options: [['stretch', '2'], ['anchor', '1,2:3,4'], ['anchor', '5,6:7,8']], canonical: true });
    expect(canonicalId(p.from.file, p.from.pick, p.to.file, p.to.pick, p.options)).toBe(id);
    // The dev server's own query keys are not options.
    expect(parseMorphSpecifier(`${id}&import&t=123`).options).toEqual(p.options);
  });

  test('no target, two targets, or a "from" option are errors naming the key', () => {
    const err = (s: string) => {
      try {
        parseMorphSpecifier(s);
      } catch (e) {
        return e as MorphSpecifierError;
      }
      throw new Error(`${s} parsed`);
    };
    expect(err('./a.svg?morph')).toMatchObject({ code: 'morph-no-target', option: 'to' });
    expect(err('./a.svg?morph=./b.svg&to=./c.svg')).toMatchObject({ code: 'morph-two-targets' });
    expect(err('./a.svg?morph=./b.svg&morph=./c.svg')).toMatchObject({ code: 'morph-two-targets', option: 'morph' });
    expect(err('./a.woff?to=./b.woff&from=a&morph')).toMatchObject({ code: 'morph-bad-query', option: 'from' });
    expect(err('./a.woff?to=./b.woff&from=a&morph').message).toContain('./font.woff:a');
  });
});
