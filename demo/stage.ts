// The blend view's stage: the player (shapeblend/player) drawing the blend into an SVG <path> or
// a canvas, with play / pause / reverse / scrub, linear or intrinsic vertex paths, and a strip of
// frames at t = 0, 1/6, …, 1.

import { createPlayer, drawAt, pathAt, type Player } from '../src/player/index.js';
import { intrinsic } from '../src/player/intrinsic.js';
import type { BlendDocumentV1 } from '../src/format/types.js';
import type { VertexPathOptions } from '../src/player/vertex-path.js';
import { byId, fmt, htmlEl, svgEl } from './dom.js';
import type { BlendPair } from './pairs.js';

export type Renderer = 'svg' | 'canvas';
export type VertexPath = 'linear' | 'intrinsic';

/** Playback settings of the stage. */
export interface StageSettings {
  readonly path: VertexPath;
  readonly renderer: Renderer;
  readonly easing: 'linear' | 'easeInOut';
  readonly duration: number;
  readonly ghosts: boolean;
}

export interface Stage {
  /** Shows a new blend, keeping the time and the playing state. */
  show(pair: BlendPair, doc: BlendDocumentV1): void;
  /** Applies new settings, keeping the time and the playing state. */
  configure(s: StageSettings): void;
  play(): void;
  pause(): void;
  reverse(): void;
  /** Shows timeline progress p ∈ [0, 1] (before easing) and pauses. */
  seek(p: number): void;
  readonly playing: boolean;
}

/**
 * The player's vertex-path options for a setting (the intrinsic module is passed in). 'linear'
 * draws the document as it is recorded, as its JSON download plays: straight-line paths, except
 * a contour the quality guard put on the intrinsic path (its linear in-betweens cross). Forcing
 * such a contour linear would show the very frames the guard avoided.
 */
export function vertexPathOptions(path: VertexPath): VertexPathOptions {
  return path === 'intrinsic' ? { path: 'intrinsic', intrinsic } : { intrinsic };
}

/** A stroke document's width at t: (1 − t)·w₀ + t·w₁. */
export function strokeWidthAt(doc: BlendDocumentV1, t: number): number {
  const [a, b] = doc.stroke?.width ?? [0, 0];
  return (1 - t) * a + t * b;
}

/** SVG paint attributes of a frame: the fill rule, or a stroke document's width, caps and joins. */
export function paintAttributes(doc: BlendDocumentV1, t: number): Record<string, string> {
  if (!doc.stroke) return { 'fill-rule': doc.fillRule };
  return { 'stroke-width': fmt(strokeWidthAt(doc, t)), 'stroke-linecap': doc.stroke.cap, 'stroke-linejoin': doc.stroke.join };
}

/** Number of frames in the strip under the stage. */
const STRIP_FRAMES = 7;

/**
 * Binds the stage to the page's elements (#stage-svg, #stage-canvas, #stage-path, #scrub, …).
 * @param onState - called when playing starts or stops, to update the buttons
 */
export function createStage(initial: StageSettings, onState: (playing: boolean) => void): Stage {
  const svg = byId<SVGSVGElement>('stage-svg');
  const canvas = byId<HTMLCanvasElement>('stage-canvas');
  const morph = byId<SVGPathElement>('stage-path');
  const ghostFrom = byId<SVGPathElement>('ghost-from');
  const ghostTo = byId<SVGPathElement>('ghost-to');
  const baseline = byId<SVGLineElement>('stage-baseline');
  const scrub = byId<HTMLInputElement>('scrub');
  const readout = byId('t-readout');
  const strip = byId('strip');
  const box = byId('stage');

  let settings = initial;
  let pair: BlendPair | null = null;
  let doc: BlendDocumentV1 | null = null;
  let player: Player | null = null;
  let ghostPaths: [Path2D, Path2D] | null = null;
  let lastT = 0;

  const ctx = canvas.getContext('2d');

  /**
   * Canvas backing store at the device's pixel ratio, as large as the box holds at the viewBox's
   * shape (a square for outlines, wider for words); returns its width and height in pixels.
   */
  const sizeCanvas = (): [number, number] => {
    const r = box.getBoundingClientRect();
    const [, , vw, vh] = pair?.viewBox ?? [0, 0, 1, 1];
    const fit = Math.min(r.width / vw, r.height / vh);
    const w = Math.max(1, Math.round(vw * fit));
    const h = Math.max(1, Math.round(vh * fit));
    const dpr = window.devicePixelRatio || 1;
    const pw = Math.round(w * dpr);
    const ph = Math.round(h * dpr);
    if (canvas.width !== pw || canvas.height !== ph) {
      canvas.width = pw;
      canvas.height = ph;
    }
    canvas.style.width = `${w}px`;
    canvas.style.height = `${h}px`;
    return [pw, ph];
  };

  const drawCanvas = (t: number) => {
    if (!ctx || !doc || !pair) return;
    const [px, py] = sizeCanvas();
    const [vx, vy, vw] = pair.viewBox;
    const k = px / vw;
    const unit = (vw / px) * (window.devicePixelRatio || 1); // user units per CSS pixel
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, px, py);
    ctx.setTransform(k, 0, 0, k, -vx * k, -vy * k);
    if (pair.baseline !== undefined) {
      ctx.strokeStyle = '#d5dae5';
      ctx.lineWidth = unit * 1.5;
      ctx.beginPath();
      ctx.moveTo(vx, pair.baseline);
      ctx.lineTo(vx + vw, pair.baseline);
      ctx.stroke();
    }
    if (settings.ghosts && ghostPaths) {
      ctx.lineWidth = unit * 1.5;
      ctx.setLineDash([6 * unit, 4 * unit]);
      ctx.strokeStyle = 'rgba(39, 70, 166, 0.45)';
      ctx.stroke(ghostPaths[0]);
      ctx.strokeStyle = 'rgba(217, 101, 11, 0.5)';
      ctx.stroke(ghostPaths[1]);
      ctx.setLineDash([]);
    }
    ctx.beginPath();
    drawAt(ctx, doc, t, vertexPathOptions(settings.path));
    if (doc.stroke) {
      // A stroke document: its centre lines stroked at the frame's width, never filled.
      ctx.lineWidth = strokeWidthAt(doc, t);
      ctx.lineCap = doc.stroke.cap;
      ctx.lineJoin = doc.stroke.join;
      ctx.strokeStyle = 'rgba(29, 36, 51, 0.88)';
      ctx.stroke();
    } else {
      ctx.fillStyle = 'rgba(29, 36, 51, 0.88)';
      ctx.fill(doc.fillRule);
    }
  };

  const drawFrame = (d: string, t: number, width?: number) => {
    lastT = t;
    readout.textContent = `t = ${t.toFixed(2)}`;
    if (settings.renderer === 'svg') {
      morph.setAttribute('d', d);
      if (width !== undefined) morph.setAttribute('stroke-width', fmt(width));
    } else drawCanvas(t);
  };

  const rebuild = () => {
    if (!doc) return;
    const progress = player ? player.progress : 0;
    const wasPlaying = player?.playing ?? false;
    player?.destroy();
    player = createPlayer(doc, drawFrame, {
      ...vertexPathOptions(settings.path),
      duration: settings.duration,
      easing: settings.easing,
      loop: true,
      alternate: true,
      autoplay: false,
      reducedMotion: false,
      onFrame: () => {
        if (player?.playing) scrub.value = String(Math.round(player.progress * 1000));
      },
    });
    player.seek(progress);
    if (wasPlaying) player.play();
    onState(player.playing);
  };

  const drawStrip = () => {
    if (!doc || !pair) return;
    const o = vertexPathOptions(settings.path);
    strip.replaceChildren();
    for (let k = 0; k < STRIP_FRAMES; k++) {
      const t = k / (STRIP_FRAMES - 1);
      const cell = htmlEl('button', 'frame');
      cell.type = 'button';
      cell.title = `show t = ${t.toFixed(2)}`;
      const s = svgEl('svg', { viewBox: pair.viewBox.join(' '), 'aria-hidden': 'true' });
      if (pair.baseline !== undefined) {
        s.append(svgEl('line', { class: 'baseline', x1: pair.viewBox[0], x2: pair.viewBox[0] + pair.viewBox[2], y1: pair.baseline, y2: pair.baseline }));
      }
      const cls = k === 0 ? 'from' : k === STRIP_FRAMES - 1 ? 'to' : 'mid';
      s.append(svgEl('path', { d: pathAt(doc, t, o), ...paintAttributes(doc, t), class: doc.stroke ? `${cls} stroked` : cls }));
      cell.append(s, htmlEl('span', undefined, t === 0 ? '0' : t === 1 ? '1' : `${k}/6`));
      cell.addEventListener('click', () => stage.seek(t));
      strip.append(cell);
    }
  };

  const applyRenderer = () => {
    const useSvg = settings.renderer === 'svg';
    svg.toggleAttribute('hidden', !useSvg);
    canvas.toggleAttribute('hidden', useSvg);
    box.dataset.renderer = settings.renderer;
    ghostFrom.toggleAttribute('hidden', !settings.ghosts);
    ghostTo.toggleAttribute('hidden', !settings.ghosts);
  };

  const stage: Stage = {
    show(p, d) {
      pair = p;
      doc = d;
      const [vx, vy, vw, vh] = p.viewBox;
      svg.setAttribute('viewBox', `${vx} ${vy} ${vw} ${vh}`);
      if (p.baseline !== undefined) {
        for (const [k, v] of Object.entries({ x1: vx, x2: vx + vw, y1: p.baseline, y2: p.baseline })) baseline.setAttribute(k, fmt(v));
        baseline.removeAttribute('hidden');
      } else baseline.setAttribute('hidden', '');
      // The ends as recorded: a contour the quality guard put on the intrinsic path needs it even here.
      const a = pathAt(d, 0, { intrinsic });
      const b = pathAt(d, 1, { intrinsic });
      ghostFrom.setAttribute('d', a);
      ghostTo.setAttribute('d', b);
      for (const a of ['fill-rule', 'stroke-width', 'stroke-linecap', 'stroke-linejoin']) morph.removeAttribute(a);
      for (const [k, v] of Object.entries(paintAttributes(d, 0))) morph.setAttribute(k, v);
      morph.classList.toggle('stroked', Boolean(d.stroke));
      ghostPaths = typeof Path2D === 'function' ? [new Path2D(a), new Path2D(b)] : null;
      applyRenderer();
      rebuild();
      drawStrip();
    },
    configure(s) {
      const pathChanged = s.path !== settings.path;
      settings = s;
      applyRenderer();
      rebuild();
      if (pathChanged) drawStrip();
      if (s.renderer === 'canvas') drawCanvas(lastT);
    },
    play() {
      player?.play();
      onState(player?.playing ?? false);
    },
    pause() {
      player?.pause();
      onState(false);
    },
    reverse() {
      player?.reverse();
    },
    seek(p) {
      if (!player) return;
      player.pause();
      player.seek(p);
      scrub.value = String(Math.round(p * 1000));
      onState(false);
    },
    get playing() {
      return player?.playing ?? false;
    },
  };

  window.addEventListener('resize', () => {
    if (settings.renderer === 'canvas') drawCanvas(lastT);
  });
  return stage;
}
