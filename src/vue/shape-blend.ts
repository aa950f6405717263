// ShapeBlend for Vue 3: a blend document drawn as an <svg><path> (default) or on a <canvas>.
// A render function (defineComponent + h), so no SFC compiler is needed.

import { computed, defineComponent, h, onBeforeUnmount, onMounted, shallowRef, toRaw, watch, type PropType } from 'vue';
import type { Player, Scheduler, VertexPathFn } from '../player/index.js';
import { loadedIntrinsic, loadIntrinsic, needsIntrinsic } from '../player/load-intrinsic.js';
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
 */
export const ShapeBlend = defineComponent({
  name: 'ShapeBlend',
  props: {
    /** The blend document, or several played as one timeline. */
    data: { type: [Object, Array] as PropType<BlendData>, required: true },
    progress: { type: Number, default: undefined },
    playing: { type: Boolean, default: true },
    duration: { type: Number, default: undefined },
    easing: { type: [String, Function] as PropType<PlayProps['easing']>, default: undefined },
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
    const docs = (): BlendData => {
      const d = toRaw(props.data) as BlendData;
      return Array.isArray(d) ? d.map((x) => toRaw(x)) : d;
    };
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
    let mounted = false;
    onMounted(() => {
      mounted = true;
      fetchIntrinsic();
    });
    watch([() => props.data, () => props.path, () => props.intrinsic], () => mounted && fetchIntrinsic());
    const live: PlayProps = {
      get progress() { return props.progress; },
      get playing() { return props.playing; },
      get duration() { return props.duration; },
      get easing() { return props.easing as PlayProps['easing']; },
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
    const frame = () => staticFrame(docs(), props.progress ?? 0, { path: props.path, intrinsic: intrinsic() });
    // Progress is read, not watched: later progress goes to the player, not to the vnode's `d`.
    const d = shallowRef(frame());
    watch([() => props.data, () => props.path, () => props.intrinsic, lazy], () => (d.value = frame()));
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
      current = el.value && !waiting() ? attachBlend(el.value, docs(), () => live, look.value) : null;
    };
    const recreateOn = [el, () => props.data, controlled, () => props.loop, () => props.path, () => props.intrinsic, lazy, () => props.reducedMotion, () => props.scheduler, lookKey];
    watch(recreateOn, create, { flush: 'post' });
    watch(() => props.progress, (p) => controlled.value && current?.seek(clampProgress(p)), { flush: 'post' });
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
