// shapeblend/player/fast: `pathAtFast`, pathAt's text written as bytes. The same SVG path data
// as the player's pathAt, byte for byte (test/player/path-at-fast.test.ts), about 4× faster in
// Node 20 and 1.6–1.9× in Chromium (bench/player.bench.ts). An entry of its own because the
// writer would take the player over its 2 KB budget (2,252 bytes as its pathAt); for servers,
// build steps and pages that write many SVG frames. Bundlers share its drawing code with the
// player's, so using both costs the writer's few hundred bytes once.

export { pathAtFast } from './path-at-fast.js';
