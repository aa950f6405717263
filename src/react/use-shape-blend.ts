// useShapeBlend: a player attached to an element of yours (an SVG <path> or a <canvas>), driven
// by props, destroyed on unmount and recreated when the document changes.

import { useCallback, useEffect, useLayoutEffect, useMemo, useRef, useState } from 'react';
import type { Player, VertexPathFn } from '../player/index.js';
import { loadedIntrinsic, loadIntrinsic, needsIntrinsic } from '../player/load-intrinsic.js';
import { checkStepTiming, docsOf, isSequence, loadedSequence, loadSequence, sequenceStandIn, type SequenceModule, type SequencePlayProps, type ShapeBlendData } from '../player/load-sequence.js';
import { attachBlend, canvasSize, clampProgress, isCanvas, paintPad, parseViewBox, pathPaint, staticFrame, viewBoxOf, type CanvasLook, type ViewBox } from '../player/attach-blend.js';

/** Layout effects in the browser (the first frame is drawn before paint); nothing on a server. */
const useIsoLayoutEffect = typeof document !== 'undefined' ? useLayoutEffect : useEffect;

export interface UseShapeBlendOptions extends SequencePlayProps {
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
  /** The static frame (progress ?? 0): the <path>'s initial and server-rendered `d` (a sequence's: see useShapeBlend). */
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
 *
 * A blend sequence (blendSequence's document, format "shapeblend-sequence") plays as one
 * animation: progress s runs over the whole sequence (`progress` and onFrame are s), step i lasts
 * `steps[i].duration` ms (else `duration`, 1000) eased by `steps[i].easing` (else `easing`), so a
 * run lasts the steps' sum; `progress` is linear (the durations place the step boundaries, the
 * easings do not apply). The code that plays sequences loads on demand (load-sequence.ts, a
 * dynamic import) after the first render; until then, and in a server render, the frame is step
 * 0's start at progress 0, the last step's end at 1, the nearer of the two in between.
 * @throws FormatError (while rendering) if a document cannot be drawn (for a sequence, the path
 *   names the step: $.steps[1].contours[0]…); RangeError if `steps` does not have one entry per step
 */
export function useShapeBlend(data: ShapeBlendData, options: UseShapeBlendOptions = {}): UseShapeBlendResult {
  const [el, setEl] = useState<Element | null>(null);
  const ref = useCallback((e: Element | null) => setEl(e), []);
  const current = useRef<Player | null>(null);
  const live = useRef(options);
  const fresh = useRef(false);
  const { progress, path, loop, reducedMotion, scheduler, stroke, strokeWidth } = options;
  // The intrinsic vertex path: given, or loaded on demand (after the first render, so that a
  // server render and the hydrating render agree: both draw staticFrame's stand-in).
  const seq = isSequence(data) ? data : undefined;
  // The documents drawn: a sequence's steps (for the view box, the paint, the intrinsic path).
  const docs = docsOf(data);
  const need = needsIntrinsic(docs, path);
  const [lazy, setLazy] = useState<{ fn?: VertexPathFn; error?: unknown }>({});
  const intrinsic = options.intrinsic ?? (need ? lazy.fn : undefined);
  const waiting = need && !intrinsic;
  // A failed load (a chunk that could not be fetched) is thrown while rendering, for an error boundary.
  if (waiting && lazy.error !== undefined) throw lazy.error;
  // The sequence chunk, loaded on demand like the intrinsic path (after the first render).
  const [seqChunk, setSeqChunk] = useState<{ mod?: SequenceModule; error?: unknown }>({});
  const mod = seq ? seqChunk.mod : undefined;
  const waitingSeq = Boolean(seq) && !mod;
  if (waitingSeq && seqChunk.error !== undefined) throw seqChunk.error;
  if (seq) checkStepTiming(seq, options.steps);
  // decodeSequence once per sequence object: a FormatError is thrown here, while rendering.
  const decoded = useMemo(() => (seq && mod ? mod.decodeOnce(seq) : undefined), [seq, mod]);
  const controlled = progress !== undefined && progress !== null;
  const playing = options.playing !== false;
  const prevPlaying = useRef(playing);

  const vbKey = typeof options.viewBox === 'string' ? options.viewBox : options.viewBox?.join(' ');
  const pad = paintPad(docs, { stroke, strokeWidth });
  const viewBox = useMemo(() => parseViewBox(vbKey, () => viewBoxOf(docs, pad)), [docs, vbKey, pad]);
  // Progress is read, not a dependency: later progress goes to the player, not to React's `d`.
  const frame = useMemo(
    () => (decoded ? mod!.sequenceFrame(decoded, progress ?? 0, options, { path, intrinsic }) : seq ? sequenceStandIn(seq, progress ?? 0, { path, intrinsic }) : staticFrame(docs, progress ?? 0, { path, intrinsic })),
    // eslint-disable-next-line react-hooks/exhaustive-deps
    [data, decoded, path, intrinsic],
  );
  const paint = pathPaint(docs, { fill: options.fill, stroke, strokeWidth }, frame.strokeWidth);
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
    if (!waitingSeq) return;
    const have = loadedSequence();
    if (have) return setSeqChunk({ mod: have });
    let alive = true;
    loadSequence().then(
      (m) => alive && setSeqChunk({ mod: m }),
      (error: unknown) => alive && setSeqChunk({ error }),
    );
    return () => {
      alive = false;
    };
  }, [waitingSeq]);
  useIsoLayoutEffect(() => {
    // Until the intrinsic path (or the sequence chunk) is there the element shows the static frame and nothing plays.
    if (!el || waiting || waitingSeq) return;
    const p = decoded ? mod!.attachSequence(el, decoded, () => live.current, canvas ? look : undefined) : attachBlend(el, docs, () => live.current, canvas ? look : undefined);
    current.current = p;
    fresh.current = true;
    return () => {
      p.destroy();
      if (current.current === p) current.current = null;
    };
    // `look` is covered by lookKey.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [el, data, decoded, controlled, loop, path, intrinsic, waiting, waitingSeq, reducedMotion, scheduler, lookKey]);
  // A sequence's step durations place its step boundaries: a controlled frame moves with them.
  const stepsKey = seq ? JSON.stringify(options.steps?.map((st) => st?.duration) ?? null) + (options.duration ?? '') : '';
  useIsoLayoutEffect(() => {
    if (controlled && !fresh.current) current.current?.seek(clampProgress(progress));
  }, [controlled, progress, stepsKey]);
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
