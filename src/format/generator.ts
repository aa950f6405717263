// The `generator` field written into documents. Kept equal to package.json's version by
// test/format/generator.test.ts.

/** Package name and version that writes documents. */
export const GENERATOR = 'shapeblend 0.1.0';
