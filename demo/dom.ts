// Small DOM helpers shared by the demo's views.

export const SVG_NS = 'http://www.w3.org/2000/svg';

/** An SVG element with attributes. */
export function svgEl<K extends keyof SVGElementTagNameMap>(name: K, attrs: Record<string, string | number> = {}): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

/** An HTML element with a class and text. */
export function htmlEl<K extends keyof HTMLElementTagNameMap>(name: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(name);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** The element with this id, typed; throws if the page lacks it (a bug in index.html). */
export function byId<T extends HTMLElement | SVGElement = HTMLElement>(id: string): T {
  const e = document.getElementById(id);
  if (!e) throw new Error(`demo: no element #${id}`);
  return e as unknown as T;
}

/** A number for an attribute: at most 3 decimals. */
export const fmt = (v: number): string => String(Math.round(v * 1000) / 1000);

/** A work figure for a table: 4 significant digits, plain notation for ordinary sizes. */
export function fmtWork(v: number): string {
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a < 1e-4) return '≈ 0';
  if (a >= 1e5 || a < 1e-3) return v.toExponential(2);
  return String(Number(v.toPrecision(4)));
}
