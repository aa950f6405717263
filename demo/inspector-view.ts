// The "Inspector" view: both ends of a blend as equalised B-splines with lines between
// corresponding knots, and the correspondence lattice of the largest contour pair with the
// least-work path through it.

import type { BlendInsight, LatticeInsight } from './blend-insight.js';
import { heatColour, heatScale, linkColour } from './colours.js';
import { byId, fmt, fmtWork, svgEl } from './dom.js';
import type { BlendPair } from './pairs.js';
import { pathAt } from '../src/player/index.js';
import { intrinsic } from '../src/player/intrinsic.js';

interface Hover {
  readonly i: number;
  readonly j: number;
}

export interface Inspector {
  /** Draws the views for a blend (cheap to call again with the same insight: it is skipped). */
  show(pair: BlendPair, insight: BlendInsight): void;
  /** Redraws at the current size (after the view becomes visible or the window is resized). */
  redraw(): void;
}

/** Binds the inspector to #corr-svg, #lattice and their captions. */
export function createInspector(): Inspector {
  const svg = byId<SVGSVGElement>('corr-svg');
  const canvas = byId<HTMLCanvasElement>('lattice');
  const corrCaption = byId('corr-caption');
  const latCaption = byId('lattice-caption');
  const layers = byId<HTMLFormElement>('insp-layers');
  let current: { pair: BlendPair; insight: BlendInsight } | null = null;
  let hover: Hover | null = null;
  let marker: SVGGElement | null = null;
  let geometry: { left: number; top: number; cell: number } | null = null;

  layers.addEventListener('change', (e) => {
    const input = e.target as HTMLInputElement;
    svg.classList.toggle(`hide-${input.name}`, !input.checked);
  });

  const drawCorrespondence = () => {
    if (!current) return;
    const { pair, insight } = current;
    const doc = insight.doc;
    const [vx, vy, vw, vh] = pair.viewBox;
    svg.setAttribute('viewBox', `${vx} ${vy} ${vw} ${vh}`);
    svg.replaceChildren();
    const unit = vw / 560; // user units per CSS pixel, about
    if (pair.baseline !== undefined) svg.append(svgEl('line', { class: 'baseline', x1: vx, x2: vx + vw, y1: pair.baseline, y2: pair.baseline }));
    svg.append(
      svgEl('path', { class: 'end-fill from', d: pathAt(doc, 0, { intrinsic }), 'fill-rule': doc.fillRule }),
      svgEl('path', { class: 'end-fill to', d: pathAt(doc, 1, { intrinsic }), 'fill-rule': doc.fillRule }),
    );
    const polygons = svgEl('g', { class: 'polygon' });
    const links = svgEl('g', { class: 'links' });
    const knots = svgEl('g', { class: 'knots' });
    let linkCount = 0;
    doc.contours.forEach((c, k) => {
      for (const [end, s] of [['from', c.from], ['to', c.to]] as const) {
        const pts: string[] = [];
        for (let i = 0; i + 1 < s.points.length; i += 2) pts.push(`${fmt(s.points[i])},${fmt(s.points[i + 1])}`);
        polygons.append(svgEl('polyline', { class: end, points: pts.join(' ') }));
      }
      const l = insight.links[k];
      const n = l.from.length / 2;
      linkCount += n;
      const lattice = insight.lattice?.pair === k;
      for (let i = 0; i < n; i++) {
        const colour = linkColour(i, n);
        links.append(svgEl('line', {
          x1: fmt(l.from[2 * i]), y1: fmt(l.from[2 * i + 1]), x2: fmt(l.to[2 * i]), y2: fmt(l.to[2 * i + 1]),
          stroke: colour, class: lattice ? 'main' : '',
        }));
        knots.append(
          svgEl('circle', { class: 'from', cx: fmt(l.from[2 * i]), cy: fmt(l.from[2 * i + 1]), r: fmt(2.2 * unit), fill: colour }),
          svgEl('circle', { class: 'to', cx: fmt(l.to[2 * i]), cy: fmt(l.to[2 * i + 1]), r: fmt(2.2 * unit), fill: colour }),
        );
      }
    });
    marker = svgEl('g', { class: 'hover-marker' });
    svg.append(polygons, links, knots, marker);
    const pairs = doc.contours.length;
    corrCaption.textContent =
      `${pairs} contour pair${pairs === 1 ? '' : 's'}, ${linkCount} corresponding knots ` +
      `(${doc.contours.map((c) => c.from.points.length / 2).join(' + ')} control points per end). ` +
      'Blue: start, orange: end; the knot lines of the lattice’s pair are drawn thicker.';
    drawMarker();
  };

  const drawMarker = () => {
    if (!marker || !current) return;
    marker.replaceChildren();
    const L = current.insight.lattice;
    if (!L || !hover) return;
    const unit = current.pair.viewBox[2] / 560;
    const a = [L.rowPoints[2 * hover.i], L.rowPoints[2 * hover.i + 1]];
    const b = [L.colPoints[2 * hover.j], L.colPoints[2 * hover.j + 1]];
    marker.append(
      svgEl('line', { x1: fmt(a[0]), y1: fmt(a[1]), x2: fmt(b[0]), y2: fmt(b[1]) }),
      svgEl('circle', { class: 'from', cx: fmt(a[0]), cy: fmt(a[1]), r: fmt(6 * unit) }),
      svgEl('circle', { class: 'to', cx: fmt(b[0]), cy: fmt(b[1]), r: fmt(6 * unit) }),
    );
  };

  const drawLattice = () => {
    const L = current?.insight.lattice ?? null;
    const ctx = canvas.getContext('2d');
    if (!ctx) return;
    const wrap = canvas.parentElement!;
    const cssW = Math.max(200, Math.floor(wrap.clientWidth || 560));
    const left = 46, top = 34, right = 12, bottom = 12;
    const rows = L ? L.rows : 1;
    const cols = L ? L.cols : 1;
    const cell = Math.max(1, Math.min((cssW - left - right) / cols, (640 - top - bottom) / rows));
    const cssH = Math.ceil(top + bottom + rows * cell);
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.round(cssW * dpr);
    canvas.height = Math.round(cssH * dpr);
    canvas.style.width = `${cssW}px`;
    canvas.style.height = `${cssH}px`;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, cssW, cssH);
    geometry = { left, top, cell };
    if (!L) {
      ctx.fillStyle = '#667085';
      ctx.font = '13px system-ui, sans-serif';
      // Words are blended by one search per letter pair (text-insight.ts keeps no lattice).
      ctx.fillText(current?.insight.doc.text
        ? 'A text blend is one least-work search per letter pair: its lattices are not kept.'
        : 'No contour pair with both ends (every contour grows from or shrinks to a point).', 10, 24);
      latCaption.textContent = '';
      return;
    }
    const scale = heatScale(L.heat);
    for (let i = 0; i < L.rows; i++) {
      for (let j = 0; j < L.cols; j++) {
        ctx.fillStyle = heatColour(scale(L.heat[i * L.cols + j]));
        ctx.fillRect(left + j * cell, top + i * cell, Math.ceil(cell), Math.ceil(cell));
      }
    }
    if (cell >= 5) {
      ctx.strokeStyle = 'rgba(29, 36, 51, 0.12)';
      ctx.lineWidth = 1;
      ctx.beginPath();
      for (let i = 0; i <= L.rows; i++) {
        ctx.moveTo(left, top + i * cell);
        ctx.lineTo(left + L.cols * cell, top + i * cell);
      }
      for (let j = 0; j <= L.cols; j++) {
        ctx.moveTo(left + j * cell, top);
        ctx.lineTo(left + j * cell, top + L.rows * cell);
      }
      ctx.stroke();
    }
    ctx.strokeStyle = 'rgba(29, 36, 51, 0.5)';
    ctx.strokeRect(left, top, L.cols * cell, L.rows * cell);
    // Axes: corners (C0 knots) as red ticks, knot numbers every few nodes.
    ctx.fillStyle = '#e02424';
    L.rowCorner.forEach((c, i) => c && ctx.fillRect(left - 7, top + i * cell - 2, 5, 4));
    L.colCorner.forEach((c, j) => c && ctx.fillRect(left + j * cell - 2, top - 7, 4, 5));
    ctx.fillStyle = '#667085';
    ctx.font = '10px system-ui, sans-serif';
    // Label every k-th knot, k a round number leaving at least 24 px between labels.
    const every = (px: number) => {
      const k = Math.ceil(24 / px);
      return k <= 1 ? 1 : k <= 2 ? 2 : k <= 5 ? 5 : Math.ceil(k / 5) * 5;
    };
    const rowStep = every(cell);
    const colStep = every(cell);
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (let i = 0; i <= L.rows; i += rowStep) ctx.fillText(String(knotIndex(L.startA, i, L.rows, L.closed)), left - 10, top + i * cell);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    for (let j = 0; j <= L.cols; j += colStep) ctx.fillText(String(knotIndex(L.startB, j, L.cols, L.closed)), left + j * cell, top - 9);
    ctx.textAlign = 'left';
    ctx.fillStyle = '#2746a6';
    ctx.fillText('rows: knots of the start contour ↓', 4, 12);
    ctx.textAlign = 'right';
    ctx.fillStyle = '#b45309';
    ctx.fillText('columns: knots of the end contour →', cssW - right, 12);
    // The least-work path, with a white halo so it reads on dark cells.
    const trace = () => {
      ctx.beginPath();
      L.nodes.forEach(([i, j], k) => (k ? ctx.lineTo(left + j * cell, top + i * cell) : ctx.moveTo(left + j * cell, top + i * cell)));
    };
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    trace();
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.9)';
    ctx.lineWidth = Math.min(7, Math.max(4.5, cell * 0.5));
    ctx.stroke();
    trace();
    ctx.strokeStyle = '#111827';
    ctx.lineWidth = Math.min(3.5, Math.max(2.2, cell * 0.25));
    ctx.stroke();
    if (cell >= 6) {
      ctx.fillStyle = '#111827';
      for (const [i, j] of L.nodes) {
        ctx.beginPath();
        ctx.arc(left + j * cell, top + i * cell, Math.min(3, cell * 0.22), 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    if (hover) {
      ctx.strokeStyle = '#12a150';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(left + hover.j * cell, top + hover.i * cell, 6, 0, 2 * Math.PI);
      ctx.stroke();
    }
    latCaption.textContent = latticeCaption(L, current!.insight);
  };

  canvas.addEventListener('mousemove', (e) => {
    const L = current?.insight.lattice;
    if (!L || !geometry) return;
    const r = canvas.getBoundingClientRect();
    const x = e.clientX - r.left;
    const y = e.clientY - r.top;
    const { left, top, cell } = geometry;
    // The nearest node of the path, if the pointer is near the path; else the nearest node.
    let best: Hover | null = null;
    let bestD = Infinity;
    for (const [i, j] of L.nodes) {
      const d = Math.hypot(left + j * cell - x, top + i * cell - y);
      if (d < bestD) {
        bestD = d;
        best = { i, j };
      }
    }
    if (bestD > 14) {
      const i = Math.round((y - top) / cell);
      const j = Math.round((x - left) / cell);
      best = i >= 0 && i <= L.rows && j >= 0 && j <= L.cols ? { i, j } : null;
    }
    if (best?.i === hover?.i && best?.j === hover?.j) return;
    hover = best;
    drawLattice();
    drawMarker();
  });
  canvas.addEventListener('mouseleave', () => {
    hover = null;
    drawLattice();
    drawMarker();
  });

  return {
    show(pair, insight) {
      if (current && current.insight === insight && current.pair === pair) return;
      current = { pair, insight };
      hover = null;
      drawCorrespondence();
      drawLattice();
    },
    redraw() {
      drawLattice();
    },
  };
}

function knotIndex(start: number, k: number, n: number, closed: boolean): number {
  return closed ? (start + k) % n : k;
}

function latticeCaption(L: LatticeInsight, insight: BlendInsight): string {
  const pairWork = insight.doc.contours[L.pair].work.total;
  const same = Math.abs(pairWork - L.work.total) <= 1e-4 * Math.max(1, Math.abs(pairWork));
  let diag = 0, collapse = 0, runs = 0;
  for (let k = 1; k < L.nodes.length; k++) {
    const di = L.nodes[k][0] - L.nodes[k - 1][0];
    const dj = L.nodes[k][1] - L.nodes[k - 1][1];
    if (di === 1 && dj === 1) diag++;
    else if (di === 0 || dj === 0) collapse++;
    else runs++;
  }
  const starts = L.closed ? `, closed: rows start at knot ${L.startA}, columns at knot ${L.startB}` : ', open';
  return `Contour pair ${L.pair}: ${L.rows} × ${L.cols} spans${starts}. Path: ${diag} span↔span, ${collapse} collapsing and ${runs} one-to-many steps; ` +
    `work ${fmtWork(L.work.total)} ${same ? '(= the pair’s work in the document)' : `(document: ${fmtWork(pairWork)})`}. ` +
    `The search tried ${L.stats.starts} start${L.stats.starts === 1 ? '' : 's'}, ${L.stats.pruned} pruned by the bound, ${L.stats.nodes} nodes relaxed.`;
}
