// The demo page: pick a pair (or bring your own shapes), watch the least-work blend play, change
// the work coefficients (recomputed in a Web Worker), inspect the correspondence, browse the
// bundled outlines.
//
// URL: `#blend` (default), `#inspector`, `#outlines` choose the view; `?pair=<id>` the pair
// (e.g. `?pair=glyph-g`, `?pair=icon-mdi/cog>bi/gear-fill`); `?only=…` / `?all` open the outlines
// gallery as before (see outlines-view.ts). Text mode: `?pair=text&from=Shape&to=Blend&fonts=
// courier-prime,inter` (fonts by text-fonts.ts id; `pairing=lcs`, `align=center|end` optional).

import { DEFAULT_SOFT_KNOT_FRACTION } from '../src/geom/tolerance.js';
import { DEFAULT_WORK_PARAMS } from '../src/work/work-params.js';
import { DEFAULT_VANISH_SPAN } from '../src/blend/blend-options.js';
import type { FillRule } from '../src/shape/types.js';
import type { BlendDocumentV1 } from '../src/format/types.js';
import type { BlendInsight, InsightOptions } from './blend-insight.js';
import { byId, fmtWork, htmlEl, svgEl } from './dom.js';
import { createInspector } from './inspector-view.js';
import { outlinesRequested, showOutlines } from './outlines-view.js';
import { customPair, galleryPairs, GLYPH_CHARS, glyphPair, iconPair, STROKE_PROVENANCE, strokePair, textPair, type BlendPair, type ShapeSource } from './pairs.js';
import { pathAt } from '../src/player/index.js';
import { intrinsic } from '../src/player/intrinsic.js';
import type { TextEnd, TextInsight, TextRequest } from './text-insight.js';
import { fontPath, TEXT_FONTS, type TextFont } from './text-fonts.js';
import { createStage, type StageSettings, type VertexPath, type Renderer } from './stage.js';
import { shapeFromSvgText } from './svg-file.js';
import { createBlendClient, type BlendJob } from './worker-client.js';
import { animationName } from './export-formats.js';
import { createExportLinks } from './export-links.js';

// ---- state -------------------------------------------------------------------------------

/** A job and how the page names it; `pair` is null for words (their frame comes with the result). */
type PageJob = BlendJob & {
  readonly title: string;
  readonly pair: BlendPair | null;
};

/** The two words of text mode, as the form has them. */
interface Words {
  readonly from: { readonly text: string; readonly font: TextFont };
  readonly to: { readonly text: string; readonly font: TextFont };
  readonly pairing: TextRequest['pairing'];
  readonly align: TextRequest['align'];
}

interface Slider {
  readonly key: keyof InsightOptions;
  readonly label: string;
  readonly symbol: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly value: number;
  readonly hint: string;
}

const SLIDERS: readonly Slider[] = [
  { key: 'stretch', symbol: 'c_s', label: 'stretch', min: 0, max: 8, step: 0.05, value: DEFAULT_WORK_PARAMS.stretch, hint: 'stiffness against changing a span’s length' },
  { key: 'bend', symbol: 'c_b', label: 'bend', min: 0, max: 8, step: 0.05, value: DEFAULT_WORK_PARAMS.bend, hint: 'stiffness against changing a span’s turning' },
  { key: 'kink', symbol: 'c_k', label: 'kink', min: 0, max: 16, step: 0.1, value: DEFAULT_WORK_PARAMS.kink, hint: 'cost of opening or closing a corner' },
  { key: 'travel', symbol: 'c_t', label: 'travel', min: 0, max: 4, step: 0.05, value: DEFAULT_WORK_PARAMS.travel, hint: 'prefers correspondences that move points least (0 = the paper’s model)' },
  { key: 'softKnots', symbol: 'L_max', label: 'soft knots', min: 0, max: 0.2, step: 0.005, value: DEFAULT_SOFT_KNOT_FRACTION, hint: 'soft-knot spacing, a fraction of the shapes’ extent (0 = none)' },
  { key: 'vanishSpan', symbol: 's', label: 'vanish span', min: 0.05, max: 1, step: 0.05, value: DEFAULT_VANISH_SPAN, hint: 'share of the blend in which a part with no partner vanishes (from the start) or appears (until the end); 1 = the whole blend' },
];

const pairs = galleryPairs();
const params = new URLSearchParams(location.search);
let pair: BlendPair = findPair(params.get('pair')) ?? pairs[0];
const options: Record<keyof InsightOptions, number> = Object.fromEntries(SLIDERS.map((s) => [s.key, s.value])) as Record<keyof InsightOptions, number>;
let insight: BlendInsight | null = null;
let shownPair: BlendPair | null = null;
/** The words being blended, when text mode is what the stage shows or is about to (null: `pair`). */
let words: Words | null = null;
let view: 'blend' | 'inspector' | 'outlines' = 'blend';
let exportUrl: string | null = null;
let settings: StageSettings = { path: 'linear', renderer: 'svg', easing: 'easeInOut', duration: 1600, ghosts: true };

function findPair(id: string | null): BlendPair | undefined {
  if (!id) return undefined;
  const known = pairs.find((p) => p.id === id);
  if (known) return known;
  try {
    if (id.startsWith('glyph-')) return glyphPair(id.slice(6));
    if (id.startsWith('icon-')) {
      const [a, b] = id.slice(5).split('>');
      return iconPair(a, b);
    }
    if (id.startsWith('stroke-')) {
      const [a, b] = id.slice(7).split('>');
      return strokePair(a, b);
    }
  } catch {
    // an unknown pair in the URL: fall back to the first one
  }
  return undefined;
}

// ---- the worker --------------------------------------------------------------------------

const status = byId('status');
const client = createBlendClient<PageJob>({
  onBusy(job) {
    status.dataset.state = 'computing';
    status.textContent = `computing ${job.title}…`;
    document.body.classList.add('computing');
  },
  onResult(result, job, wallMs) {
    document.body.classList.remove('computing');
    const p = job.pair ?? wordsPair(job, result.doc);
    insight = result;
    shownPair = p;
    status.dataset.state = 'ready';
    const L = result.lattice;
    const layout = job.kind === 'text' ? `text layout ${(result as TextInsight).layoutMs.toFixed(0)} ms · ` : '';
    const search = job.kind === 'text' ? `least-work searches of ${result.doc.text?.letters.length ?? 0} letter pairs` : 'least-work search';
    status.textContent =
      `${layout}${search} ${result.blendMs.toFixed(0)} ms · analysis ${result.analysisMs.toFixed(0)} ms · ` +
      `${wallMs.toFixed(0)} ms round trip, in a Web Worker` + (L ? ` · ${L.stats.nodes.toLocaleString('en')} lattice nodes relaxed` : '');
    if (job.kind === 'text') {
      const note = byId('text-error');
      const warnings = (result as TextInsight).warnings;
      note.textContent = warnings.join(' ');
      note.className = warnings.length ? 'note warn' : 'note';
    }
    showResult(p, result);
  },
  onError(message, job) {
    document.body.classList.remove('computing');
    status.dataset.state = 'error';
    status.textContent = `cannot blend ${job.title}: ${message}`;
    if (job.pair?.group === 'custom') byId('custom-error').textContent = message;
    if (job.kind === 'text') {
      const note = byId('text-error');
      note.textContent = message;
      note.className = 'note error';
    }
  },
});

function recompute(): void {
  if (words) {
    const end = (w: Words['from']): TextEnd => ({ text: w.text, family: w.font.family, url: new URL(fontPath(w.font.id), document.baseURI).href });
    client.request({
      kind: 'text', title: wordsTitle(words), pair: null,
      from: end(words.from), to: end(words.to), options: { ...options }, pairing: words.pairing, align: words.align,
    });
  } else client.request({ title: pair.title, pair, from: pair.from, to: pair.to, options: { ...options } });
}

// ---- text mode ---------------------------------------------------------------------------------

const wordsTitle = (w: Words) => `“${w.from.text}” → “${w.to.text}”`;

/** The stage's pair for a text blend: its ends as the document draws them, labelled by font and word. */
function wordsPair(job: PageJob, doc: BlendDocumentV1): BlendPair {
  const [from, to] = job.kind === 'text' ? [job.from, job.to] : [null, null];
  const end = (e: TextEnd | null, t: 0 | 1): ShapeSource => ({ label: e ? `${e.family} “${e.text}”` : '', d: pathAt(doc, t, { intrinsic }), fillRule: doc.fillRule });
  // The baseline of shapeFromText's frame: 0.8 em down, the em being the document's height.
  const size = doc.viewBox ? doc.viewBox[3] : 1000;
  return textPair(from && to ? `${from.family} → ${to.family}` : job.title, end(from, 0), end(to, 1), 0.8 * size);
}

const fontById = (id: string | null): TextFont | undefined => TEXT_FONTS.find((f) => f.id === id);

/** The words the form has now. */
function formWords(): Words {
  const value = (id: string) => byId<HTMLInputElement | HTMLSelectElement>(id).value;
  return {
    from: { text: value('text-from'), font: fontById(value('font-from')) ?? TEXT_FONTS[0] },
    to: { text: value('text-to'), font: fontById(value('font-to')) ?? TEXT_FONTS[0] },
    pairing: value('text-pairing') === 'lcs' ? 'lcs' : 'position',
    align: (['start', 'center', 'end'] as const).find((a) => a === value('text-align')) ?? 'start',
  };
}

/** Blends the form's words (text mode), remembering them in the URL. */
function pickWords(): void {
  words = formWords();
  document.querySelectorAll('.pair-card').forEach((c) => c.setAttribute('aria-pressed', 'false'));
  byId<HTMLSelectElement>('glyph-select').value = '';
  byId('text-error').textContent = '';
  const u = new URL(location.href);
  u.search = '';
  const q = u.searchParams;
  q.set('pair', 'text');
  q.set('from', words.from.text);
  q.set('to', words.to.text);
  q.set('fonts', `${words.from.font.id},${words.to.font.id}`);
  if (words.pairing !== 'position') q.set('pairing', words.pairing);
  if (words.align !== 'start') q.set('align', words.align);
  history.replaceState(null, '', u);
  recompute();
}

function bindText(): void {
  const [fontFrom, fontTo] = [byId<HTMLSelectElement>('font-from'), byId<HTMLSelectElement>('font-to')];
  for (const select of [fontFrom, fontTo]) for (const f of TEXT_FONTS) select.append(new Option(f.family, f.id));
  // Defaults: the glyph row's monospace into a sans serif; or what the URL asks for.
  const [a, b] = (params.get('pair') === 'text' ? params.get('fonts') ?? '' : '').split(',');
  fontFrom.value = fontById(a)?.id ?? 'courier-prime';
  fontTo.value = fontById(b)?.id ?? 'inter';
  if (params.get('pair') === 'text') {
    byId<HTMLInputElement>('text-from').value = params.get('from') ?? '';
    byId<HTMLInputElement>('text-to').value = params.get('to') ?? '';
    if (params.get('pairing') === 'lcs') byId<HTMLSelectElement>('text-pairing').value = 'lcs';
    const align = params.get('align');
    if (align === 'center' || align === 'end') byId<HTMLSelectElement>('text-align').value = align;
  }
  byId<HTMLFormElement>('text-form').addEventListener('submit', (e) => {
    e.preventDefault();
    pickWords();
  });
  // Once words are shown, a font, pairing or alignment applies at once.
  for (const id of ['font-from', 'font-to', 'text-pairing', 'text-align']) {
    byId(id).addEventListener('change', () => words && pickWords());
  }
}

// ---- the stage, work, analysis, export ----------------------------------------------------

const playButton = byId<HTMLButtonElement>('play');
const stage = createStage(settings, (playing) => {
  playButton.textContent = playing ? '❚❚ Pause' : '▶ Play';
  playButton.setAttribute('aria-label', playing ? 'Pause' : 'Play');
  playButton.dataset.playing = String(playing);
});
const inspector = createInspector();
const exportLinks = createExportLinks(byId('exports'));

function showResult(p: BlendPair, r: BlendInsight): void {
  // Text mode turns the stage wide (style.css); before the stage measures itself.
  document.body.dataset.mode = p.group === 'text' ? 'text' : 'pairs';
  byId('pair-title').textContent = p.group === 'glyphs' ? `Courier Prime → Tinos ${p.title}` : p.title;
  byId('from-label').textContent = p.from.label;
  byId('to-label').textContent = p.to.label;
  stage.show(p, r.doc);
  drawWork(r.doc);
  drawAnalysis(r);
  updateExport(p, r.doc);
  if (view === 'inspector') inspector.show(p, r);
}

function drawWork(doc: BlendDocumentV1): void {
  const table = byId<HTMLTableElement>('work-table');
  table.dataset.total = String(doc.work.total);
  const body = table.tBodies[0];
  body.replaceChildren();
  const row = (name: string, w: BlendDocumentV1['work'], cls: string) => {
    const tr = htmlEl('tr', cls);
    tr.append(htmlEl('th', undefined, name));
    for (const k of ['stretch', 'bend', 'kink', 'travel', 'total'] as const) tr.append(htmlEl('td', k, fmtWork(w[k])));
    body.append(tr);
  };
  row('blend', doc.work, 'sum');
  doc.contours.forEach((c, k) => {
    const kind = c.depth % 2 ? 'hole' : 'outline';
    const when = c.time ? `, t ${c.time[0]}–${c.time[1]}` : '';
    // The guard's still common ink (ink both ends paint, laid under the blend) and its pieces.
    const how = c.ink === 'shared' ? ' (common ink, still)' : c.source.from === null ? ` (grows${when})` : c.source.to === null ? ` (shrinks${when})` : '';
    row(`${kind} ${k + 1}${how}`, c.work, 'pair');
  });
}

function drawAnalysis(r: BlendInsight): void {
  const list = byId('analysis');
  list.replaceChildren();
  const item = (ok: boolean | null, text: string) => {
    const li = htmlEl('li', ok === null ? 'info' : ok ? 'ok' : 'bad', text);
    list.append(li);
  };
  const a = r.analysis;
  if (!a) {
    item(null, `not analysed: ${r.analysisError ?? 'no analysis'}`);
    return;
  }
  if (!a.endsClean) item(null, 'an end shape crosses itself: crossings below may come from the inputs');
  if (a.clean) item(true, `no contour crosses itself or another in ${a.frames} frames`);
  else {
    item(false, `crossings: ${a.selfCrossingFrames} frames with a self-crossing, ${a.mutualCrossingFrames} with contours crossing` +
      (a.firstCrossingAt !== null ? ` (first at t = ${a.firstCrossingAt.toFixed(2)})` : ''));
  }
  if (Number.isFinite(a.minAreaRatio)) {
    item(a.minAreaRatio >= 0.5, `least area ${(a.minAreaRatio * 100).toFixed(0)} % of the smaller end's, at t = ${a.minAreaRatioAt.toFixed(2)}`);
  }
  item(a.holesKeepWinding, a.holesKeepWinding ? 'holes stay holes' : 'a hole turns into an outline in some frame');
}

function exportDocument(doc: BlendDocumentV1, path: VertexPath): BlendDocumentV1 {
  if (path === 'linear') return doc;
  // The same document blend() writes with { path: 'intrinsic' }: only the recorded paths differ.
  return { ...doc, options: { ...doc.options, path }, contours: doc.contours.map((c) => ({ ...c, path })) };
}

function updateExport(p: BlendPair, doc: BlendDocumentV1): void {
  const link = byId<HTMLAnchorElement>('export');
  const json = JSON.stringify(exportDocument(doc, settings.path), null, 1);
  if (exportUrl) URL.revokeObjectURL(exportUrl);
  exportUrl = URL.createObjectURL(new Blob([json], { type: 'application/json' }));
  link.href = exportUrl;
  const slug = (s: string) => s.replace(/[“”]/g, '').replace(/[^A-Za-z0-9]+/g, '-').replace(/^-|-$/g, '').toLowerCase();
  const base = `${slug(p.from.label)}--${slug(p.to.label)}${settings.path === 'intrinsic' ? '--intrinsic' : ''}`;
  link.download = `${base}.json`;
  link.textContent = `Download the blend document (JSON, ${(json.length / 1024).toFixed(1)} kB)`;
  // The animation files are made from this very text, at the stage's timing (in a worker).
  exportLinks.update({ json, base, name: animationName(base), timing: { duration: settings.duration, easing: settings.easing } });
}

// ---- controls ------------------------------------------------------------------------------

function bindTransport(): void {
  playButton.addEventListener('click', () => (stage.playing ? stage.pause() : stage.play()));
  byId('reverse').addEventListener('click', () => stage.reverse());
  const scrub = byId<HTMLInputElement>('scrub');
  scrub.addEventListener('input', () => stage.seek(Number(scrub.value) / 1000));
  const radios = (name: string, fn: (v: string) => void) =>
    document.querySelectorAll<HTMLInputElement>(`input[name="${name}"]`).forEach((r) => r.addEventListener('change', () => r.checked && fn(r.value)));
  const reconfigure = (s: Partial<StageSettings>) => {
    settings = { ...settings, ...s };
    stage.configure(settings);
    if (insight && shownPair) updateExport(shownPair, insight.doc);
  };
  radios('path', (v) => reconfigure({ path: v as VertexPath }));
  radios('renderer', (v) => reconfigure({ renderer: v as Renderer }));
  byId<HTMLSelectElement>('easing').addEventListener('change', (e) => reconfigure({ easing: (e.target as HTMLSelectElement).value as StageSettings['easing'] }));
  byId<HTMLSelectElement>('duration').addEventListener('change', (e) => reconfigure({ duration: Number((e.target as HTMLSelectElement).value) }));
  byId<HTMLInputElement>('ghosts').addEventListener('change', (e) => reconfigure({ ghosts: (e.target as HTMLInputElement).checked }));
}

function bindSliders(): void {
  const box = byId('sliders');
  const inputs: HTMLInputElement[] = [];
  const show = (s: Slider, out: HTMLOutputElement, v: number) => {
    out.textContent = s.key === 'softKnots' && v === 0 ? 'off' : String(v);
  };
  for (const s of SLIDERS) {
    const label = htmlEl('label', 'slider');
    label.title = s.hint;
    const name = htmlEl('span', 'name');
    name.append(htmlEl('i', undefined, s.symbol), document.createTextNode(` ${s.label}`));
    const input = htmlEl('input');
    Object.assign(input, { type: 'range', id: `c-${s.key}`, min: String(s.min), max: String(s.max), step: String(s.step), value: String(s.value) });
    input.setAttribute('aria-label', `${s.symbol} ${s.label}`);
    const out = htmlEl('output');
    show(s, out, s.value);
    input.addEventListener('input', () => {
      const v = Number(input.value);
      options[s.key] = v;
      show(s, out, v);
      recompute();
    });
    label.append(name, input, out);
    box.append(label);
    inputs.push(input);
  }
  byId('reset').addEventListener('click', () => {
    SLIDERS.forEach((s, i) => {
      inputs[i].value = String(s.value);
      options[s.key] = s.value;
      show(s, inputs[i].nextElementSibling as HTMLOutputElement, s.value);
    });
    recompute();
  });
}

function pick(p: BlendPair): void {
  pair = p;
  words = null;
  document.querySelectorAll<HTMLButtonElement>('.pair-card').forEach((b) => b.setAttribute('aria-pressed', String(b.dataset.pair === p.id)));
  const select = byId<HTMLSelectElement>('glyph-select');
  select.value = p.group === 'glyphs' && !pairs.some((q) => q.id === p.id) ? p.id.slice('glyph-'.length) : '';
  const u = new URL(location.href);
  u.searchParams.set('pair', p.id);
  history.replaceState(null, '', u);
  recompute();
}

function drawPairCards(): void {
  for (const p of pairs) {
    const box = byId(p.group === 'glyphs' ? 'glyph-cards' : p.group === 'strokes' ? 'stroke-cards' : 'icon-cards');
    const b = htmlEl('button', `pair-card ${p.group}`);
    b.type = 'button';
    b.dataset.pair = p.id;
    b.title = `${p.from.label} → ${p.to.label}`;
    b.setAttribute('aria-pressed', String(p.id === pair.id));
    const thumb = (s: ShapeSource, cls: string) => {
      const svg = svgEl('svg', { viewBox: p.viewBox.join(' '), class: cls, 'aria-hidden': 'true' });
      const stroked = s.paint === 'stroke';
      svg.append(svgEl('path', stroked ? { d: s.d, class: 'stroked', 'stroke-width': String(s.stroke?.width ?? 1), 'stroke-linecap': s.stroke?.cap ?? 'round', 'stroke-linejoin': s.stroke?.join ?? 'round' } : { d: s.d, 'fill-rule': s.fillRule }));
      return svg;
    };
    b.append(thumb(p.from, 'from'), htmlEl('span', 'arrow', '→'), thumb(p.to, 'to'), htmlEl('span', 'label', p.group === 'glyphs' ? p.title : p.title.replace(/ → /, '\n')));
    b.addEventListener('click', () => pick(p));
    box.append(b);
  }
  byId('stroke-label').title = STROKE_PROVENANCE;
  const select = byId<HTMLSelectElement>('glyph-select');
  for (const ch of GLYPH_CHARS) select.append(new Option(`Courier Prime “${ch}” → Tinos “${ch}”`, ch));
  select.addEventListener('change', () => {
    if (select.value) pick(glyphPair(select.value));
  });
}

// ---- your own shapes -------------------------------------------------------------------------

/** The stroke of the SVG file last loaded into each end (its width in the scaled units). */
const customStroke: Partial<Record<'from' | 'to', ShapeSource['stroke']>> = {};

function bindCustom(): void {
  for (const end of ['from', 'to'] as const) {
    const area = byId<HTMLTextAreaElement>(`${end}-d`);
    const note = byId(`${end}-note`);
    const fill = byId<HTMLSelectElement>(`${end}-fill`);
    const load = async (file: File) => {
      const r = shapeFromSvgText(await file.text(), file.name);
      area.value = r.d;
      fill.value = r.paint === 'stroke' ? 'stroke' : r.fillRule;
      if (r.stroke) customStroke[end] = r.stroke;
      note.textContent = r.notes.join('; ');
      note.classList.toggle('warn', !r.d || r.notes.some((n) => /skipped|not applied|ignored|no shape|not an SVG|does not parse/i.test(n)));
    };
    byId<HTMLInputElement>(`${end}-file`).addEventListener('change', (e) => {
      const f = (e.target as HTMLInputElement).files?.[0];
      if (f) void load(f);
    });
    const zone = area.closest('.drop') as HTMLElement;
    zone.addEventListener('dragover', (e) => {
      e.preventDefault();
      zone.classList.add('over');
    });
    zone.addEventListener('dragleave', () => zone.classList.remove('over'));
    zone.addEventListener('drop', (e) => {
      e.preventDefault();
      zone.classList.remove('over');
      const f = e.dataTransfer?.files?.[0];
      if (f) void load(f);
      else {
        const text = e.dataTransfer?.getData('text/plain');
        if (text) area.value = text;
      }
    });
  }
  byId('blend-custom').addEventListener('click', () => {
    const err = byId('custom-error');
    err.textContent = '';
    const read = (end: 'from' | 'to'): ShapeSource => {
      const paint = byId<HTMLSelectElement>(`${end}-fill`).value;
      const d = byId<HTMLTextAreaElement>(`${end}-d`).value.trim();
      if (paint !== 'stroke') return { label: `your ${end}`, d, fillRule: paint as FillRule };
      // Typed centre lines without a file get a stroke from customPair.
      return { label: `your ${end}`, d, fillRule: 'nonzero', paint: 'stroke', stroke: customStroke[end] ?? null };
    };
    const a = read('from');
    const b = read('to');
    if (!a.d || !b.d) {
      err.textContent = 'give path data for both ends';
      return;
    }
    let p: BlendPair;
    try {
      p = customPair(a, b);
    } catch (e) {
      err.textContent = (e as Error).message;
      return;
    }
    document.querySelectorAll('.pair-card').forEach((c) => c.setAttribute('aria-pressed', 'false'));
    pair = p;
    words = null;
    recompute();
    window.scrollTo({ top: 0, behavior: 'smooth' });
  });
}

// ---- views ---------------------------------------------------------------------------------------

function setView(v: typeof view): void {
  view = v;
  document.querySelectorAll<HTMLButtonElement>('.tabs [role="tab"]').forEach((t) => t.setAttribute('aria-selected', String(t.dataset.view === v)));
  document.querySelectorAll<HTMLElement>('main.view').forEach((m) => m.toggleAttribute('hidden', m.dataset.view !== v));
  document.body.dataset.view = v;
  if (v === 'outlines') showOutlines();
  if (v === 'inspector' && insight && shownPair) {
    inspector.show(shownPair, insight);
    inspector.redraw();
  }
  if (location.hash !== `#${v}`) history.replaceState(null, '', `${location.pathname}${location.search}#${v}`);
}

function bindTabs(): void {
  document.querySelectorAll<HTMLButtonElement>('.tabs [role="tab"]').forEach((t) => t.addEventListener('click', () => setView(t.dataset.view as typeof view)));
  window.addEventListener('hashchange', () => {
    const h = location.hash.slice(1);
    if (h === 'blend' || h === 'inspector' || h === 'outlines') setView(h);
  });
  window.addEventListener('resize', () => view === 'inspector' && inspector.redraw());
}

drawPairCards();
bindTransport();
bindSliders();
bindCustom();
bindText();
bindTabs();
const h = location.hash.slice(1);
setView(h === 'inspector' || h === 'outlines' || h === 'blend' ? h : outlinesRequested ? 'outlines' : 'blend');
if (params.get('pair') === 'text') pickWords();
else pick(pair);
