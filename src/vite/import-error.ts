// The error a morph import fails with: which module imported what, which file or option is at
// fault, and why, in one message (Vite shows it in its overlay and the build log; Rollup prints it).

/**
 * Stable codes of ShapeblendImportError: the CLI's input codes (`file-unreadable`, `xml`,
 * `svg-no-shapes`, `svg-id-not-found`, `font-parse`, `font-no-glyph`, `svg-path-syntax`, …,
 * `paint-mismatch`, `blend`, and for texts `text-empty`, `text-too-long`, `text-no-glyph`), the core's option codes (`unknown-option`, `bad-option`) and the
 * plugin's own: `morph-no-target`, `morph-two-targets`, `morph-bad-query` (the import's query),
 * `font-no-glyph` (a font named without a glyph), `text-spec` (a quoted text that does not read:
 * an unknown escape, no closing quote), `outside-include` (a file outside the folders the
 * plugin may read, links resolved), `fs-deny` (a file Vite's server.fs.deny matches),
 * `input-not-regular` (a device, FIFO, socket or folder), `input-too-large` (past the input size limit),
 * `costly-query` (a dev URL that no module imports asks for costlier options than the plugin
 * allows it), `morph-timeout` (loading and blending took longer than `timeout`), `morph-memory`
 * (the blend's worker thread passed its heap limit).
 */
export type ShapeblendImportErrorCode = string;

/** A morph import that cannot be built. */
export class ShapeblendImportError extends Error {
  readonly code: ShapeblendImportErrorCode;
  /** The module that imports the morph (absolute), when known. */
  readonly importer: string | null;
  /** The input file at fault (absolute), if one is. */
  readonly file: string | null;
  /** The option at fault as the user wrote it: a query key (`stretch`) or `options.stretch` of the plugin's configuration. */
  readonly option: string | null;

  constructor(code: ShapeblendImportErrorCode, message: string, at: { importer: string | null; file: string | null; option: string | null }, options?: ErrorOptions) {
    super(message, options);
    this.name = 'ShapeblendImportError';
    this.code = code;
    this.importer = at.importer;
    this.file = at.file;
    this.option = at.option;
  }
}
