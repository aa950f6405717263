// Recipe: a GSAP tween animates a progress value, pathAt turns it into the path's d.
import { gsap } from 'gsap';
import { pathAt, type BlendDocument } from 'shapeblend/player';

/**
 * Morphs `path` into the second shape while the pointer is over `hoverTarget` (its <svg> by
 * default) and back when it leaves. Returns the paused tween: play(), reverse(), progress(p).
 */
export function morphOnHover(path: SVGPathElement, doc: BlendDocument, hoverTarget: Element = path.ownerSVGElement ?? path): gsap.core.Tween {
  const state = { t: 0 };
  const draw = () => path.setAttribute('d', pathAt(doc, state.t));
  draw();
  const tween = gsap.to(state, { t: 1, duration: 0.6, ease: 'power2.inOut', paused: true, onUpdate: draw });
  hoverTarget.addEventListener('pointerenter', () => tween.play());
  hoverTarget.addEventListener('pointerleave', () => tween.reverse());
  return tween;
}
