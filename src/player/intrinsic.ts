// shapeblend/player/intrinsic: the intrinsic vertex path (SG93) as an opt-in module of the
// player. The function lives in src/motion, a dependency-free leaf that the core's frame
// evaluation shares, so analysis and drawing compute frames the same way.

export { intrinsic } from '../motion/intrinsic.js';
