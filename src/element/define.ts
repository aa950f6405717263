// shapeblend/element/define: importing it registers <shape-blend> in a browser (once; a name
// already taken is left alone) and does nothing on a server. The one module of the package with
// a side effect, so the package's "sideEffects" names it.

import { defineShapeBlend } from './index.js';

defineShapeBlend();

export { ShapeBlendElement, defineShapeBlend } from './index.js';
