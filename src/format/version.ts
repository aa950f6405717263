// Identity of the blend document format.

/** The `format` field of every blend document. */
export const FORMAT_NAME = 'shapeblend';

/**
 * The format version: an integer raised only on breaking changes. Readers reject documents
 * of a version they do not know.
 */
export const FORMAT_VERSION = 1;

/** The `format` field of a sequence of blends (blendSequence): one document per step. */
export const SEQUENCE_FORMAT_NAME = 'shapeblend-sequence';

/** The sequence format's version (raised, like FORMAT_VERSION, only on breaking changes). */
export const SEQUENCE_FORMAT_VERSION = 1;
