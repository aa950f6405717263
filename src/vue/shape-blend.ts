// ShapeBlend for Vue 3: a blend document drawn as an <svg><path> (default) or on a <canvas>.
// A render function (defineComponent + h), so no SFC compiler is needed.

import { computed, defineComponent, h, onBeforeUnmount, onMounted, shallowRef, toRaw, watch, type PropType } from 'vue';
import type { Player, Scheduler, VertexPathFn } from '../player/index.js';
import { loadedIntrinsic, loadIntrinsic, needsIntrinsic } from '../player/load-intrinsic.js';
import { checkStepTiming, docsOf, isSequence, loadedSequence, loadSequence, sequenceStandIn, type SequenceModule, type SequencePlayProps, type ShapeBlendData, type StepTiming } from '../player/load-sequence.js';
import { a11yAttrs, attachBlend, canvasSize, clampProgress, isCanvas, paintPad, parseViewBox, pathPaint, staticFrame, viewBoxOf, type BlendData, type CanvasLook, type PlayProps, type ReducedMotion } from '../player/attach-blend.js';

/**
 * `<ShapeBlend :data="doc" :progress="0.5" />`: the document at `progress` (0…1, linear) or,
 * without it, playing (duration, easing, loop, alternate, playing; emits `end` and `frame`).
 * The SVG's view box is the box of both ends' control points unless `view-box` is given; its
 * <path> has `d` = pathAt(doc, progress) and the document's paint: a fill document is filled
 * (`fill`, currentColor) with its fill rule, a stroke document stroked (`stroke`, currentColor)
 * with its width at that frame, its caps and joins. Other attributes (class, style, role,
 * aria-*) fall through to the root element; without aria-label, aria-labelledby, title or role
 * the morph is decorative (aria-hidden="true", focusable="false" on the <svg>; a label makes it
 * role="img"; see a11yAttrs). `title` is the <svg>'s <title> (a canvas's title attribute). A
 * server render emits the static frame (progress ?? 0). The exposed `player` controls playback.
 * `reduced-motion` ('user' by default, 'always', 'never', or a boolean): reduced, a run
 * cross-fades from its start frame to its end frame instead of morphing, and a morph looping
 * forever stands still (attachBlend).
 * A document that needs the intrinsic vertex path loads shapeblend/player/intrinsic on demand (a
 * dynamic import, its own chunk) once mounted, unless `intrinsic` is given; until then (and in a
 * server render) the static frame is staticFrame's: exact at progress 0 and 1, else the nearer end.
 * Changing data, loop, path, intrinsic, reduced-motion or scheduler (and, for a canvas, its size,
 * view box or paint) starts a new player; duration, easing and alternate are read every frame.
 * A blend sequence (blendSequence's document, format "shapeblend-sequence") plays as one
 * animation: `progress` and the `frame` event are progress over the whole sequence, step i lasts
 * `steps[i].duration` ms (else `duration`, 1000) eased by `steps[i].easing` (else `easing`), a run
 * lasts the steps' sum, `progress` is linear (durations count, easings do not). Its code loads on
 * demand (a dynamic import) once mounted; until then (and in a server render) the frame is step
 * 0's start at progress 0, the last step's end at 1, the nearer of the two in between. A step
 * that cannot be drawn throws a FormatError naming it ($.steps[1].contours[0]…); `steps` of the
 * wrong length a RangeError.
 */
export const ShapeBlend = defineComponent({
  name: 'ShapeBlend',
  props: {
    /** The blend document, or several played as one timeline, or a blend sequence. */
    data: { type: [Object, Array] as PropType<ShapeBlendData>, required: true },
    progress: { type: Number, default: undefined },
    playing: { type: Boolean, default: true },
    duration: { type: Number, default: undefined },
    easing: { type: [String, Function] as PropType<PlayProps['easing']>, default: undefined },
    /** A sequence's per-step timing: [{ duration, easing }], one entry per step. */
    steps: { type: Array as PropType<readonly StepTiming[]>, default: undefined },
    loop: { type: [Boolean, Number], default: false },
    alternate: { type: Boolean, default: false },
    path: { type: String as PropType<'linear' | 'intrinsic'>, default: undefined },
    intrinsic: { type: Function as PropType<VertexPathFn>, default: undefined },
    reducedMotion: { type: [Boolean, String] as PropType<ReducedMotion>, default: 'user' },
    title: { type: String, default: undefined },
    scheduler: { type: Object as PropType<Scheduler>, default: undefined },
    renderer: { type: String as PropType<'svg' | 'canvas'>, default: 'svg' },
    viewBox: { type: [String, Array] as PropType<string | readonly number[]>, default: undefined },
    width: { type: Number, default: undefined },
    height: { type: Number, default: undefined },
    fill: { type: String, default: undefined },
    stroke: { type: String, default: undefined },
    strokeWidth: { type: Number, default: undefined },
    pixelRatio: { type: Number, default: undefined },
  },
  emits: {
    end: () => true,
    frame: (t: number) => typeof t === 'number',
  },
  setup(props, { emit, expose, attrs }) {
    const el = shallowRef<Element | null>(null);
    let current: Player | null = null;
    // Documents unwrapped: a reactive proxy would make every frame's reads slow and tracked.
    const raw = (): ShapeBlendData => {
      const d = toRaw(props.data) as ShapeBlendData;
      if (Array.isArray(d)) return d.map((x) => toRaw(x));
      return isSequence(d) && Array.isArray(d.steps) ? { ...d, steps: toRaw(d.steps).map((x) => toRaw(x)) } : d;
    };
    // A sequence, unwrapped once per `data` (decodeSequence's result is cached per object).
    let rawKey: unknown, rawValue: ShapeBlendData | undefined;
    const data = (): ShapeBlendData => {
      const d = toRaw(props.data);
      if (d !== rawKey) (rawKey = d), (rawValue = raw());
      return rawValue!;
    };
    const seq = () => {
      const d = data();
      return isSequence(d) ? d : undefined;
    };
    // The documents drawn: a sequence's steps (for the view box, the paint, the intrinsic path).
    const docs = (): BlendData => docsOf(data());
    // The intrinsic vertex path: the prop, or loaded on demand after mounting (a server render and
    // the hydrating render must agree, so neither uses a module loaded meanwhile).
    const lazy = shallowRef<VertexPathFn | undefined>();
    const lazyError = shallowRef<unknown>();
    const need = () => needsIntrinsic(docs(), props.path);
    const intrinsic = () => props.intrinsic ?? (need() ? lazy.value : undefined);
    const waiting = () => need() && !intrinsic();
    const fetchIntrinsic = () => {
      if (!waiting()) return;
      const have = loadedIntrinsic();
      if (have) lazy.value = have;
      else loadIntrinsic().then((fn) => (lazy.value = fn), (e: unknown) => (lazyError.value = e));
    };
    // The sequence chunk, loaded on demand once mounted (as the intrinsic path is).
    const chunk = shallowRef<SequenceModule | undefined>();
    const chunkError = shallowRef<unknown>();
    const waitingSeq = () => Boolean(seq()) && !chunk.value;
    const fetchSequence = () => {
      if (!waitingSeq()) return;
      const have = loadedSequence();
      if (have) chunk.value = have;
      else loadSequence().then((m) => (chunk.value = m), (e: unknown) => (chunkError.value = e));
    };
    /** The decoded sequence once the chunk is there (decodeSequence: a FormatError is thrown here). */
    const decoded = () => {
      const s = seq();
      return s && chunk.value ? chunk.value.decodeOnce(s) : undefined;
    };
    let mounted = false;
    onMounted(() => {
      mounted = true;
      fetchIntrinsic();
      fetchSequence();
    });
    watch([() => props.data, () => props.path, () => props.intrinsic], () => mounted && (fetchIntrinsic(), fetchSequence()));
    const live: SequencePlayProps = {
      get progress() { return props.progress; },
      get playing() { return props.playing; },
      get duration() { return props.duration; },
      get easing() { return props.easing as PlayProps['easing']; },
      get steps() { return props.steps; },
      get loop() { return props.loop; },
      get alternate() { return props.alternate; },
      get path() { return props.path; },
      get intrinsic() { return intrinsic(); },
      get reducedMotion() { return props.reducedMotion; },
      get scheduler() { return props.scheduler; },
      onEnd: () => emit('end'),
      onFrame: (t: number) => emit('frame', t),
    };
    const controlled = computed(() => props.progress !== undefined && props.progress !== null);
    const frame = () => {
      const o = { path: props.path, intrinsic: intrinsic() };
      const s = seq(), full = decoded();
      if (s) checkStepTiming(s, props.steps);
      return full ? chunk.value!.sequenceFrame(full, props.progress ?? 0, live, o) : s ? sequenceStandIn(s, props.progress ?? 0, o) : staticFrame(docs(), props.progress ?? 0, o);
    };
    // Progress is read, not watched: later progress goes to the player, not to the vnode's `d`.
    const d = shallowRef(frame());
    watch([() => props.data, () => props.path, () => props.intrinsic, lazy, chunk, () => props.steps], () => (d.value = frame()));
    const viewBox = computed(() => parseViewBox(props.viewBox, () => viewBoxOf(docs(), paintPad(docs(), props))));
    const look = computed((): CanvasLook | undefined => {
      if (!isCanvas(el.value)) return undefined;
      const [width, height] = canvasSize(viewBox.value, props.width, props.height);
      return { viewBox: viewBox.value, width, height, fill: props.fill, stroke: props.stroke, strokeWidth: props.strokeWidth, pixelRatio: props.pixelRatio };
    });
    const lookKey = computed(() => (look.value ? JSON.stringify(look.value) : ''));

    const create = () => {
      current?.destroy();
      // Until the intrinsic path is there the path shows the static frame and nothing plays.
      const full = decoded();
      current = !el.value || waiting() || waitingSeq() ? null : full ? chunk.value!.attachSequence(el.value, full, () => live, look.value) : attachBlend(el.value, docs(), () => live, look.value);
    };
    const recreateOn = [el, () => props.data, controlled, () => props.loop, () => props.path, () => props.intrinsic, lazy, chunk, () => props.reducedMotion, () => props.scheduler, lookKey];
    watch(recreateOn, create, { flush: 'post' });
    // A sequence's step durations place its step boundaries: a controlled frame moves with them.
    watch([() => props.progress, () => props.steps, () => props.duration], () => controlled.value && current?.seek(clampProgress(props.progress)), { flush: 'post' });
    watch(() => props.playing, (p) => {
      if (!current || controlled.value) return;
      if (p) current.play();
      else current.pause();
    }, { flush: 'post' });
    onBeforeUnmount(() => {
      current?.destroy();
      current = null;
    });

    const player: Player = {
      play: () => current?.play(),
      pause: () => current?.pause(),
      seek: (p: number) => current?.seek(clampProgress(p)),
      reverse: () => current?.reverse(),
      destroy: () => current?.destroy(),
      get playing() { return current?.playing ?? false; },
      get progress() { return current?.progress ?? 0; },
    };
    expose({ player });

    return () => {
      // A failed load (a chunk that could not be fetched) is thrown while rendering (errorCaptured, app.config.errorHandler).
      if (lazyError.value !== undefined && waiting()) throw lazyError.value;
      if (chunkError.value !== undefined && waitingSeq()) throw chunkError.value;
      const vb = viewBox.value;
      const a11y = a11yAttrs(attrs, props.title, props.renderer !== 'canvas');
      if (props.renderer === 'canvas') {
        const [w, hh] = canvasSize(vb, props.width, props.height);
        return h('canvas', { ref: el, width: Math.round(w), height: Math.round(hh), style: { width: `${w}px`, height: `${hh}px` }, title: props.title, ...a11y });
      }
      return h('svg', { viewBox: vb.join(' '), width: props.width, height: props.height, ...a11y }, [
        props.title ? h('title', props.title) : null,
        h('path', { ref: el, d: d.value.d, ...pathPaint(docs(), props, d.value.strokeWidth) }),
      ]);
    };
  },
});
