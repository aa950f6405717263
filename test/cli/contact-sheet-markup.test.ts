// The contact sheet writes markup too (shapeblend render, the benches' sheets): its title, labels,
// colours, fill rule, caps and joins must not break out of the SVG it means to write, whatever
// the document or the file name holds (the exporters' rule, src/export/escape.ts).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { JSDOM } from 'jsdom';
import { describe, expect, test } from 'vitest';
import { contactSheet } from '../../src/cli/render/contact-sheet.js';
import type { BlendDocumentV1 } from '../../src/format/types.js';

const fixture = (name: string): BlendDocumentV1 => JSON.parse(readFileSync(resolve(import.meta.dirname, `../fixtures/format/v1/${name}.json`), 'utf8'));
const parse = (s: string) => new new JSDOM('').window.DOMParser().parseFromString(s, 'image/svg+xml');
const elements = (d: Document) => [...new Set([...d.getElementsByTagName('*')].map((e) => e.localName))].sort();

describe('contact sheets: markup in a title or a document stays text', () => {
  test('a file name with control characters and markup is a title, and the sheet is well-formed XML', () => {
    const svg = contactSheet(fixture('glyph-o'), { frames: 3, lines: false, size: 60, fill: '#111', background: '#fff', title: 'a\u0001b"/><script>alert(1)</script>.json' });
    const d = parse(svg);
    expect(d.getElementsByTagName('parsererror')).toHaveLength(0);
    expect(elements(d)).not.toContain('script');
    expect(d.getElementsByTagName('title')[0].textContent).toBe('a\ufffdb"/><script>alert(1)</script>.json');
  });

  test('a stroke cap or join, or a fill rule, that reads as markup is refused or written as its enumeration', () => {
    const stroke = fixture('stroke-x-to-check');
    // Markup where a cap belongs (the library path: no decoder ran): refused, never written.
    const sneaky = { ...stroke, stroke: { ...stroke.stroke!, cap: '"/><script>alert(1)</script>' as 'round' } };
    expect(() => contactSheet(sneaky, { frames: 3, lines: false, size: 60, fill: '#111', background: '#fff', title: 't' })).toThrow(/stroke\.cap/);
    const filled = { ...fixture('glyph-o'), fillRule: '"/><script>alert(1)</script>' as 'nonzero' };
    const d = parse(contactSheet(filled, { frames: 3, lines: false, size: 60, fill: '#111', background: '#fff', title: 't' }));
    expect(elements(d)).not.toContain('script');
    expect([...d.getElementsByTagName('path')].every((p) => p.getAttribute('fill-rule') === null || p.getAttribute('fill-rule') === 'nonzero')).toBe(true);
  });
});
