// SVG as icon sets ship it, made plain before reading: resvg's usvg (through the optional
// dependency @resvg/resvg-js) applies CSS (<style> classes), expands <use> and <symbol>, turns
// text into paths and resolves currentColor, and writes back an SVG of plain paths and groups.

/** The part of @resvg/resvg-js used here (typed locally: it is an optional dependency). */
interface ResvgModule {
  Resvg: new (svg: string, options?: Record<string, unknown>) => { toString(): string };
}

let cached: Promise<ResvgModule | null> | undefined;

/** @resvg/resvg-js, or null when it is not installed (or has no binary for this platform). */
function loadResvg(): Promise<ResvgModule | null> {
  const name = '@resvg/resvg-js'; // optional dependency: resolved at run time only
  cached ??= import(name).then(
    (mod: Partial<ResvgModule> & { default?: Partial<ResvgModule> }) => {
      const Resvg = mod.Resvg ?? mod.default?.Resvg;
      return Resvg ? { Resvg } : null;
    },
    () => null,
  );
  return cached;
}

/**
 * The document normalised by usvg, or null when resvg is not available or refuses the text
 * (the caller then keeps its own reading, with its own precise error). usvg computes in 32-bit
 * floats: coordinates keep about 7 significant digits, so plain files are read without it.
 */
export async function normalizeSvg(text: string): Promise<string | null> {
  const resvg = await loadResvg();
  if (!resvg) return null;
  try {
    return new resvg.Resvg(text, { font: { loadSystemFonts: true } }).toString();
  } catch {
    return null;
  }
}
