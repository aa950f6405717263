// useShapeBlend: a player attached to an element of yours (an SVG <path> or a <canvas>), driven
// by props, destroyed on unmount and recreated when the document changes.

import { useCallback, useEffect, useLayoutEffect, useMemo, useRef, useState } from 'react';
import type { Player, VertexPathFn } from '../player/index.js';
import { loadedIntrinsic, loadIntrinsic, needsIntrinsic } from '../player/load-intrinsic.js';
import { attachBlend, canvasSize, clampProgress, isCanvas, paintPad, parseViewBox, pathPaint, staticFrame, viewBoxOf, type BlendData, type CanvasLook, type PlayProps, type ViewBox } from '../player/attach-blend.js';

/** Layout effects in the browser (the first frame is drawn before paint); nothing on a server. */
const useIsoLayoutEffect = typeof document !== 'undefined' ? useLayoutEffect : useEffect;

export interface UseShapeBlendOptions extends PlayProps {
  /** "x y w h" or a tuple; default: the box of both ends' control points (grown by half the stroke width). */
  viewBox?: string | readonly [number, number, number, number];
  /** Canvas only: CSS size (a missing side follows the view box's aspect; neither: the view box's size). */
  width?: number;
  height?: number;
  /**
   * Paint. A fill document is filled with `fill` (currentColor), outlined if `stroke` is given
   * (`strokeWidth`, 1). A stroke document is stroked with `stroke` (currentColor) at its own
   * width, caps and joins, and never filled (`fill` and `strokeWidth` do not apply).
   */
  fill?: string;
  stroke?: string;
  strokeWidth?: number;
  /** Canvas only: device pixels per CSS pixel [window.devicePixelRatio]. */
  pixelRatio?: number;
}

export interface UseShapeBlendResult {
  /**
   * Put it on the <path> or <canvas> to draw into. Under reduced motion a fade lays a second,
   * aria-hidden <path> under yours for up to 200 ms, in the same parent (attachBlend).
   */
  ref: (el: Element | null) => void;
  /** The live player (stable object; does nothing before the element mounts). */
  player: Player;
  /** The static frame (progress ?? 0): the <path>'s initial and server-rendered `d`. */
  d: string;
  /** The <path>'s paint attributes (SVG names: fill, fill-rule, stroke, stroke-width, …) for that frame. */
  paint: Record<string, string | number | undefined>;
  /** The view box in use. */
  viewBox: ViewBox;
  /** Fill rule of the (first) document. */
  fillRule: 'nonzero' | 'evenodd';
}

/**
 * Drives a player from props. With `progress` set the frame follows it (linear, no easing);
 * otherwise the timeline plays, pauses while `playing` is false, and resumes when it turns
 * true. A document that needs the intrinsic vertex path loads shapeblend/player/intrinsic on
 * demand (a dynamic import, its own chunk) unless `intrinsic` is given; until it is there the
 * static frame is staticFrame's (exact at progress 0 and 1, else the nearer end) and nothing
 * plays. Changing `data`, `loop`, `path`, `intrinsic`, `reducedMotion` or `scheduler` (and, for a
 * canvas, its size, view box or paint) starts a new player; duration, easing, alternate and the
 * callbacks are read on every frame. Pass stable (memoised) documents: a new object is a new
 * document.
 * @throws FormatError (while rendering) if a document cannot be drawn
 */
export function useShapeBlend(data: BlendData, options: UseShapeBlendOptions = {}): UseShapeBlendResult {
  const [el, setEl] = useState<Element | null>(null);
  const ref = useCallback((e: Element | null) => setEl(e), []);
  const current = useRef<Player | null>(null);
  const live = useRef(options);
  const fresh = useRef(false);
  const { progress, path, loop, reducedMotion, scheduler, stroke, strokeWidth } = options;
  // The intrinsic vertex path: given, or loaded on demand (after the first render, so that a
  // server render and the hydrating render agree: both draw staticFrame's stand-in).
  const need = needsIntrinsic(data, path);
  const [lazy, setLazy] = useState<{ fn?: VertexPathFn; error?: unknown }>({});
  const intrinsic = options.intrinsic ?? (need ? lazy.fn : undefined);
  const waiting = need && !intrinsic;
  // A failed load (a chunk that could not be fetched) is thrown while rendering, for an error boundary.
  if (waiting && lazy.error !== undefined) throw lazy.error;
  const controlled = progress !== undefined && progress !== null;
  const playing = options.playing !== false;
  const prevPlaying = useRef(playing);

  const vbKey = typeof options.viewBox === 'string' ? options.viewBox : options.viewBox?.join(' ');
  const pad = paintPad(data, { stroke, strokeWidth });
  const viewBox = useMemo(() => parseViewBox(vbKey, () => viewBoxOf(data, pad)), [data, vbKey, pad]);
  // Progress is read, not a dependency: later progress goes to the player, not to React's `d`.
  const frame = useMemo(() => staticFrame(data, progress ?? 0, { path, intrinsic }), [data, path, intrinsic]);
  const paint = pathPaint(data, { fill: options.fill, stroke, strokeWidth }, frame.strokeWidth);
  const fillRule = paint['fill-rule'] === 'evenodd' ? 'evenodd' : 'nonzero';

  const canvas = isCanvas(el);
  const [cw, ch] = canvasSize(viewBox, options.width, options.height);
  const look: CanvasLook = { viewBox, width: cw, height: ch, fill: options.fill, stroke, strokeWidth, pixelRatio: options.pixelRatio };
  const lookKey = canvas ? JSON.stringify(look) : '';

  const player = useMemo<Player>(
    () => ({
      play: () => current.current?.play(),
      pause: () => current.current?.pause(),
      seek: (p: number) => current.current?.seek(clampProgress(p)),
      reverse: () => current.current?.reverse(),
      destroy: () => current.current?.destroy(),
      get playing() {
        return current.current?.playing ?? false;
      },
      get progress() {
        return current.current?.progress ?? 0;
      },
    }),
    [],
  );

  // Effects run in this order within a commit.
  useIsoLayoutEffect(() => {
    live.current = intrinsic === options.intrinsic ? options : { ...options, intrinsic };
  });
  useIsoLayoutEffect(() => {
    if (!waiting) return;
    const have = loadedIntrinsic();
    if (have) return setLazy({ fn: have });
    let alive = true;
    loadIntrinsic().then(
      (fn) => alive && setLazy({ fn }),
      (error: unknown) => alive && setLazy({ error }),
    );
    return () => {
      alive = false;
    };
  }, [waiting]);
  useIsoLayoutEffect(() => {
    // Until the intrinsic path is there the element shows the static frame and nothing plays.
    if (!el || waiting) return;
    const p = attachBlend(el, data, () => live.current, canvas ? look : undefined);
    current.current = p;
    fresh.current = true;
    return () => {
      p.destroy();
      if (current.current === p) current.current = null;
    };
    // `look` is covered by lookKey.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [el, data, controlled, loop, path, intrinsic, waiting, reducedMotion, scheduler, lookKey]);
  useIsoLayoutEffect(() => {
    if (controlled && !fresh.current) current.current?.seek(clampProgress(progress));
  }, [controlled, progress]);
  useIsoLayoutEffect(() => {
    const p = current.current;
    if (p && !controlled && !fresh.current && prevPlaying.current !== playing) {
      if (playing) p.play();
      else p.pause();
    }
    prevPlaying.current = playing;
  }, [controlled, playing]);
  useIsoLayoutEffect(() => {
    fresh.current = false;
  });

  return { ref, player, d: frame.d, paint, viewBox, fillRule };
}
