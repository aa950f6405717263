// The types of morph imports (src/vite/client.d.ts, shipped as shapeblend/vite/client) in a
// consumer's program beside vite/client: "…&morph" is a BlendDocumentV1 (not any, not vite's
// string for "*.svg"), while a plain "./cat.svg" stays vite's string.
import { mkdirSync, symlinkSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import ts from 'typescript';
import { afterAll, describe, expect, test } from 'vitest';
import { removeTemps, repo, tempDir } from './helpers.js';

afterAll(removeTemps);

describe('shapeblend/vite/client', () => {
  test('types "./a.svg?to=./b.svg&morph" and glyph imports as BlendDocumentV1 beside vite/client', () => {
    const dir = tempDir('types');
    mkdirSync(join(dir, 'node_modules'));
    symlinkSync(repo, join(dir, 'node_modules/shapeblend'), 'dir');
    symlinkSync(join(repo, 'node_modules/vite'), join(dir, 'node_modules/vite'), 'dir');
    writeFileSync(join(dir, 'package.json'), '{ "type": "module" }\n');
    const use = join(dir, 'use.ts');
    writeFileSync(use, [
      '/// <reference types="vite/client" />',
      `/// <reference path=${JSON.stringify(join(repo, 'src/vite/client.d.ts'))} />`,
      "import type { BlendDocumentV1 } from 'shapeblend';",
      "import doc from './cat.svg?to=./dog.svg&stretch=2&morph';",
      "import glyph from './Courier.woff:a?to=./Tinos.woff:U+0061&morph';",
      "import url from './cat.svg';",
      'export const d: BlendDocumentV1 = doc;',
      'export const n: number = glyph.contours.length;',
      'export const u: string = url;',
      '// @ts-expect-error: a document is not a string (were it any, this directive would be unused)',
      'export const wrong: string = doc;',
      '',
    ].join('\n'));
    const program = ts.createProgram([use], {
      target: ts.ScriptTarget.ES2022, module: ts.ModuleKind.NodeNext, moduleResolution: ts.ModuleResolutionKind.NodeNext,
      strict: true, noEmit: true, skipLibCheck: true, types: [], lib: ['lib.es2022.d.ts', 'lib.dom.d.ts'],
    });
    const diagnostics = ts.getPreEmitDiagnostics(program).map((x) => ts.flattenDiagnosticMessageText(x.messageText, '\n'));
    expect(diagnostics).toEqual([]);
    const checker = program.getTypeChecker();
    const source = program.getSourceFile(use)!;
    const typeOf = (name: string) => {
      let found = '';
      source.forEachChild((node) => {
        if (ts.isImportDeclaration(node) && node.importClause?.name?.text === name) found = checker.typeToString(checker.getTypeAtLocation(node.importClause.name));
      });
      return found;
    };
    expect(typeOf('doc')).toBe('BlendDocumentV1');
    expect(typeOf('glyph')).toBe('BlendDocumentV1');
    expect(typeOf('url')).toBe('string');
  });
});
