// Framework-neutral glue of the React and Vue components and the <shape-blend> element: the view
// box of a document, its static frame, a player attached to an SVG <path> or a <canvas> (with
// reduced motion as a cross-fade), and the accessibility attributes of a decorative or labelled
// morph. No geometry beyond a bounding box of control points. It lives with the player (both components may import the player, not
// each other) but is not part of the player's entry point, so it does not count against its
// 2 KB budget.

import { checkDrawable } from '../format/check-drawable.js';
import { checkFields } from '../format/check-fields.js';
import type { BlendDocumentJson } from '../format/json-types.js';
import type { StrokeV1 } from '../format/types.js';
import type { ReducedMotion } from './create-player.js';
import { createPlayer, easings, type BlendDocument, type Easing, type Player, type PlayerOptions, type Scheduler, type VertexPathFn } from './index.js';
import { loadedIntrinsic, needsIntrinsic } from './load-intrinsic.js';

export type { ReducedMotion };

/** A view box: min-x, min-y, width, height, in the document's user units. */
export type ViewBox = [number, number, number, number];

/**
 * One document, or several played as one timeline (A→B, B→C, …): from blend(), JSON.parse or a
 * JSON import (BlendDocumentJson: JSON's types, checked when first drawn).
 */
export type BlendData = BlendDocument | BlendDocumentJson | readonly (BlendDocument | BlendDocumentJson)[];

/** The playback props shared by the components and the hook. */
export interface PlayProps {
  /** Show this timeline progress in [0, 1] (linear, no easing) instead of playing. */
  progress?: number;
  /** Play (default) or pause; ignored while `progress` is set. */
  playing?: boolean;
  /** Milliseconds for the whole timeline [1000]. */
  duration?: number;
  /** A named easing or a function [easeInOut]. */
  easing?: keyof typeof easings | Easing;
  /** Repeat forever (true) or this many times in all [false = once]. */
  loop?: boolean | number;
  /** Every other repetition runs backwards. */
  alternate?: boolean;
  /** Force one vertex path for every contour (default: each contour's own). */
  path?: 'linear' | 'intrinsic';
  /**
   * The intrinsic vertex path (`intrinsic` from 'shapeblend/player/intrinsic'). Not needed: a
   * document that needs it loads it on demand (load-intrinsic.ts); give it to draw such a
   * document's in-between frames from the first render on (a server render included).
   */
  intrinsic?: VertexPathFn;
  /**
   * Reduced motion ['user']: 'user' (or true) follows prefers-reduced-motion, 'always' reduces,
   * 'never' (or false) animates. Reduced, no in-between shape is shown: a run cross-fades its
   * start frame into its end frame (at most FADE_MS), a timeline looping forever shows one still
   * frame. See attachBlend.
   */
  reducedMotion?: ReducedMotion;
  /** Called when the timeline ends (never while looping forever). */
  onEnd?: () => void;
  /** Called after each frame with the eased progress. */
  onFrame?: (t: number) => void;
  /** The clock (requestAnimationFrame by default), e.g. a fake one in tests. */
  scheduler?: Scheduler;
}

/** How a canvas is drawn: the view box fitted (centred, aspect kept) into width × height CSS px. */
export interface CanvasLook {
  viewBox: ViewBox;
  width: number;
  height: number;
  /**
   * Fill colour; 'currentColor' (default) is the canvas's CSS colour; 'none' draws no fill. A
   * stroke document is never filled: its centre lines are stroked in `stroke` (default
   * currentColor, or `fill` for one made from filled shapes: fromFills) with the document's
   * width, caps and joins.
   */
  fill?: string;
  stroke?: string;
  /** Width of an outline stroked around a fill document's frame (a stroke document has its own). */
  strokeWidth?: number;
  /** Device pixels per CSS pixel [devicePixelRatio]. */
  pixelRatio?: number;
}

const docsOf = (data: BlendData): BlendDocument[] => ([] as BlendDocument[]).concat(data as BlendDocument[]);

const checked = new WeakSet<object>();

/**
 * Checks every document of `data` for drawing (checkDrawable, then checkFields: what a loosely
 * typed JSON document may get wrong), once per document object, and returns them typed.
 * @throws FormatError naming the value (a JSON path)
 */
export function checkData(data: BlendData): BlendDocument[] {
  const docs = docsOf(data);
  for (const d of docs) {
    if (checked.has(d)) continue;
    checkDrawable(d);
    checkFields(d);
    checked.add(d);
  }
  return docs;
}

/** The stroke of a timeline: the first document's (its paint decides, as its fill rule does). */
export const strokeOf = (data: BlendData): StrokeV1 | undefined => docsOf(data)[0]?.stroke;

/**
 * Whether a stroke timeline was made from filled shapes: the quality guard blended filled line
 * icons by their centre lines (`quality.centreLines`, docs/design.md §6.9). Its lines are then
 * painted in the `fill` colour when no `stroke` colour is given, as the filled icons were.
 */
export const fromFills = (data: BlendData): boolean => docsOf(data)[0]?.quality?.centreLines !== undefined;

/** The paint props of the components. */
export interface PaintProps {
  fill?: string;
  stroke?: string;
  strokeWidth?: number;
}

/**
 * The paint attributes of the <path> a timeline is drawn into. A fill document: `fill` (default
 * currentColor) with the fill rule, and an outline if `stroke` is given. A stroke document:
 * no fill, `stroke` (default: `fill` for one made from filled shapes, see fromFills, else
 * currentColor) with its caps and joins; its width is the frame's (`width`, which the player
 * then sets on every frame).
 */
export function pathPaint(data: BlendData, props: PaintProps, width: number | undefined): Record<string, string | number | undefined> {
  const s = strokeOf(data);
  if (s) return { fill: 'none', stroke: props.stroke ?? (fromFills(data) ? props.fill : undefined) ?? 'currentColor', 'stroke-width': width, 'stroke-linecap': s.cap, 'stroke-linejoin': s.join };
  const rule = docsOf(data)[0]?.fillRule === 'evenodd' ? 'evenodd' : 'nonzero';
  return { fill: props.fill ?? 'currentColor', 'fill-rule': rule, stroke: props.stroke, 'stroke-width': props.stroke ? props.strokeWidth : undefined };
}

/**
 * How far paint reaches beyond the centre line, for the default view box: half the widest stroke
 * of any document (times √2 for square caps, 4 for miter joins at SVG's default miter limit 4);
 * for a fill document, half of an outline's `strokeWidth` (1 when only `stroke` is given).
 */
export function paintPad(data: BlendData, props: PaintProps): number {
  const s = strokeOf(data);
  if (!s) return props.stroke && props.stroke !== 'none' ? (props.strokeWidth ?? 1) / 2 : 0;
  const w = Math.max(0, ...docsOf(data).flatMap((d) => d.stroke?.width ?? []).filter(Number.isFinite));
  return (w / 2) * (s.join === 'miter' ? 4 : s.cap === 'square' ? Math.SQRT2 : 1);
}

/** Finite progress clamped to [0, 1] (NaN and non-numbers count as 0). */
export const clampProgress = (p: unknown): number => (typeof p === 'number' && p > 0 ? (p < 1 ? p : 1) : 0);

/**
 * The box the documents record (`viewBox`: all of them, as one box), or else the box of every
 * control point at both ends of every contour (a B-spline lies in its control polygon's hull, and
 * the linear vertex path keeps each frame's points in the hull of both ends'), grown by `pad` on
 * every side. A degenerate extent becomes 1 unit wide.
 */
export function viewBoxOf(data: BlendData, pad = 0): ViewBox {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  // The box the inputs were drawn in, where every document records one (an SVG's viewBox, a
  // glyph's em box): the morph then sits where the icons it replaces sit.
  const recorded = docsOf(data).map((d) => (d as { viewBox?: readonly number[] }).viewBox);
  if (recorded.length > 0 && recorded.every((v) => Array.isArray(v) && v.length === 4 && v.every(Number.isFinite) && v[2] > 0 && v[3] > 0)) {
    for (const v of recorded as (readonly number[])[]) {
      x0 = Math.min(x0, v[0]); y0 = Math.min(y0, v[1]); x1 = Math.max(x1, v[0] + v[2]); y1 = Math.max(y1, v[1] + v[3]);
    }
    return [x0, y0, x1 - x0, y1 - y0];
  }
  for (const doc of docsOf(data)) {
    for (const c of doc.contours) {
      for (const pts of [c.from.points, c.to.points]) {
        for (let i = 0; i + 1 < pts.length; i += 2) {
          const x = pts[i], y = pts[i + 1];
          if (x < x0) x0 = x;
          if (x > x1) x1 = x;
          if (y < y0) y0 = y;
          if (y > y1) y1 = y;
        }
      }
    }
  }
  if (!(x1 >= x0 && y1 >= y0)) return [0, 0, 1, 1];
  const w = x1 - x0 || 1, h = y1 - y0 || 1;
  return [x0 - pad, y0 - pad, w + 2 * pad, h + 2 * pad];
}

/** A view box prop ("x y w h" or a 4-tuple) or, when absent or malformed, `fallback`. */
export function parseViewBox(v: string | readonly number[] | undefined, fallback: () => ViewBox): ViewBox {
  const a = typeof v === 'string' ? v.trim().split(/[\s,]+/).map(Number) : v ? [...v] : [];
  return a.length === 4 && a.every(Number.isFinite) && a[2] > 0 && a[3] > 0 ? (a as ViewBox) : fallback();
}

/** CSS size of a canvas: the given sides, a missing one from the view box's aspect. */
export function canvasSize(vb: ViewBox, width?: number, height?: number): [number, number] {
  const w = width! > 0 ? width! : undefined, h = height! > 0 ? height! : undefined;
  if (w && h) return [w, h];
  if (w) return [w, (w * vb[3]) / vb[2]];
  if (h) return [(h * vb[2]) / vb[3], h];
  return [vb[2], vb[3]];
}

/** A clock that never runs: a server has no requestAnimationFrame (destroy() still cancels). */
const inert: Scheduler = { request: () => 0, cancel: () => {}, now: () => 0 };

/**
 * SVG path data of the timeline at progress p (linear), and a stroke document's width there:
 * what a server renders and the first client render shows. Uses a throw-away player so that
 * chains map exactly as when playing.
 *
 * A document that needs the intrinsic vertex path, drawn without an implementation (`o.intrinsic`
 * absent: a server render, the first render in a browser before the module has loaded): the ends do not depend on
 * the vertex path, so at progress 0 and 1 (and where a chain passes from one document to the
 * next) the frame is exact; strictly in between it is the nearer end (`pending` is then true).
 * Not the linear in-between, which is a different shape (for a document the quality guard sent
 * to the intrinsic path, the crossing or collapsed one it rejected); the components draw the
 * true frame as soon as the module is there (load-intrinsic.ts).
 * @throws FormatError if a document cannot be drawn
 */
export function staticFrame(data: BlendData, p: number, o: Pick<PlayProps, 'path' | 'intrinsic'> = {}): { d: string; strokeWidth?: number; pending?: boolean } {
  const docs = checkData(data);
  let frame: { d: string; strokeWidth?: number; pending?: boolean } = { d: '' };
  let q = clampProgress(p);
  let path = o.path;
  // Only what the caller gives: a server render and the client's first render (hydration) must
  // agree, so a module loaded meanwhile must not change this frame.
  const { intrinsic } = o;
  let pending = false;
  if (!intrinsic && needsIntrinsic(docs, path)) {
    // Where the timeline's progress q lands (as createPlayer maps it), moved to the nearer end of
    // its document; an end is drawn exactly by the linear path.
    const x = q * docs.length;
    pending = x % 1 !== 0;
    q = Math.round(x) / docs.length;
    path = 'linear';
  }
  const player = createPlayer(docs, (d, _t, w) => (frame = { d, strokeWidth: w }), { autoplay: false, reducedMotion: 'never', easing: 'linear', path, intrinsic, scheduler: inert });
  if (q) player.seek(q);
  player.destroy();
  if (pending) frame.pending = true;
  return frame;
}

/** How the next frame goes onto a canvas: `keep` draws over what is there (no clearing), at `alpha`. */
interface CanvasLayer {
  keep: boolean;
  alpha: number;
}

/**
 * A 2-D context stand-in for the player: the player clears the whole canvas, then fills with the
 * document's fill rule or, for a stroke document, strokes with its width, caps and joins; this
 * clears in device pixels (unless `layer.keep`), draws in view-box units at `layer.alpha`, and
 * paints per `look`.
 */
function canvasTarget(canvas: HTMLCanvasElement, look: CanvasLook, layer: CanvasLayer): CanvasRenderingContext2D {
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('ShapeBlend: this canvas has no 2-D context');
  const r = look.pixelRatio! > 0 ? look.pixelRatio! : globalThis.devicePixelRatio > 0 ? globalThis.devicePixelRatio : 1;
  const [x, y, w, h] = look.viewBox;
  const W = Math.max(1, Math.round(look.width * r)), H = Math.max(1, Math.round(look.height * r));
  if (canvas.width !== W) canvas.width = W;
  if (canvas.height !== H) canvas.height = H;
  const s = Math.min(W / w, H / h);
  const tx = (W - w * s) / 2 - x * s, ty = (H - h * s) / 2 - y * s;
  const colour = (c: string | undefined) => (c === 'currentColor' ? globalThis.getComputedStyle?.(canvas).color || '#000' : c);
  const fill = colour(look.fill ?? 'currentColor');
  const stroke = colour(look.stroke);
  const target = {
    // A stroke document: the player sets width, caps and joins, then strokes (never fills).
    set lineWidth(w: number) {
      ctx.lineWidth = w;
    },
    set lineCap(c: CanvasLineCap) {
      ctx.lineCap = c;
    },
    set lineJoin(j: CanvasLineJoin) {
      ctx.lineJoin = j;
    },
    stroke() {
      ctx.strokeStyle = stroke ?? colour('currentColor')!;
      ctx.stroke();
    },
    canvas,
    clearRect() {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      if (!layer.keep) ctx.clearRect(0, 0, canvas.width, canvas.height);
      ctx.setTransform(s, 0, 0, s, tx, ty);
    },
    beginPath() {
      ctx.globalAlpha = layer.alpha;
      ctx.beginPath();
    },
    moveTo: (a: number, b: number) => ctx.moveTo(a, b),
    bezierCurveTo: (a: number, b: number, c: number, d: number, e: number, f: number) => ctx.bezierCurveTo(a, b, c, d, e, f),
    closePath: () => ctx.closePath(),
    fill(rule: CanvasFillRule) {
      if (fill && fill !== 'none') {
        ctx.fillStyle = fill;
        ctx.fill(rule);
      }
      if (stroke && stroke !== 'none') {
        ctx.strokeStyle = stroke;
        ctx.lineCap = 'butt';
        ctx.lineJoin = 'miter';
        ctx.lineWidth = look.strokeWidth ?? 1;
        ctx.stroke();
      }
    },
  };
  return target as unknown as CanvasRenderingContext2D;
}

/** A <canvas> (by duck type, so that it works across realms). */
export const isCanvas = (el: Element | null | undefined): el is HTMLCanvasElement => Boolean(el && 'getContext' in el);

/**
 * requestAnimationFrame and performance.now, except that a frame's time is always after the
 * previous reading: a frame stamped before play()'s clock reading (Chromium stamps a frame with its
 * start, which can precede a task that ran just before it) would leave a player at position 0 and
 * make it stop as if it had ended.
 */
function frameClock(): Scheduler {
  let last = -Infinity;
  return {
    request: (cb) => requestAnimationFrame((t) => cb((last = t > last ? t : last + 1e-3))),
    cancel: (id) => cancelAnimationFrame(id),
    now: () => (last = Math.max(last, performance.now())),
  };
}

const resolveEasing = (e: PlayProps['easing']): Easing => (typeof e === 'function' ? e : easings[e as keyof typeof easings] ?? easings.easeInOut);

/** The longest cross-fade of a reduced-motion run, in ms (shorter when the whole timeline is). */
export const FADE_MS = 200;

const REDUCE = '(prefers-reduced-motion: reduce)';

/** Whether a run starting now is reduced: 'always', or 'user' (true, absent) while the reader prefers it. */
export function motionReduced(m: ReducedMotion | undefined): boolean {
  return m === 'always' || (m !== 'never' && m !== false && Boolean(globalThis.matchMedia?.(REDUCE).matches));
}

/**
 * A player drawing `data` into `el`: an SVG element gets its `d` set, a canvas is drawn per
 * `look`. `live()` returns the current props: duration, easing, alternate and the callbacks are
 * read from it on every frame; the rest is fixed for this player (recreate it when they change).
 * With `progress` set the player is paused, linear and shows that progress, reduced motion or
 * not (the page drives it: a slider, a scroll position).
 *
 * Reduced motion (`reducedMotion`, read whenever a run starts; see motionReduced). A run (play(),
 * autoplay, a `playing` prop turning true) shows no in-between shape: the player goes straight to
 * the run's end in its direction of travel (starting over first if it was there already, as
 * play() does), and the change is made visible by a linear cross-fade of min(FADE_MS, duration)
 * from the run's start frame to its end frame: on an SVG path, a copy of the path showing the
 * start frame is laid under it (aria-hidden) and fades out while the path fades in (inline
 * `opacity`, restored afterwards); on a canvas both frames are drawn each fade frame at
 * complementary alpha. onFrame sees the end frame once; onEnd fires at once. A timeline looping
 * forever has no end: it shows one still frame (the one it shows, the first unless sought).
 * If the reader turns reduced motion on while a run animates, it stops on its end (looping
 * forever: on the first frame) without a fade. seek() shows what it is asked for and ends a fade.
 */
export function attachBlend(el: Element, data: BlendData, live: () => PlayProps, look?: CanvasLook): Player {
  const init = live();
  const controlled = init.progress !== undefined && init.progress !== null;
  const docs = checkData(data);
  const intrinsic = init.intrinsic ?? loadedIntrinsic();
  const canvas = isCanvas(el);
  const layer: CanvasLayer = { keep: false, alpha: 1 };
  const base = look ?? { viewBox: viewBoxOf(data), width: el.clientWidth || 300, height: el.clientHeight || 150 };
  // Lines made from filled icons take the fill colour when no stroke colour is given (fromFills).
  const painted = strokeOf(data) && fromFills(data) && base.stroke === undefined && base.fill !== undefined && base.fill !== 'none' ? { ...base, stroke: base.fill } : base;
  const target = canvas ? canvasTarget(el, painted, layer) : (el as SVGPathElement);
  const sch = init.scheduler ?? frameClock();
  const ease: Easing = controlled ? easings.linear : (x) => resolveEasing(live().easing)(x);
  const o: PlayerOptions = {
    get duration() {
      const d = live().duration;
      return d! > 0 ? d : undefined;
    },
    easing: ease,
    loop: controlled ? false : init.loop,
    get alternate() {
      return !controlled && Boolean(live().alternate);
    },
    autoplay: false,
    // Reduced motion is done here (below), with a fade the bare player cannot draw.
    reducedMotion: 'never',
    path: init.path,
    intrinsic,
    onFrame: (t) => live().onFrame?.(t),
    onEnd: () => live().onEnd?.(),
    scheduler: sch,
  };
  const inner = createPlayer(docs, target, o);
  if (controlled) {
    inner.seek(clampProgress(init.progress));
    return inner;
  }

  const forever = init.loop === true;
  const reduced = () => motionReduced(init.reducedMotion);
  let dir = 1;
  let alive = true;

  // Frames at a given progress within a repetition (the same easing, no loop), drawn by a second
  // player: into the ghost path (SVG) or as one layer of the canvas.
  let ghostFrame: ((d: string, w?: number) => void) | undefined;
  let helper: Player | undefined;
  const frameAt = () => {
    if (!helper) {
      // Made on first use; the frame it draws when made leaves no trace (kept, at alpha 0).
      const { keep, alpha } = layer;
      Object.assign(layer, { keep: true, alpha: 0 });
      helper = createPlayer(docs, canvas ? target : (d, _t, w) => ghostFrame?.(d, w), { autoplay: false, reducedMotion: 'never', easing: ease, path: init.path, intrinsic, scheduler: inert });
      Object.assign(layer, { keep, alpha });
    }
    return helper;
  };

  let fade: { id: number; done: () => void } | undefined;
  /** Ends a running fade at once: the end frame alone, as without one. */
  const settle = () => {
    const f = fade;
    fade = undefined;
    if (f) sch.cancel(f.id), f.done();
  };
  /** Cross-fades from the frame at progress `from` to the one the player shows now. */
  const crossFade = (from: number) => {
    const to = inner.progress;
    if (from === to) return;
    let paint: (a: number) => void;
    let done: () => void;
    if (canvas) {
      const h = frameAt();
      paint = (a) => {
        (target as CanvasRenderingContext2D).clearRect(0, 0, 0, 0);
        layer.keep = true;
        layer.alpha = 1 - a;
        h.seek(from);
        layer.alpha = a;
        h.seek(to);
        layer.keep = false;
        layer.alpha = 1;
      };
      done = () => h.seek(to);
    } else {
      const parent = el.parentNode;
      if (!parent) return;
      const path = el as SVGElement;
      const ghost = path.cloneNode(false) as SVGElement;
      ghost.removeAttribute('id');
      ghost.setAttribute('aria-hidden', 'true');
      ghostFrame = (d, w) => {
        ghost.setAttribute('d', d);
        if (w !== undefined) ghost.setAttribute('stroke-width', String(w));
      };
      frameAt().seek(from);
      ghostFrame = undefined;
      parent.insertBefore(ghost, el);
      const before = path.style.opacity;
      paint = (a) => {
        ghost.style.opacity = String(1 - a);
        path.style.opacity = String(a);
      };
      done = () => {
        ghost.remove();
        path.style.opacity = before;
      };
    }
    const d = live().duration;
    const ms = Math.min(FADE_MS, d! > 0 ? d! : 1000);
    const t0 = sch.now();
    const step = (now: number) => {
      const a = (now - t0) / ms;
      if (a < 1) {
        paint(a > 0 ? a : 0);
        fade!.id = sch.request(step);
      } else settle();
    };
    paint(0);
    fade = { id: sch.request(step), done };
  };

  const api: Player = {
    play() {
      if (!alive || inner.playing) return;
      settle();
      if (!reduced()) return inner.play();
      if (forever) return;
      // Start the run (from the other end if it is at its end) to learn where it starts, then
      // show its end instead of the frames in between.
      inner.play();
      const from = inner.progress;
      inner.pause();
      inner.seek(dir > 0 ? 1 : 0);
      crossFade(from);
      live().onEnd?.();
    },
    pause() {
      settle();
      inner.pause();
    },
    seek(p) {
      settle();
      inner.seek(p);
    },
    reverse() {
      dir = -dir;
      inner.reverse();
    },
    destroy() {
      settle();
      alive = false;
      inner.destroy();
      media?.removeEventListener?.('change', onMedia);
    },
    get playing() {
      return inner.playing;
    },
    get progress() {
      return inner.progress;
    },
  };

  // The reader turns reduced motion on while a run animates: stop it where no shape is half-way.
  const media = init.reducedMotion === 'always' || init.reducedMotion === 'never' || init.reducedMotion === false ? undefined : globalThis.matchMedia?.(REDUCE);
  const onMedia = () => {
    if (!inner.playing || !reduced()) return;
    inner.pause();
    inner.seek(forever ? 0 : dir > 0 ? 1 : 0);
    if (!forever) live().onEnd?.();
  };
  media?.addEventListener?.('change', onMedia);

  if (init.playing !== false) api.play();
  return api;
}

/**
 * Accessibility attributes of a component's root element. A morph is decorative unless it is
 * labelled: an aria-label, aria-labelledby or title (non-empty) makes it a picture (role="img",
 * unless a role is given); a role alone leaves it to the author. A decorative one is hidden from
 * assistive technology (aria-hidden="true" unless aria-hidden is given, and focusable="false" on
 * an <svg>, which old Edge and IE would otherwise put in the tab order).
 */
export function a11yAttrs(given: Readonly<Record<string, unknown>>, title: string | undefined, svg: boolean): Record<string, string> {
  const has = (k: string) => typeof given[k] === 'string' && (given[k] as string).trim() !== '';
  if (has('aria-label') || has('aria-labelledby') || (title ?? '').trim() !== '') return given.role === undefined ? { role: 'img' } : {};
  if (given.role !== undefined) return {};
  const out: Record<string, string> = given['aria-hidden'] === undefined ? { 'aria-hidden': 'true' } : {};
  if (svg) out.focusable = 'false';
  return out;
}
