// Identity of the blend document format.

/** The `format` field of every blend document. */
export const FORMAT_NAME = 'shapeblend';

/**
 * The format version: an integer raised only on breaking changes. Readers reject documents
 * of a version they do not know.
 */
export const FORMAT_VERSION = 1;
