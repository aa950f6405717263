// <shape-blend>: a blend document as a custom element, for pages without a framework (and Svelte,
// Angular, …, which set its properties). It uses the player and its framework-neutral glue
// (attach-blend.ts) only, never the precomputation core. Importing this module touches no DOM:
// on a server (no HTMLElement) the class extends a stand-in and is never constructed.

import { a11yAttrs, attachBlend, canvasSize, clampProgress, paintPad, parseViewBox, pathPaint, viewBoxOf, type BlendData, type CanvasLook, type ReducedMotion, type ViewBox } from '../player/attach-blend.js';
import { decodeDrawable } from '../player/decode.js';
import { loadIntrinsic, needsIntrinsic } from '../player/load-intrinsic.js';
import { docsOf, isSequence, loadedSequence, loadSequence, type ShapeBlendData, type SequencePlayProps, type StepTiming } from '../player/load-sequence.js';
import type { BlendSequenceV1 } from '../player/load-sequence.js';
import { FormatError, type Easing, type Player, type Scheduler, type VertexPathFn } from '../player/index.js';
import { A11Y_ATTRIBUTES, DEFAULT_SETTINGS, READERS, type ElementSettings } from './attributes.js';
import { ShapeBlendElementError } from './element-error.js';

const SVG_NS = 'http://www.w3.org/2000/svg';

/** The stylesheet of the shadow root: an inline box as large as its picture, shrinking to fit. */
const STYLE = ':host{display:inline-block;line-height:0;vertical-align:middle}:host([hidden]){display:none}svg,canvas{display:block;max-width:100%;height:auto}';

/** HTMLElement where there is one; elsewhere a stand-in, so that the module can be imported on a server. */
const Base: typeof HTMLElement = typeof HTMLElement === 'undefined' ? (class {} as unknown as typeof HTMLElement) : HTMLElement;

/** The detail of `shapeblend-load`: the document (or documents, or the sequence) now shown. */
export interface ShapeBlendLoadDetail {
  data: ShapeBlendData;
}

/**
 * `<shape-blend src="a.json" duration="800" loop alternate>`, or `el.data = doc`.
 *
 * Attributes (properties mirror them, camelCase): `src` (a blend document's URL, fetched and
 * checked with decodeDrawable), `duration` (ms, [1000]), `easing` (linear, easeIn, easeOut,
 * [easeInOut]; the property also takes a function), `loop` (empty or true: forever; a whole
 * number: that many runs), `alternate`, `paused` (present: not playing; removed: plays on),
 * `progress` (0…1: shows that frame, linear, and does not play), `renderer` ([svg] or canvas),
 * `path` (linear or intrinsic; a document that needs the intrinsic path loads
 * shapeblend/player/intrinsic itself unless the `intrinsic` property gives one),
 * `reduced-motion` ([user], always, never), `width`/`height` (CSS px; a missing side follows the
 * view box's aspect; neither: the view box's own size), `view-box` (default: the documents' box
 * like the React component's), `fill`, `stroke`, `stroke-width` (the components' paint),
 * `step-durations` (a sequence's step durations, comma-separated ms, one per step; the `steps`
 * property takes [{ duration, easing }] like the React and Vue components and wins over it).
 *
 * Sequences (blendSequence's documents, format "shapeblend-sequence", by `src` or `data`) play as
 * one animation: progress runs over the whole sequence (`progress`, seek(), `player.progress`),
 * each step lasts its duration (else `duration`) eased by its easing (else `easing`), a run lasts
 * the steps' sum, reverse() plays it back. The code that decodes (decodeSequence) and plays them
 * is loaded on demand (a dynamic import) the first time a sequence is shown.
 *
 * Methods play(), pause(), seek(p), reverse() (before a document is shown, seek and pause are
 * kept for it); `player` is the live Player, `playing` whether it runs.
 *
 * Events: `shapeblend-load` (a document is shown; detail.data), `shapeblend-end` (a run ended;
 * bubbles), `error` (an ErrorEvent, not bubbling, whose `error` is a FormatError for a document
 * that is not JSON or cannot be drawn, or a ShapeBlendElementError for a failed fetch or an
 * unusable attribute value; `message` names the src). Nothing is thrown.
 *
 * Reduced motion (attachBlend): under reduced motion a run cross-fades from its start shape to
 * its end shape in at most 200 ms, and a morph looping forever stands still.
 *
 * Accessibility: the picture inside is aria-hidden (and focusable="false"). Unlabelled, the
 * element is decorative: it sets aria-hidden="true" on itself; with aria-label, aria-labelledby
 * or title it is an image: it sets role="img" (per a11yAttrs). A role or aria-hidden the page
 * gives wins, and what it set itself goes when it no longer applies.
 *
 * It renders into an open shadow root: `svg`, `path` and `canvas` parts for styling
 * (`shape-blend::part(path) { fill: teal }`); the paint defaults to currentColor.
 */
export class ShapeBlendElement extends Base {
  static get observedAttributes(): string[] {
    return [...Object.keys(READERS), ...A11Y_ATTRIBUTES];
  }

  #settings: ElementSettings = { ...DEFAULT_SETTINGS };
  /** Attribute values reported as unusable (by name), so that each is reported once. */
  #rejected = new Map<string, string | null>();
  #data: ShapeBlendData | null = null;
  /** Counts `data`/`src` changes, so that a sequence decoded after its chunk loaded is not shown over a later one. */
  #generation = 0;
  #steps: readonly StepTiming[] | undefined;
  /** The src the shown data answers (set by a load, or the src current when `data` was set). */
  #dataSrc: string | undefined;
  #fresh = false;
  #easing: Easing | undefined;
  #intrinsic: VertexPathFn | undefined;
  #loadedIntrinsic: VertexPathFn | undefined;
  #scheduler: Scheduler | undefined;
  #player: Player | null = null;
  #loading: AbortController | null = null;
  #pending: { seek?: number; paused?: boolean } = {};
  /** The accessibility attributes this element set on itself (see #a11y). */
  #own = new Map<string, string>();
  #root: ShadowRoot | null = null;

  /** What attachBlend reads, live: duration, easing and alternate on every frame. */
  readonly #live: SequencePlayProps = (() => {
    const el = this;
    return {
      get progress() { return el.#settings.progress; },
      get playing() { return !el.#settings.paused && el.#pending.paused !== true; },
      get duration() { return el.#settings.duration; },
      get steps() { return el.#stepTiming(); },
      get easing() { return el.#easing ?? el.#settings.easing; },
      get loop() { return el.#settings.loop; },
      get alternate() { return el.#settings.alternate; },
      get path() { return el.#settings.path; },
      get intrinsic() { return el.#intrinsic ?? el.#loadedIntrinsic; },
      get reducedMotion() { return el.#settings.reducedMotion; },
      get scheduler() { return el.#scheduler; },
      onEnd: () => el.dispatchEvent(new CustomEvent('shapeblend-end', { bubbles: true })),
    };
  })();

  connectedCallback(): void {
    // Properties set before the element was upgraded (a framework may do that) are own
    // properties that hide the accessors: take them over.
    for (const k of ['data', 'steps', 'easing', 'intrinsic', 'scheduler'] as const) {
      if (Object.prototype.hasOwnProperty.call(this, k)) {
        const v = (this as Record<string, unknown>)[k];
        delete (this as Record<string, unknown>)[k];
        (this as Record<string, unknown>)[k] = v;
      }
    }
    this.#root ??= this.shadowRoot ?? this.attachShadow({ mode: 'open' });
    // Every attribute afresh: an upgrade may not have reported the ones already there.
    for (const name of Object.keys(READERS)) this.#read(name, this.getAttribute(name));
    this.#a11y();
    const { src } = this.#settings;
    if (src && src !== this.#dataSrc && !this.#loading) this.#load(src);
    else this.#build();
  }

  disconnectedCallback(): void {
    this.#loading?.abort();
    this.#loading = null;
    this.#player?.destroy();
    this.#player = null;
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (old === value) return;
    if ((A11Y_ATTRIBUTES as readonly string[]).includes(name)) return this.#a11y();
    const was = this.#settings;
    this.#read(name, value);
    if (!this.isConnected) return;
    const now = this.#settings;
    switch (name) {
      case 'src':
        if (now.src) this.#load(now.src);
        return;
      case 'duration':
      case 'easing':
      case 'alternate':
      case 'step-durations':
        // Read on every frame; a shown frame moves with a sequence's step boundaries.
        if (name !== 'alternate' && isSequence(this.#data)) {
          this.#checkSteps(this.#data);
          if (now.progress !== undefined) this.#player?.seek(clampProgress(now.progress));
        }
        return;
      case 'paused':
        if (now.progress === undefined) now.paused ? this.#player?.pause() : this.#player?.play();
        return;
      case 'progress':
        if (was.progress !== undefined && now.progress !== undefined) return void this.#player?.seek(clampProgress(now.progress));
    }
    this.#build();
  }

  // ——— properties ———

  /**
   * The document(s) shown: set one (or a JSON string, or several as one timeline, or a blend
   * sequence, shown once its code has loaded); null clears.
   */
  get data(): ShapeBlendData | null {
    return this.#data;
  }
  set data(v: ShapeBlendData | string | null) {
    this.#loading?.abort();
    this.#loading = null;
    this.#dataSrc = this.#settings.src;
    const generation = ++this.#generation;
    if (v === null || v === undefined) {
      this.#data = null;
      this.#build();
      return;
    }
    try {
      const value = typeof v === 'string' ? parseOrKeep(v) : v;
      if (isSequence(value)) {
        void this.#showSequence(value, generation);
        return;
      }
      // decodeDrawable checks sizes and drawability up front (a FormatError with its JSON path).
      const docs = typeof v === 'string' ? decodeDrawable(v) : Array.isArray(v) ? v.map((d) => decodeDrawable(d)) : decodeDrawable(v);
      this.#show(docs);
    } catch (e) {
      this.#fail(e);
    }
  }

  /**
   * A sequence's per-step timing, [{ duration, easing }] one per step (property only; wins over
   * the `step-durations` attribute).
   */
  get steps(): readonly StepTiming[] | undefined { return this.#steps; }
  set steps(v: readonly StepTiming[] | undefined) {
    this.#steps = v ?? undefined;
    if (isSequence(this.#data)) {
      this.#checkSteps(this.#data);
      const p = this.#settings.progress;
      if (p !== undefined) this.#player?.seek(clampProgress(p));
    }
  }

  get src(): string { return this.getAttribute('src') ?? ''; }
  set src(v: string) { this.setAttribute('src', v); }

  get duration(): number | null { return this.#settings.duration ?? null; }
  set duration(v: number | null) { this.#reflect('duration', v); }

  /** A named easing (reflected) or a function (property only). */
  get easing(): string | Easing | null { return this.#easing ?? this.#settings.easing ?? null; }
  set easing(v: string | Easing | null) {
    if (typeof v === 'function') {
      this.#easing = v;
      this.removeAttribute('easing');
    } else {
      this.#easing = undefined;
      this.#reflect('easing', v);
    }
  }

  get loop(): boolean | number { return this.#settings.loop; }
  set loop(v: boolean | number) {
    if (v === false || v === null || v === undefined) this.removeAttribute('loop');
    else this.setAttribute('loop', v === true ? '' : String(v));
  }

  get alternate(): boolean { return this.#settings.alternate; }
  set alternate(v: boolean) { this.toggleAttribute('alternate', Boolean(v)); }

  get paused(): boolean { return this.#settings.paused; }
  set paused(v: boolean) { this.toggleAttribute('paused', Boolean(v)); }

  /** The progress shown while controlled (the `progress` attribute), else null. */
  get progress(): number | null { return this.#settings.progress ?? null; }
  set progress(v: number | null) { this.#reflect('progress', v); }

  get renderer(): 'svg' | 'canvas' { return this.#settings.renderer; }
  set renderer(v: 'svg' | 'canvas') { this.setAttribute('renderer', v); }

  get path(): 'linear' | 'intrinsic' | null { return this.#settings.path ?? null; }
  set path(v: 'linear' | 'intrinsic' | null) { this.#reflect('path', v); }

  /** The intrinsic vertex path (`intrinsic` from shapeblend/player/intrinsic); loaded on demand if unset. */
  get intrinsic(): VertexPathFn | undefined { return this.#intrinsic; }
  set intrinsic(v: VertexPathFn | undefined) {
    this.#intrinsic = v;
    if (this.isConnected) this.#build();
  }

  get reducedMotion(): ReducedMotion { return this.#settings.reducedMotion; }
  set reducedMotion(v: ReducedMotion) { this.setAttribute('reduced-motion', v === true ? 'user' : v === false ? 'never' : v); }

  get width(): number | null { return this.#settings.width ?? null; }
  set width(v: number | null) { this.#reflect('width', v); }
  get height(): number | null { return this.#settings.height ?? null; }
  set height(v: number | null) { this.#reflect('height', v); }

  /** The view box in use ("x y w h" given, or the documents' box), or null before a document is shown. */
  get viewBox(): string | null { return this.#settings.viewBox ?? (this.#data ? this.#viewBox(this.#data).join(' ') : null); }
  set viewBox(v: string | null) { this.#reflect('view-box', v); }

  get fill(): string | null { return this.#settings.fill ?? null; }
  set fill(v: string | null) { this.#reflect('fill', v); }
  get stroke(): string | null { return this.#settings.stroke ?? null; }
  set stroke(v: string | null) { this.#reflect('stroke', v); }
  get strokeWidth(): number | null { return this.#settings.strokeWidth ?? null; }
  set strokeWidth(v: number | null) { this.#reflect('stroke-width', v); }

  /** The clock (requestAnimationFrame by default), e.g. a fake one in tests. */
  get scheduler(): Scheduler | undefined { return this.#scheduler; }
  set scheduler(v: Scheduler | undefined) {
    this.#scheduler = v;
    if (this.isConnected) this.#build();
  }

  /** The live player, or null while no document is shown. */
  get player(): Player | null { return this.#player; }
  get playing(): boolean { return this.#player?.playing ?? false; }

  // ——— methods ———

  play(): void {
    if (this.#player) this.#player.play();
    else this.#pending.paused = false;
  }
  pause(): void {
    if (this.#player) this.#player.pause();
    else this.#pending.paused = true;
  }
  /** Shows timeline progress p ∈ [0, 1] (clamped; before easing). */
  seek(p: number): void {
    if (this.#player) this.#player.seek(clampProgress(p));
    else this.#pending.seek = clampProgress(p);
  }
  reverse(): void {
    this.#player?.reverse();
  }

  // ——— inside ———

  /** Takes one attribute's value into the settings; a value it cannot use is reported once and gives the default. */
  #read(name: string, value: string | null): void {
    try {
      this.#settings = { ...this.#settings, ...READERS[name](value) };
      this.#rejected.delete(name);
    } catch (e) {
      this.#settings = { ...this.#settings, ...READERS[name](null) };
      if (this.#rejected.get(name) !== value) this.#fail(e);
      this.#rejected.set(name, value);
    }
  }

  #reflect(name: string, v: string | number | null | undefined): void {
    if (v === null || v === undefined) this.removeAttribute(name);
    else this.setAttribute(name, String(v));
  }

  #viewBox(data: ShapeBlendData): ViewBox {
    const s = this.#settings;
    const docs = docsOf(data);
    return parseViewBox(s.viewBox, () => viewBoxOf(docs, paintPad(docs, s)));
  }

  /** Fetches `url` (relative to the document), checks it and shows it; a later load or `data` wins. */
  async #load(url: string): Promise<void> {
    this.#loading?.abort();
    const ac = new AbortController();
    this.#loading = ac;
    try {
      let res: Response;
      try {
        res = await fetch(new URL(url, document.baseURI), { signal: ac.signal });
      } catch (e) {
        throw new ShapeBlendElementError('fetch-failed', url, e instanceof Error ? e.message : String(e), undefined, e);
      }
      if (!res.ok) throw new ShapeBlendElementError('fetch-failed', url, `HTTP ${res.status}${res.statusText ? ` ${res.statusText}` : ''}`, res.status);
      const text = await res.text();
      if (ac.signal.aborted) return;
      const value = parseOrKeep(text);
      // A sequence: its chunk first (decodeSequence, the sequence player), then as a document.
      const chunk = isSequence(value) ? await loadSequence() : undefined;
      if (ac.signal.aborted) return;
      this.#loading = null;
      this.#dataSrc = url;
      ++this.#generation;
      this.#show(chunk ? chunk.decodeOnce(value as BlendSequenceV1) : decodeDrawable(text));
    } catch (e) {
      if (ac.signal.aborted) return;
      this.#loading = null;
      this.#fail(e, url);
    }
  }

  /** Loads the sequence chunk, decodes `seq` with decodeSequence and shows it, unless `data` or `src` changed meanwhile. */
  async #showSequence(seq: unknown, generation: number): Promise<void> {
    try {
      const chunk = await loadSequence();
      if (generation !== this.#generation) return;
      this.#show(chunk.decodeOnce(seq as BlendSequenceV1));
    } catch (e) {
      if (generation === this.#generation) this.#fail(e);
    }
  }

  /**
   * The per-step timing in use: the `steps` property, else durations from `step-durations`;
   * undefined when neither is given or (reported by #checkSteps) their count is not the sequence's.
   */
  #stepTiming(): readonly StepTiming[] | undefined {
    const n = isSequence(this.#data) ? this.#data.steps.length : -1;
    const given = this.#steps ?? this.#settings.stepDurations?.map((duration) => ({ duration }));
    return given && given.length === n ? given : undefined;
  }

  /** Reports per-step timing whose count is not the sequence's step count (once per value). */
  #checkSteps(seq: { steps: readonly unknown[] }): void {
    const n = seq.steps.length;
    const prop = this.#steps !== undefined;
    const count = prop ? this.#steps!.length : this.#settings.stepDurations?.length;
    if (count === undefined || count === n) return;
    const name = prop ? 'steps' : 'step-durations';
    const value = prop ? `${count} entries` : this.getAttribute('step-durations');
    if (this.#rejected.get(name) === value) return;
    this.#rejected.set(name, value);
    this.#fail(new ShapeBlendElementError('bad-attribute', name, `${count} ${prop ? 'entries' : 'durations'} for a sequence of ${n} steps (one per step); every step lasts \`duration\` instead`));
  }

  #show(data: ShapeBlendData): void {
    this.#data = data;
    this.#fresh = true;
    this.#build();
  }

  /** Reports `error` as an ErrorEvent (after the current task's listeners are in place). */
  #fail(error: unknown, src?: string): void {
    const e = error instanceof FormatError || error instanceof ShapeBlendElementError ? error : new FormatError('bad-structure', '$', error instanceof Error ? error.message : String(error));
    const message = src && !(e instanceof ShapeBlendElementError) ? `<shape-blend> src "${src}": ${e.message}` : e.message;
    queueMicrotask(() => this.dispatchEvent(new ErrorEvent('error', { error: e, message })));
  }

  /**
   * The host's semantics as attributes (so that every tool that reads roles from the DOM agrees):
   * decorative, aria-hidden="true"; labelled, role="img"; never overriding one the page gave.
   * The ones set here are remembered, and removed when they no longer apply.
   */
  #a11y(): void {
    const given: Record<string, string> = {};
    for (const a of A11Y_ATTRIBUTES) {
      const v = this.getAttribute(a);
      if (v !== null && this.#own.get(a) !== v) given[a] = v;
    }
    const out = a11yAttrs(given, given.title, false);
    for (const a of ['role', 'aria-hidden'] as const) {
      const want = given[a] === undefined ? out[a] : undefined;
      if (want !== undefined && this.getAttribute(a) !== want) {
        this.#own.set(a, want);
        this.setAttribute(a, want);
      } else if (want === undefined && this.#own.has(a)) {
        const mine = this.#own.get(a) === this.getAttribute(a);
        this.#own.delete(a);
        if (mine) this.removeAttribute(a);
      }
    }
  }

  /** (Re)creates the picture and its player from the settings and the data. */
  #build(): void {
    this.#player?.destroy();
    this.#player = null;
    const root = this.#root;
    if (!root) return;
    const style = document.createElement('style');
    style.textContent = STYLE;
    const data = this.#data;
    if (!this.isConnected || !data) {
      root.replaceChildren(style);
      return;
    }
    const s = this.#settings;
    const docs: BlendData = docsOf(data);
    if (!this.#intrinsic && !this.#loadedIntrinsic && needsIntrinsic(docs, s.path)) {
      // Only documents that chose the intrinsic path pay for it (0.9 KB), once.
      loadIntrinsic().then(
        (fn) => {
          this.#loadedIntrinsic = fn;
          if (this.#data === data) this.#build();
        },
        (e) => this.#fail(e),
      );
      return;
    }
    const vb = this.#viewBox(data);
    const [w, h] = canvasSize(vb, s.width, s.height);
    let target: Element;
    let picture: Element;
    let look: CanvasLook | undefined;
    if (s.renderer === 'canvas') {
      const canvas = document.createElement('canvas');
      canvas.setAttribute('part', 'canvas');
      canvas.style.width = `${w}px`;
      canvas.style.height = `${h}px`;
      look = { viewBox: vb, width: w, height: h, fill: s.fill, stroke: s.stroke, strokeWidth: s.strokeWidth };
      picture = target = canvas;
    } else {
      const svg = document.createElementNS(SVG_NS, 'svg');
      svg.setAttribute('part', 'svg');
      svg.setAttribute('viewBox', vb.join(' '));
      svg.setAttribute('width', String(w));
      svg.setAttribute('height', String(h));
      svg.setAttribute('focusable', 'false');
      const path = document.createElementNS(SVG_NS, 'path');
      path.setAttribute('part', 'path');
      for (const [k, v] of Object.entries(pathPaint(docs, s, undefined))) if (v !== undefined) path.setAttribute(k, String(v));
      svg.append(path);
      picture = svg;
      target = path;
    }
    // The host carries the semantics (#a11y); the picture itself is never announced.
    picture.setAttribute('aria-hidden', 'true');
    root.replaceChildren(style, picture);
    try {
      const chunk = isSequence(data) ? loadedSequence() : undefined;
      if (chunk) this.#checkSteps(data as BlendSequenceV1);
      // A sequence is shown only once decoded, so its chunk is there.
      this.#player = chunk ? chunk.attachSequence(target, data as BlendSequenceV1, () => this.#live, look) : attachBlend(target, docs, () => this.#live, look);
    } catch (e) {
      root.replaceChildren(style);
      this.#fail(e, s.src);
      return;
    }
    const { seek } = this.#pending;
    this.#pending = {};
    if (seek !== undefined) this.#player.seek(seek);
    if (this.#fresh) {
      this.#fresh = false;
      this.dispatchEvent(new CustomEvent<ShapeBlendLoadDetail>('shapeblend-load', { detail: { data } }));
    }
  }
}

/** JSON text parsed, or the text itself where it is not JSON (decodeDrawable then names the error). */
function parseOrKeep(text: string): unknown {
  try {
    return JSON.parse(text);
  } catch {
    return text;
  }
}
