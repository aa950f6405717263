// Recipe: anime.js animates a progress value, pathAt turns it into the path's d.
import { animate, type AnimationParams, type JSAnimation } from 'animejs';
import { pathAt, type BlendDocument } from 'shapeblend/player';

/**
 * Morphs `path` from the first shape into the second. `params` are anime.js's own (duration,
 * ease, loop, alternate, autoplay, …). Returns the animation: play(), reverse(), seek(ms).
 */
export function morphWithAnime(path: SVGPathElement, doc: BlendDocument, params: AnimationParams = {}): JSAnimation {
  // A modifier sees every value anime.js computes, t = 0 included (onRender and onUpdate skip
  // the frame where a seek or reverse() comes back to the start).
  const draw = (t: number) => {
    path.setAttribute('d', pathAt(doc, t));
    return t;
  };
  draw(0);
  return animate({ t: 0 }, { t: { to: 1, modifier: draw }, duration: 800, ease: 'inOutQuad', ...params });
}
