// The end-to-end page: every golden document (filled and stroked) at a fixed progress (?p=, default 0.37) as a React
// <ShapeBlend> (svg and canvas) and a Vue ShapeBlend (svg and canvas) side by side, plus one
// playing React instance. Sets window.__ready when everything has drawn.
import { createRoot } from 'react-dom/client';
import { createApp, h } from 'vue';
import type { BlendDocument } from '../../src/player/index.js';
import { intrinsic } from '../../src/player/intrinsic.js';
import { ShapeBlend } from '../../src/react/index.js';
import { ShapeBlend as VueShapeBlend } from '../../src/vue/index.js';
import glyphBD from '../fixtures/format/v1/glyph-B-to-D.json' with { type: 'json' };
import glyphO from '../fixtures/format/v1/glyph-o.json' with { type: 'json' };
import iconLock from '../fixtures/format/v1/icon-lock.json' with { type: 'json' };
import openWave from '../fixtures/format/v1/open-wave.json' with { type: 'json' };
import squareCircle from '../fixtures/format/v1/square-to-circle.json' with { type: 'json' };
import strokeXCheck from '../fixtures/format/v1/stroke-x-to-check.json' with { type: 'json' };

declare global {
  interface Window {
    __ready?: boolean;
    __progress?: number;
    __ended?: number;
  }
}

const docs = { 'glyph-B-to-D': glyphBD, 'glyph-o': glyphO, 'icon-lock': iconLock, 'open-wave': openWave, 'square-to-circle': squareCircle, 'stroke-x-to-check': strokeXCheck } as unknown as Record<string, BlendDocument>;
const P = Number(new URLSearchParams(location.search).get('p') ?? '0.37');
const SIZE = 160;
const rows = document.getElementById('rows')!;

function cell(row: HTMLElement): HTMLElement {
  const c = document.createElement('div');
  c.className = 'cell';
  row.appendChild(c);
  return c;
}

for (const [name, doc] of Object.entries(docs)) {
  const row = document.createElement('div');
  row.className = 'row';
  row.dataset.doc = name;
  const label = document.createElement('div');
  label.className = 'label';
  label.textContent = name;
  row.appendChild(label);
  rows.appendChild(row);
  // A stroke document is stroked (in currentColor, black here) and never filled: `fill` does not apply.
  const common = { progress: P, width: SIZE, height: SIZE, fill: '#000', intrinsic } as const;
  createRoot(cell(row)).render(<ShapeBlend data={doc} {...common} role="img" aria-label={`${name} (React svg)`} data-kind="react-svg" />);
  createApp({ render: () => h(VueShapeBlend, { data: doc, ...common, role: 'img', 'aria-label': `${name} (Vue svg)`, 'data-kind': 'vue-svg' }) }).mount(cell(row));
  createRoot(cell(row)).render(<ShapeBlend data={doc} {...common} renderer="canvas" role="img" aria-label={`${name} (React canvas)`} data-kind="react-canvas" />);
  createApp({ render: () => h(VueShapeBlend, { data: doc, ...common, renderer: 'canvas', role: 'img', 'aria-label': `${name} (Vue canvas)`, 'data-kind': 'vue-canvas' }) }).mount(cell(row));
}

// One playing instance (looping, alternating) to show that animation runs in a real browser.
const playRow = document.createElement('div');
playRow.className = 'row';
playRow.innerHTML = '<div class="label">playing</div>';
rows.appendChild(playRow);
createRoot(cell(playRow)).render(
  <ShapeBlend data={docs['glyph-B-to-D']} duration={800} loop alternate reducedMotion={false} width={SIZE} height={SIZE} data-kind="react-playing" onFrame={(t) => (window.__progress = t)} onEnd={() => (window.__ended = (window.__ended ?? 0) + 1)} />,
);

requestAnimationFrame(() => requestAnimationFrame(() => (window.__ready = true)));
