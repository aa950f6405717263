// A morph imported as a module: the bundle gets its document and the 2 KB player, not the core.
import { createPlayer } from 'shapeblend/player';
import heartToStar from '../icon-morphs/icons/heart.svg?to=../icon-morphs/icons/star-fill.svg&morph';

export function playHeartToStar(path: SVGPathElement) {
  return createPlayer(heartToStar, path, { duration: 800, easing: 'easeInOut' });
}
