// shapeblend/element: the <shape-blend> custom element. Side-effect free: importing it defines
// nothing (and works on a server, where there is no customElements); call defineShapeBlend(), or
// import shapeblend/element/define, which does.

import { ShapeBlendElement } from './shape-blend-element.js';

export { ShapeBlendElement, type ShapeBlendLoadDetail } from './shape-blend-element.js';
export { ShapeBlendElementError, type ShapeBlendElementErrorCode } from './element-error.js';
export { FormatError } from '../player/index.js';
export type { BlendData, ReducedMotion } from '../player/attach-blend.js';
export type { BlendDocument, BlendDocumentJson, Player } from '../player/index.js';

declare global {
  interface HTMLElementTagNameMap {
    'shape-blend': ShapeBlendElement;
  }
}

/**
 * Registers the element as `name` (a valid custom element name, default 'shape-blend') unless
 * that name is taken already, and returns the class registered under it. Where there is no
 * customElements registry (a server, a worker) it does nothing and returns undefined.
 */
export function defineShapeBlend(name = 'shape-blend'): CustomElementConstructor | undefined {
  const registry = globalThis.customElements;
  if (!registry || typeof HTMLElement === 'undefined') return undefined;
  const existing = registry.get(name);
  if (existing) return existing;
  // A class can be registered under one name only: a second name gets a subclass of its own.
  try {
    registry.define(name, ShapeBlendElement);
    return ShapeBlendElement;
  } catch {
    // Taken under another name (or the name is invalid, which the second define throws for).
    const cls = class extends ShapeBlendElement {};
    registry.define(name, cls);
    return cls;
  }
}
