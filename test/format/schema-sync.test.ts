// The JSON Schema of format version 1 says exactly what src/format/types.ts says: the same
// objects, property names, optionality, literals and element types. Read with the TypeScript
// compiler API, so a field added to one and not the other fails here.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import ts from 'typescript';
import { describe, expect, test } from 'vitest';

const root = resolve(import.meta.dirname, '../..');
const schema = JSON.parse(readFileSync(resolve(root, 'schema/blend-v1.schema.json'), 'utf8'));
const source = ts.createSourceFile('types.ts', readFileSync(resolve(root, 'src/format/types.ts'), 'utf8'), ts.ScriptTarget.ES2022, true);

const decls = new Map<string, ts.InterfaceDeclaration | ts.TypeAliasDeclaration>();
source.forEachChild((n) => {
  if (ts.isInterfaceDeclaration(n) || ts.isTypeAliasDeclaration(n)) decls.set(n.name.text, n);
});

type Schema = Record<string, unknown>;
function deref(s: Schema): Schema {
  const ref = s.$ref as string | undefined;
  if (!ref) return s;
  const name = ref.replace('#/$defs/', '');
  const target = schema.$defs[name];
  if (!target) throw new Error(`dangling $ref ${ref}`);
  return deref(target);
}

/** Compares a TS type with a schema node, collecting mismatches with a path. */
function compare(t: ts.TypeNode, s: Schema, path: string, out: string[]): void {
  s = deref(s);
  if (ts.isTypeReferenceNode(t)) {
    const name = ts.isIdentifier(t.typeName) ? t.typeName.text : t.typeName.getText(source);
    if (name === 'Array') {
      checkArray(s, path, out);
      return compare(t.typeArguments![0], (s.items as Schema) ?? {}, `${path}[]`, out);
    }
    const d = decls.get(name);
    if (!d) return void out.push(`${path}: unknown type ${name}`);
    if (ts.isInterfaceDeclaration(d)) return compareMembers(d.members, s, path, out);
    return compare(d.type, s, path, out);
  }
  if (ts.isTypeLiteralNode(t)) return compareMembers(t.members, s, path, out);
  if (ts.isArrayTypeNode(t)) {
    checkArray(s, path, out);
    return compare(t.elementType, (s.items as Schema) ?? {}, `${path}[]`, out);
  }
  if (ts.isTupleTypeNode(t)) {
    checkArray(s, path, out);
    if (s.minItems !== t.elements.length || s.maxItems !== t.elements.length) out.push(`${path}: tuple of ${t.elements.length} but schema allows ${String(s.minItems)}..${String(s.maxItems)}`);
    for (const e of t.elements) compare(e as ts.TypeNode, (s.items as Schema) ?? {}, `${path}[]`, out);
    return;
  }
  if (ts.isUnionTypeNode(t)) {
    const lits = t.types.filter((x) => ts.isLiteralTypeNode(x) && !(x.literal.kind === ts.SyntaxKind.NullKeyword)) as ts.LiteralTypeNode[];
    const hasNull = t.types.some((x) => ts.isLiteralTypeNode(x) && x.literal.kind === ts.SyntaxKind.NullKeyword);
    if (lits.length === t.types.length) {
      const values = lits.map((l) => JSON.parse(l.literal.getText(source).replace(/'/g, '"')));
      if (JSON.stringify([...values].sort()) !== JSON.stringify([...((s.enum as unknown[]) ?? [])].sort())) out.push(`${path}: enum ${JSON.stringify(values)} vs ${JSON.stringify(s.enum)}`);
      return;
    }
    const others = t.types.filter((x) => !(ts.isLiteralTypeNode(x) && x.literal.kind === ts.SyntaxKind.NullKeyword));
    if (hasNull && others.length === 1) {
      const types = ([] as unknown[]).concat(s.type ?? []);
      if (!types.includes('null')) out.push(`${path}: nullable in TS, not in schema`);
      const rest = types.filter((x) => x !== 'null');
      return compare(others[0], { ...s, type: rest.length === 1 ? rest[0] : rest }, path, out);
    }
    return void out.push(`${path}: union not supported by the sync check`);
  }
  if (ts.isLiteralTypeNode(t)) {
    const v = JSON.parse(t.literal.getText(source).replace(/'/g, '"'));
    if (s.const !== v) out.push(`${path}: literal ${JSON.stringify(v)} vs const ${JSON.stringify(s.const)}`);
    return;
  }
  const kind = t.kind;
  const type = s.type;
  if (kind === ts.SyntaxKind.NumberKeyword && type !== 'number' && type !== 'integer') out.push(`${path}: number vs ${String(type)}`);
  if (kind === ts.SyntaxKind.StringKeyword && type !== 'string') out.push(`${path}: string vs ${String(type)}`);
  if (kind === ts.SyntaxKind.BooleanKeyword && type !== 'boolean') out.push(`${path}: boolean vs ${String(type)}`);
}

function checkArray(s: Schema, path: string, out: string[]): void {
  if (deref(s).type !== 'array') out.push(`${path}: array in TS, ${String(deref(s).type)} in schema`);
}

function compareMembers(members: ts.NodeArray<ts.TypeElement>, s: Schema, path: string, out: string[]): void {
  if (s.type !== 'object') return void out.push(`${path}: object in TS, ${String(s.type)} in schema`);
  if (s.additionalProperties !== false) out.push(`${path}: schema must forbid additional properties`);
  const props = (s.properties ?? {}) as Record<string, Schema>;
  const required = new Set((s.required as string[]) ?? []);
  const names = new Set<string>();
  for (const m of members) {
    if (!ts.isPropertySignature(m) || !m.type) continue;
    const name = m.name.getText(source);
    names.add(name);
    if (!props[name]) {
      out.push(`${path}.${name}: in TS, missing from the schema`);
      continue;
    }
    if (!m.questionToken !== required.has(name)) out.push(`${path}.${name}: ${m.questionToken ? 'optional' : 'required'} in TS but not in the schema`);
    compare(m.type, props[name], `${path}.${name}`, out);
  }
  for (const name of Object.keys(props)) if (!names.has(name)) out.push(`${path}.${name}: in the schema, missing from TS`);
}

describe('schema/blend-v1.schema.json and src/format/types.ts', () => {
  test('describe the same document', () => {
    const out: string[] = [];
    const root = decls.get('BlendDocumentV1')!;
    expect(root).toBeDefined();
    compare(ts.factory.createTypeReferenceNode('BlendDocumentV1'), schema, '$', out);
    expect(out).toEqual([]);
  });

  test('the check itself notices a drift (a property the schema lacks)', () => {
    const out: string[] = [];
    const broken = JSON.parse(JSON.stringify(schema));
    delete broken.$defs.WorkV1.properties.travel;
    const saved = schema.$defs;
    schema.$defs = broken.$defs;
    try {
      compare(ts.factory.createTypeReferenceNode('BlendDocumentV1'), broken, '$', out);
    } finally {
      schema.$defs = saved;
    }
    expect(out.some((m) => m.includes('travel'))).toBe(true);
  });
});
