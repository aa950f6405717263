// Recipe: a Svelte 5 Tween animates a progress value, pathAt turns it into the path's d (plain TypeScript).
import { cubicInOut } from 'svelte/easing';
import { Tween } from 'svelte/motion';
import { toStore } from 'svelte/store';
import { pathAt, type BlendDocument } from 'shapeblend/player';

/** Each click on `clickTarget` (the path's <svg> by default) morphs `path` to the other shape. */
export function morphOnClick(path: SVGPathElement, doc: BlendDocument, clickTarget: Element = path.ownerSVGElement ?? path) {
  const tween = new Tween(0, { duration: 600, easing: cubicInOut });
  // toStore turns the tween's reactive value into a store this plain module can subscribe to.
  const stop = toStore(() => tween.current).subscribe((t) => path.setAttribute('d', pathAt(doc, t)));
  const toggle = () => tween.set(tween.target < 0.5 ? 1 : 0);
  clickTarget.addEventListener('click', toggle);
  return {
    tween,
    toggle,
    destroy() {
      clickTarget.removeEventListener('click', toggle);
      stop();
    },
  };
}
