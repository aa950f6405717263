// Centre lines of filled bands: a line icon drawn as filled outlines (outlined strokes) read back
// as the strokes it was outlined from, so that it can be blended as centre lines at one width
// and keep its line weight (docs/design.md §6.9).
//
// The ink is thinned to its skeleton on a lattice of cells about a fourteenth of the line wide
// (Zhang & Suen 1984, "A fast parallel algorithm for thinning digital patterns", CACM 27(3)),
// the skeleton is read as a graph, spurs (the medial axis's branches into convex corners) are
// pruned, the graph's edges are joined into strokes through junctions along their straightest
// continuation, each stroke's points are moved to the middle of the band by casting rays across
// it to the exact outline, and the points are fitted with cubic Béziers (Schneider 1990,
// "An algorithm for automatically fitting digitized curves", Graphics Gems; the fit-curve
// package). The caps and joins are chosen by how well the stroked lines repaint the ink.

import fitCurveModule from 'fit-curve';
import { fillEdges, inkPolylines, overlapArea, scanEdges, strokeEdges, type InkLattice, type InkSpans, type InkStroke } from './ink-raster.js';
import { lineWeight, type ThicknessSpread } from './line-weight.js';
import { pointSegmentDistanceSquared } from './point-segment-distance-squared.js';
import { buildShape } from '../shape/build-shape.js';
import { contoursBounds } from '../shape/control-bounds.js';
import type { CubicContour, FillRule } from '../shape/types.js';
import type { Polyline } from '../shape/polyline.js';

type FitCubic = (points: number[][], left: number[], right: number[], error: number) => number[][][];
// fit-curve is a UMD module: its functions hang off the default export (CommonJS interop).
const fitCubic: FitCubic = ((fitCurveModule as unknown as { fitCubic?: FitCubic }).fitCubic
  ?? (fitCurveModule as unknown as { default: { fitCubic: FitCubic } }).default.fitCubic);

/** Centre lines that repaint a filled band shape, and how they are stroked. */
export interface CentreLines {
  /** The centre lines (open, or closed where the band is a ring), in the input's coordinates. */
  readonly lines: CubicContour[];
  /** The stroke width (the bands' width). */
  readonly width: number;
  readonly cap: InkStroke['cap'];
  readonly join: InkStroke['join'];
  /**
   * How well the stroked lines repaint the input: |S ∩ F| / |S ∪ F| of the stroked ink S and the
   * filled ink F, on a lattice of FIDELITY_RESOLUTION lines.
   */
  readonly fidelity: number;
}

/** Cells across a band's width for the skeleton (a cell is 7 % of the line; 20 cells cost 1.5 times as much and repaint no better on the tune half of the toggle corpus). */
const CELLS_PER_WIDTH = 14;
/** Most cells across the shape's box (bounds the work for hairlines in a large box). */
const MAX_CELLS = 1200;
/**
 * Most ray tests (samples × outline edges) a reading may take, about 0.2 s: a 24-unit icon takes
 * about 10⁵. Past it (tens of thousands of edges, or lines a few cells wide across a huge box)
 * there are no centre lines, and the filled blend stays.
 */
const MAX_RAY_WORK = 4e7;
/** Lines of the lattice on which the repainted ink is compared with the input's. */
const FIDELITY_RESOLUTION = 256;
/** Edges from an end to a junction shorter than this many widths are spurs (a medial axis's branch into a convex corner). */
const SPUR_WIDTHS = 0.9;
/**
 * …and so are edges up to CORNER_SPUR_WIDTHS long whose end comes within CORNER_CLEARANCE widths
 * of the outline: the branch into a sharp mitred corner is (w/2)/sin(α/2) long for a corner of
 * angle α (0.83 widths at 74°, 2.9 at 20°) and ends in the corner, while a line's own end stays
 * about half a width inside its cap.
 */
const CORNER_SPUR_WIDTHS = 3;
const CORNER_CLEARANCE = 0.3;
/**
 * A corner is made sharp only where the sharp corner lies inside the ink at least this many
 * widths from the outline (a mitred corner's lies half a width in; a rounded corner's, the
 * centre line itself turning on an arc, lies outside the ink or near its edge).
 */
const CORNER_DEPTH = 0.35;
/** Junctions joined by an edge shorter than this many widths are one (an X thins to two junctions a little apart). */
const JUNCTION_WIDTHS = 0.6;
/** Two edges at a junction continue each other when they turn by less than this (radians). */
const CONTINUE_TURN = (45 * Math.PI) / 180;
/** A stroke turns a corner where its direction over ± a half width turns by more than this (radians). */
const CORNER_TURN = (40 * Math.PI) / 180;
/** The stroke styles tried, the commonest first: the caps and joins that icon sets outline their strokes with. */
const STYLES: readonly InkStroke[] = [
  { cap: 'butt', join: 'miter' }, { cap: 'round', join: 'round' }, { cap: 'square', join: 'miter' },
  { cap: 'butt', join: 'round' }, { cap: 'round', join: 'miter' },
];

/**
 * The centre lines of a filled shape drawn in bands of one width, in the stroke style that
 * repaints it best, or null where there is nothing to read: no ink, nothing but dots, a width
 * under four of the at most MAX_CELLS cells across, no skeleton, or more ray tests than
 * MAX_RAY_WORK. How well the lines repaint the ink is `fidelity`: whether they are bands of one
 * width at all is the caller's to judge (band-blend.ts asks for 0.95).
 *
 * @param contours - the filled contours (closed), in any coordinates
 * @param fillRule - how they fill
 * @returns the lines, their stroke and how well they repaint the ink
 */
export function centreLines(contours: readonly CubicContour[], fillRule: FillRule): CentreLines | null {
  return centreLineStyles(contours, fillRule)?.[0] ?? null;
}

/**
 * {@link centreLines} in every stroke style tried (STYLES: butt caps and miter joins, round
 * caps and joins, …), the best repainting first: two shapes blended as one stroke document
 * share one style, the one both repaint best.
 *
 * @param atLeast - where given, null also when no style could repaint the ink this well: the
 * unfitted lines of every style repaint it less well than `atLeast − SCREEN_MARGIN` (no fit is
 * made then, most of the cost of a shape that is no bands)
 */
export function centreLineStyles(contours: readonly CubicContour[], fillRule: FillRule, atLeast?: number): CentreLines[] | null {
  return readStyles(contours, fillRule, atLeast);
}

/**
 * A shape's centre lines read in stages: what it costs least to refuse first. Made, the
 * reading has measured the bands' first width and the spread of their thickness; `screen()` is
 * the best fidelity of the unfitted lines over the stroke styles (what centreLineStyles'
 * `atLeast` is compared with, less SCREEN_MARGIN), null where no lines can be read; `styles()`
 * fits them and returns what centreLineStyles returns. Each stage runs once, when first asked
 * for. Two shapes blended as one stroke document are then both measured, then both screened,
 * before either is fitted: a fit is most of a reading's cost, and it is wasted when the other
 * end is no band.
 */
export interface StagedCentreLines {
  /**
   * How far the bands' thickness spreads: its 90th percentile over its 10th (lineWeight's
   * `spread`, at least 1). Of two ends where one screen fails, the one that spreads more is the
   * one that fails, mostly (5 of the 6 such pairs in the benchmarks): bandInputs screens it first.
   */
  readonly spread: number;
  screen(): number | null;
  /** Whether the screen lets the lines through to their fits: it read some, no less than `atLeast` − SCREEN_MARGIN (any, made without `atLeast`). */
  passes(): boolean;
  styles(): CentreLines[] | null;
}

/**
 * {@link StagedCentreLines} of a shape, or null where it has no bands to read, or, with
 * `atLeast` of MIN_SPREAD_FIDELITY or more, where its thickness spreads too far for one stroke
 * width to repaint it that well (MAX_SPREAD).
 */
export function stagedCentreLines(contours: readonly CubicContour[], fillRule: FillRule, atLeast?: number): StagedCentreLines | null {
  const { minX, minY, maxX, maxY } = contoursBounds(contours);
  const size = Math.max(maxX - minX, maxY - minY);
  if (!(size > 0) || !Number.isFinite(size)) return null;
  const outline = inkPolylines(contours, size / 8000);
  const edges = fillEdges(outline);
  // Filled dots (a wifi icon's, a keyhole, a badge) are no bands: they are set aside, measured
  // and drawn as rings (dotRings); the bands are the rest.
  const round = roundDots(contours, outline, fillRule);
  const bands = round.length === 0 ? outline : outline.filter((_, i) => !round.some((d) => d.index === i));
  if (bands.length === 0) return null;
  const bandEdges = round.length === 0 ? edges : fillEdges(bands);
  // A first width: the mean local thickness of the bands on a 512-line lattice (the rays measure it exactly below).
  const h = size / 512;
  const wl: InkLattice = { ox: minX - 2 * h, oy: minY - 2 * h, h };
  const spread: ThicknessSpread = { p10: 0, p90: 0 };
  const w0 = lineWeight(scanEdges(bandEdges, wl, 0, Math.ceil((maxY - minY) / h) + 4, fillRule, false, size * 1e-12), wl, 2, spread);
  if (!(w0 > 0)) return null;
  if (atLeast !== undefined && atLeast >= MIN_SPREAD_FIDELITY && spread.p90 > MAX_SPREAD * spread.p10) return null;
  const s = Math.max(w0 / CELLS_PER_WIDTH, size / MAX_CELLS);
  if (w0 / s < 4) return null;
  let read: ReturnType<typeof readLines> | undefined;
  const lines = () => (read === undefined ? (read = readLines(fillRule, { minX, minY, maxX, maxY, size, outline, edges, round, bandEdges, w0, s })) : read);
  const screen = () => lines()?.screen() ?? null;
  return {
    spread: spread.p90 / spread.p10,
    screen,
    passes: () => {
      const x = screen();
      return x !== null && (atLeast === undefined || x >= atLeast - SCREEN_MARGIN);
    },
    styles: () => lines()?.styles() ?? null,
  };
}

/**
 * Most the thickness of a shape that one stroke width may repaint at MIN_SPREAD_FIDELITY may
 * spread: its 90th percentile over its 10th, over the painted cells (lineWeight's `spread`).
 * Where a tenth of the ink is more than twice as thick as another tenth, a stroke of the thin
 * part's width leaves half of the thick part across unpainted, and one of the thick part's
 * width paints the thin part twice over, so no width repaints it at 0.95 (about 5 % of the ink
 * is lost or added either way). Of 591 filled shapes the benchmarks read (the toggles, the icon
 * sets, the glyph and icon pairs), the 196 that repaint at 0.95 spread at most 1.55; the 181
 * that spread past 2 repaint at most 0.916 (a serif face's glyphs spread 2–4, its stems being
 * thick and its hairlines thin).
 */
export const MAX_SPREAD = 2;
/** Least `atLeast` for which the spread refuses a shape before its lines are read. */
export const MIN_SPREAD_FIDELITY = 0.95;

/**
 * The screen's fidelity (screenFidelity) and the best fitted style's, on the same reading, or
 * null where there is nothing to read. For tests and benchmarks of SCREEN_MARGIN.
 * @internal
 */
export function screenAndFitted(contours: readonly CubicContour[], fillRule: FillRule): { screen: number; fitted: number } | null {
  let screen = NaN;
  const styles = readStyles(contours, fillRule, undefined, (f) => (screen = f));
  return styles ? { screen, fitted: styles[0].fidelity } : null;
}

function readStyles(contours: readonly CubicContour[], fillRule: FillRule, atLeast: number | undefined, probe?: (screen: number) => void): CentreLines[] | null {
  const staged = stagedCentreLines(contours, fillRule, atLeast);
  if (!staged) return null;
  if (probe) {
    const screen = staged.screen();
    if (screen === null) return null;
    probe(screen);
  }
  return atLeast === undefined || staged.passes() ? staged.styles() : null;
}

/** What stagedCentreLines measured before the lines: the box, the outline and its edges (all, and the bands' without the dots), the first width w0 and the grid's cell size s. */
interface FirstReading {
  readonly minX: number;
  readonly minY: number;
  readonly maxX: number;
  readonly maxY: number;
  readonly size: number;
  readonly outline: ReturnType<typeof inkPolylines>;
  readonly edges: ReturnType<typeof fillEdges>;
  readonly round: ReturnType<typeof roundDots>;
  readonly bandEdges: ReturnType<typeof fillEdges>;
  readonly w0: number;
  readonly s: number;
}

/** The centre lines of the bands of a first reading, on a grid of its cells: the skeleton, the strokes centred, their screen and their fits (each once). */
function readLines(fillRule: FillRule, first: FirstReading): { screen: () => number; styles: () => CentreLines[] } | null {
  const { minX, minY, maxX, maxY, size, outline, edges, round, bandEdges, w0, s } = first;
  // The grid: cell (c, r) has centre (ox + (c + ½)s, oy + (r + ½)s); two empty cells of margin.
  const ox = minX - 2 * s, oy = minY - 2 * s;
  const W = Math.ceil((maxX - minX) / s) + 4, H = Math.ceil((maxY - minY) / s) + 4;
  const spans = scanEdges(bandEdges, { ox, oy, h: s }, 0, H, fillRule, false, size * 1e-12);
  const grid = new Uint8Array(W * H);
  for (let r = 0; r < H; r++) {
    for (let k = spans.offsets[r]; k < spans.offsets[r + 1]; k++) {
      const a = Math.max(1, Math.ceil((spans.xs[2 * k] - ox) / s - 0.5)), b = Math.min(W - 1, Math.ceil((spans.xs[2 * k + 1] - ox) / s - 0.5));
      for (let c = a; c < b; c++) grid[r * W + c] = 1;
    }
  }
  const painted = grid.slice();
  thin(grid, W, H);
  const graph = skeletonGraph(grid, W, H);
  if (graph.edges.length === 0) return null;
  const toUser = (p: number): [number, number] => [ox + ((p % W) + 0.5) * s, oy + (Math.floor(p / W) + 0.5) * s];
  const segs = outlineSegments(outline);
  simplifyGraph(graph, w0 / s, W, (p) => clearance(segs, ...toUser(p)) / s);
  const strokes = joinStrokes(graph, toUser, w0);
  if (strokes.length === 0) return null;
  // Bounded work: every sample casts its rays against every outline edge.
  let length = 0;
  for (const st of strokes) for (let i = 1; i < st.points.length; i++) length += Math.hypot(st.points[i][0] - st.points[i - 1][0], st.points[i][1] - st.points[i - 1][1]);
  if ((length / (w0 / 4)) * (segs.length / 4) > MAX_RAY_WORK) return null;
  // Each stroke's points moved to the middle of its band; the width measured across it.
  const widths: number[] = [];
  const centred = strokes.map((st) => centre(st, segs, w0, widths));
  const width = widths.length >= 3 ? median(widths) : w0;
  // The caps and joins that repaint the ink best (ends extended or drawn in to match the cap).
  const judge = fidelityJudge(edges, fillRule, minX, minY, size, width);
  // A point lies in the middle of a band: on a painted cell, at least CORNER_DEPTH widths from the outline.
  const deep = (x: number, y: number): boolean => {
    const c = Math.floor((x - ox) / s), r = Math.floor((y - oy) / s);
    return c >= 0 && c < W && r >= 0 && r < H && painted[r * W + c] === 1 && clearance(segs, x, y) >= CORNER_DEPTH * width;
  };
  // Stable order on ties: the commonest style first.
  const rings = round.flatMap((d) => dotRings(d, width));
  // The lines depend on the cap only (where the ends stop), so each cap's are cut and fitted once.
  const piecesByCap = new Map<InkStroke['cap'], StrokePieces[]>();
  const piecesOf = (cap: InkStroke['cap']): StrokePieces[] => {
    let p = piecesByCap.get(cap);
    if (!p) piecesByCap.set(cap, (p = centred.map((st) => strokePieces(extendEnds(st, segs, width, cap), width, deep))));
    return p;
  };
  let screen: number | undefined;
  let styles: CentreLines[] | undefined;
  return {
    screen: () => (screen ??= screenFidelity(piecesOf, rings, judge)),
    styles: () => {
      if (styles) return styles;
      const byCap = new Map<InkStroke['cap'], CubicContour[]>();
      const fits = new Map<string, number[][][]>();
      return (styles = STYLES.map((style) => {
        let lines = byCap.get(style.cap);
        // (A stroke of no length, which no fit makes a segment of, is left out.)
        if (!lines) byCap.set(style.cap, (lines = [...piecesOf(style.cap).map((p) => fitPieces(p, width, fits)).filter((l) => l.points.length >= 8), ...rings]));
        return { lines, width, cap: style.cap, join: style.join, fidelity: judge.lines(lines, style) };
      }).sort((a, b) => b.fidelity - a.fidelity));
    },
  };
}

/**
 * Fidelity the fitted lines may lose or gain against the polylines they are fitted to
 * (screenFidelity), with room to spare: the fit follows its points to within a fortieth of the
 * width, so the stroked band moves by at most 5 % of its area, and the cubics run smoothly
 * between points a quarter width apart.
 */
export const SCREEN_MARGIN = 0.08;

/**
 * The best fidelity over the stroke styles of the polylines the fits would follow (the same
 * pieces, not fitted): a screen, within SCREEN_MARGIN of the fitted lines' own (a property
 * test holds it to that on icons and glyphs), that costs no fit.
 */
function screenFidelity(
  piecesOf: (cap: InkStroke['cap']) => StrokePieces[], rings: readonly CubicContour[], judge: ReturnType<typeof fidelityJudge>,
): number {
  const ringLines = inkPolylines(rings, judge.tolerance);
  let best = 0;
  for (const style of STYLES) {
    const lines = piecesOf(style.cap).map(piecesPolyline).filter((l) => l.vertices.length >= 4);
    best = Math.max(best, judge.polylines([...lines, ...ringLines], style));
  }
  return best;
}

/**
 * Zhang–Suen thinning in place: painted cells (1) are peeled in two alternating sub-passes until
 * none can go, leaving 8-connected lines one cell wide that keep the ink's connectivity and
 * holes. The grid's border cells must be unpainted. Only painted cells are visited.
 */
function thin(g: Uint8Array, W: number, H: number): void {
  let live: number[] = [];
  for (let y = 1; y < H - 1; y++) for (let x = 1; x < W - 1; x++) if (g[y * W + x]) live.push(y * W + x);
  const gone: number[] = [];
  for (let changed = true; changed;) {
    changed = false;
    for (let pass = 0; pass < 2; pass++) {
      gone.length = 0;
      for (const p of live) {
        if (!g[p]) continue;
        const p2 = g[p - W], p3 = g[p - W + 1], p4 = g[p + 1], p5 = g[p + W + 1], p6 = g[p + W], p7 = g[p + W - 1], p8 = g[p - 1], p9 = g[p - W - 1];
        const b = p2 + p3 + p4 + p5 + p6 + p7 + p8 + p9;
        // At least 3 neighbours, not 2 (Lü & Wang 1986, "A comment on ‘A fast parallel algorithm for
        // thinning digital patterns’", CACM 29(3)): with 2, bands at 45° thin away altogether.
        if (b < 3 || b > 6) continue;
        const a = (+(!p2 && p3)) + (+(!p3 && p4)) + (+(!p4 && p5)) + (+(!p5 && p6)) + (+(!p6 && p7)) + (+(!p7 && p8)) + (+(!p8 && p9)) + (+(!p9 && p2));
        if (a !== 1) continue;
        if (pass === 0 ? (p2 && p4 && p6) || (p4 && p6 && p8) : (p2 && p4 && p8) || (p2 && p6 && p8)) continue;
        gone.push(p);
      }
      for (const p of gone) g[p] = 0;
      if (gone.length > 0) changed = true;
    }
    live = live.filter((p) => g[p]);
  }
}

/** A skeleton graph: nodes (ends and junctions) and the chains of cells between them. */
interface Graph {
  /** Per node: its cells (a junction may be a cluster), and its edges' indices. */
  nodes: { cells: number[]; edges: number[] }[];
  /** Per edge: its two nodes (−1 for a loop without nodes) and its cells from a to b. */
  edges: { a: number; b: number; cells: number[]; dead?: boolean }[];
}

/**
 * The skeleton's neighbours of cell p: the 4-neighbours, and the diagonal ones not already
 * reached through a 4-neighbour (so a staircase is a chain, not a run of junctions).
 */
function neighbours(g: Uint8Array, p: number, W: number, out: number[]): number[] {
  out.length = 0;
  const n = g[p - W], e = g[p + 1], s = g[p + W], w = g[p - 1];
  if (n) out.push(p - W);
  if (e) out.push(p + 1);
  if (s) out.push(p + W);
  if (w) out.push(p - 1);
  if (g[p - W + 1] && !n && !e) out.push(p - W + 1);
  if (g[p + W + 1] && !s && !e) out.push(p + W + 1);
  if (g[p + W - 1] && !s && !w) out.push(p + W - 1);
  if (g[p - W - 1] && !n && !w) out.push(p - W - 1);
  return out;
}

/** The graph of a thinned grid: cells with other than two neighbours are nodes (adjacent ones one node), chains of two-neighbour cells its edges. */
function skeletonGraph(g: Uint8Array, W: number, H: number): Graph {
  const cells: number[] = [];
  for (let p = 0; p < W * H; p++) if (g[p]) cells.push(p);
  const degree = new Map<number, number>();
  const nb: number[] = [];
  for (const p of cells) degree.set(p, neighbours(g, p, W, nb).length);
  // Node cells, clustered: adjacent node cells are one node.
  const nodeOf = new Map<number, number>();
  const graph: Graph = { nodes: [], edges: [] };
  for (const p of cells) {
    if (degree.get(p) === 2 || nodeOf.has(p)) continue;
    const id = graph.nodes.length;
    const node = { cells: [p], edges: [] as number[] };
    graph.nodes.push(node);
    nodeOf.set(p, id);
    for (let i = 0; i < node.cells.length; i++) {
      for (const q of neighbours(g, node.cells[i], W, [])) {
        if (degree.get(q) !== 2 && !nodeOf.has(q)) {
          nodeOf.set(q, id);
          node.cells.push(q);
        }
      }
    }
  }
  const seen = new Set<number>();
  const walk = (from: number, start: number, a: number): void => {
    const chain = [from];
    let prev = from, cur = start;
    while (!nodeOf.has(cur)) {
      seen.add(cur);
      chain.push(cur);
      const next = neighbours(g, cur, W, nb).find((q) => q !== prev);
      if (next === undefined) break;
      prev = cur;
      cur = next;
      if (cur === from) break;
    }
    chain.push(cur);
    const b = nodeOf.get(cur) ?? -1;
    const id = graph.edges.length;
    graph.edges.push({ a, b, cells: chain });
    graph.nodes[a].edges.push(id);
    if (b >= 0) graph.nodes[b].edges.push(id);
  };
  for (let id = 0; id < graph.nodes.length; id++) {
    for (const p of graph.nodes[id].cells) {
      for (const q of neighbours(g, p, W, [])) {
        if (nodeOf.has(q) || seen.has(q)) continue;
        walk(p, q, id);
      }
    }
  }
  // Node clusters next to each other (no chain between them) stay one node each; rings without nodes are loops.
  for (const p of cells) {
    if (seen.has(p) || nodeOf.has(p)) continue;
    const chain = [p];
    seen.add(p);
    let prev = -1, cur = p;
    for (;;) {
      const next = neighbours(g, cur, W, nb).find((q) => q !== prev && !seen.has(q));
      if (next === undefined) break;
      seen.add(next);
      chain.push(next);
      prev = cur;
      cur = next;
    }
    chain.push(p);
    graph.edges.push({ a: -1, b: -1, cells: chain });
  }
  return graph;
}

/** Length of a chain of cells, in cells. */
function chainLength(cells: readonly number[], W: number): number {
  let L = 0;
  for (let i = 1; i < cells.length; i++) {
    const d = Math.abs(cells[i] - cells[i - 1]);
    L += d === 1 || d === W ? 1 : Math.SQRT2;
  }
  return L;
}

/** Live edges of a node. */
const liveEdges = (graph: Graph, n: number) => graph.nodes[n].edges.filter((e) => !graph.edges[e].dead);

/**
 * Prunes spurs and merges junctions a little apart: an edge from an end to a junction shorter
 * than SPUR_WIDTHS widths goes (twice: a spur's removal can leave another), and an edge between
 * two junctions shorter than JUNCTION_WIDTHS widths is contracted (its nodes become one).
 */
function simplifyGraph(graph: Graph, widthCells: number, W: number, clearance: (cell: number) => number): void {
  for (let round = 0; round < 3; round++) {
    let changed = false;
    // Spurs, shortest first, each only while its junction still is one.
    // All of a round's spurs at once (a butt end forks into two, one into each corner: pruning
    // one first would leave the other as the line's end); a junction keeps at least one edge.
    const spurs = graph.edges.map((e, i) => ({ e, i, L: chainLength(e.cells, W) })).filter(({ e, L }) => {
      if (e.dead || e.a < 0 || e.b < 0 || e.a === e.b || L >= CORNER_SPUR_WIDTHS * widthCells) return false;
      const da = liveEdges(graph, e.a).length, db = liveEdges(graph, e.b).length;
      const tip = da === 1 && db >= 3 ? e.cells[0] : db === 1 && da >= 3 ? e.cells[e.cells.length - 1] : -1;
      return tip >= 0 && (L < SPUR_WIDTHS * widthCells || clearance(tip) < CORNER_CLEARANCE * widthCells);
    }).sort((x, y) => y.L - x.L);
    const junctionOf = (e: Graph['edges'][number]) => (liveEdges(graph, e.a).length === 1 ? e.b : e.a);
    const isSpur = new Set(spurs.map((s) => s.e));
    const spared = new Set<number>();
    for (const { e } of spurs) {
      const j = junctionOf(e);
      // The longest spur of a junction made of spurs only stays.
      if (!spared.has(j) && liveEdges(graph, j).every((k) => isSpur.has(graph.edges[k]))) {
        spared.add(j);
        continue;
      }
      e.dead = true;
      changed = true;
    }
    // Junctions joined by a short edge: one node.
    for (const e of graph.edges) {
      if (e.dead || e.a < 0 || e.a === e.b) continue;
      if (liveEdges(graph, e.a).length < 3 || liveEdges(graph, e.b).length < 3) continue;
      if (chainLength(e.cells, W) >= JUNCTION_WIDTHS * widthCells) continue;
      e.dead = true;
      const keep = e.a, gone = e.b;
      graph.nodes[keep].cells.push(...graph.nodes[gone].cells, ...e.cells);
      for (const k of graph.nodes[gone].edges) {
        const f = graph.edges[k];
        if (f.dead) continue;
        if (f.a === gone) f.a = keep;
        if (f.b === gone) f.b = keep;
        graph.nodes[keep].edges.push(k);
      }
      graph.nodes[gone].edges = [];
      changed = true;
    }
    if (!changed) break;
  }
}

/** A stroke: its points in user units, and whether it is a ring. */
interface Stroke {
  readonly points: [number, number][];
  readonly closed: boolean;
}

/**
 * The graph's edges joined into strokes: at every node, its edges are paired along their
 * straightest continuation (a turn under CONTINUE_TURN, the straightest pair first); a node of
 * two edges always joins them. A stroke runs through paired ends and stops at unpaired ones
 * (at a junction it ends at the junction's centre). Edges paired at both ends all round make a
 * ring.
 */
function joinStrokes(graph: Graph, toUser: (p: number) => [number, number], width: number): Stroke[] {
  const centreOf = (n: number): [number, number] => {
    let x = 0, y = 0;
    for (const p of graph.nodes[n].cells) {
      const [u, v] = toUser(p);
      x += u; y += v;
    }
    return [x / graph.nodes[n].cells.length, y / graph.nodes[n].cells.length];
  };
  const live = graph.edges.map((e, i) => i).filter((i) => !graph.edges[i].dead);
  // An edge end is (edge, 0) at its a, (edge, 1) at its b. Its points from its node outwards.
  const pointsFrom = (e: number, end: 0 | 1): [number, number][] => {
    const cells = graph.edges[e].cells.slice(1, -1).map(toUser);
    return end === 0 ? cells : cells.reverse();
  };
  const direction = (e: number, end: 0 | 1, at: [number, number]): [number, number] => {
    const pts = pointsFrom(e, end);
    let target = pts[pts.length - 1] ?? at;
    let L = 0;
    for (let i = 0, prev = at; i < pts.length; prev = pts[i], i++) {
      L += Math.hypot(pts[i][0] - prev[0], pts[i][1] - prev[1]);
      if (L >= width) { target = pts[i]; break; }
    }
    const dx = target[0] - at[0], dy = target[1] - at[1];
    const d = Math.hypot(dx, dy) || 1;
    return [dx / d, dy / d];
  };
  const partner = new Map<number, number>(); // key e*2+end
  for (let n = 0; n < graph.nodes.length; n++) {
    const ends: number[] = [];
    for (const e of graph.nodes[n].edges) {
      const f = graph.edges[e];
      if (f.dead) continue;
      if (f.a === n) ends.push(2 * e);
      if (f.b === n) ends.push(2 * e + 1);
    }
    if (ends.length < 2) continue;
    const c = centreOf(n);
    const dirs = ends.map((k) => direction(k >> 1, (k & 1) as 0 | 1, c));
    const pairs: [number, number, number][] = [];
    for (let i = 0; i < ends.length; i++) {
      for (let j = i + 1; j < ends.length; j++) {
        // The turn from coming in along i to going out along j.
        const cos = -(dirs[i][0] * dirs[j][0] + dirs[i][1] * dirs[j][1]);
        pairs.push([Math.acos(Math.max(-1, Math.min(1, cos))), i, j]);
      }
    }
    pairs.sort((x, y) => x[0] - y[0]);
    const used = new Set<number>();
    for (const [turn, i, j] of pairs) {
      if (used.has(i) || used.has(j)) continue;
      if (ends.length > 2 && turn > CONTINUE_TURN) break;
      used.add(i); used.add(j);
      partner.set(ends[i], ends[j]);
      partner.set(ends[j], ends[i]);
    }
  }
  const done = new Set<number>();
  const strokes: Stroke[] = [];
  const run = (startKey: number): Stroke => {
    // Walk from edge end startKey (the stroke starts at that end's node) until an unpaired end.
    const pts: [number, number][] = [];
    let key = startKey;
    let closed = false;
    // The nodes passed: a stroke that would pass one again (through an X it drew itself) stops
    // there, and what comes next is a stroke of its own, so that no line crosses itself.
    const passed = new Set<number>();
    for (;;) {
      const e = key >> 1, end = (key & 1) as 0 | 1;
      done.add(e);
      const f = graph.edges[e];
      const from = end === 0 ? f.a : f.b, to = end === 0 ? f.b : f.a;
      if (pts.length === 0 && from >= 0) pts.push(centreOf(from));
      if (from >= 0) passed.add(from);
      pts.push(...pointsFrom(e, end));
      if (to < 0) break;
      const farKey = 2 * e + (end === 0 ? 1 : 0);
      const next = partner.get(farKey);
      if (next === undefined || done.has(next >> 1)) {
        pts.push(centreOf(to));
        if (next !== undefined && next === startKey) closed = true;
        break;
      }
      if (passed.has(to)) {
        partner.delete(farKey);
        partner.delete(next);
        pts.push(centreOf(to));
        break;
      }
      key = next;
    }
    return { points: pts, closed };
  };
  for (const e of live) {
    if (done.has(e)) continue;
    const f = graph.edges[e];
    if (f.a < 0) {
      // A ring without nodes.
      done.add(e);
      const pts = f.cells.slice(0, -1).map(toUser);
      strokes.push({ points: pts, closed: true });
      continue;
    }
  }
  // Strokes start at unpaired ends (a stroke cut where it would cross itself leaves new ones,
  // so again until none is left); what remains is rings through paired junctions.
  for (let more = true; more;) {
    more = false;
    for (const e of live) {
      for (const end of [0, 1] as const) {
        if (done.has(e) || partner.has(2 * e + end)) continue;
        strokes.push(run(2 * e + end));
        more = true;
      }
    }
  }
  for (const e of live) {
    if (done.has(e)) continue;
    const s = run(2 * e);
    // A ring ends where it began: its last point (the junction it started at) is its first.
    strokes.push(s.closed ? { points: s.points.slice(0, -1), closed: true } : s);
  }
  return strokes.filter((st) => st.points.length >= 2);
}

/** A filled dot: an outline round enough to be a disc, with no hole in it (alone, or an island in another's hole). */
interface Dot {
  /** Its contour's index. */
  readonly index: number;
  readonly centre: readonly [number, number];
  /** The disc's diameter, 2·√(area/π). */
  readonly diameter: number;
}

/** Least isoperimetric quotient 4π·area/perimeter² of a dot (a disc 1, a square 0.79, a band of 1 × 4 0.5). */
const DOT_ROUNDNESS = 0.85;

/**
 * The filled dots among the contours: closed, filled (an outline or an island), with no contour
 * inside, and round (DOT_ROUNDNESS); each with its centroid and the diameter of the disc of its
 * area.
 */
function roundDots(contours: readonly CubicContour[], outline: readonly { closed: boolean; vertices: readonly number[] }[], fillRule: FillRule): Dot[] {
  if (contours.length < 2) return [];
  const shape = buildShape(contours, fillRule);
  const hasChild = new Set(shape.contours.map((c) => c.parent));
  const dots: Dot[] = [];
  shape.contours.forEach((c, i) => {
    if (!c.closed || c.depth % 2 !== 0 || hasChild.has(i)) return;
    const v = outline[i].vertices, n = v.length >> 1;
    let P = 0, A = 0, cx = 0, cy = 0;
    for (let k = 0; k < n; k++) {
      const j = (k + 1) % n;
      const x0 = v[2 * k], y0 = v[2 * k + 1], x1 = v[2 * j], y1 = v[2 * j + 1];
      P += Math.hypot(x1 - x0, y1 - y0);
      const cross = x0 * y1 - x1 * y0;
      A += cross;
      cx += (x0 + x1) * cross;
      cy += (y0 + y1) * cross;
    }
    if (!(Math.abs(A) > 0) || !(P > 0)) return;
    const area = Math.abs(A) / 2;
    if ((4 * Math.PI * area) / (P * P) < DOT_ROUNDNESS) return;
    dots.push({ index: i, centre: [cx / (3 * A), cy / (3 * A)], diameter: 2 * Math.sqrt(area / Math.PI) });
  });
  return dots;
}

/**
 * A dot drawn by strokes of width w: circles about its centre whose strokes together paint the
 * disc. The outermost, of radius R − w/2 for a disc of radius R, paints out to R; each next one
 * a width further in, until the middle is painted (a circle of radius at least w/100 paints a
 * disc of radius w/2 + its own). A dot thinner than the stroke paints a disc of diameter w
 * (no stroke paints less), which repaints it poorly, as it should.
 */
function dotRings(d: Dot, w: number): CubicContour[] {
  const rings: CubicContour[] = [];
  const [x, y] = d.centre;
  const k = 0.5522847498307936;
  for (let r = d.diameter / 2 - w / 2; ; r -= w) {
    const q = Math.max(r, w / 100), c = k * q;
    rings.push({
      closed: true,
      points: [x + q, y, x + q, y + c, x + c, y + q, x, y + q, x - c, y + q, x - q, y + c, x - q, y, x - q, y - c, x - c, y - q, x, y - q, x + c, y - q, x + q, y - c, x + q, y],
    });
    if (r - w / 2 <= 0) break;
  }
  return rings;
}

/** The outline's edges as flat segments x0, y0, x1, y1. */
function outlineSegments(outline: readonly { closed: boolean; vertices: readonly number[] }[]): Float64Array {
  const out: number[] = [];
  for (const p of outline) {
    const v = p.vertices, n = v.length >> 1;
    for (let i = 0; i < n; i++) {
      const j = i + 1 === n ? 0 : i + 1;
      if (v[2 * i] !== v[2 * j] || v[2 * i + 1] !== v[2 * j + 1]) out.push(v[2 * i], v[2 * i + 1], v[2 * j], v[2 * j + 1]);
    }
  }
  return Float64Array.from(out);
}

/** Distance from (x, y) to the nearest outline edge. */
function clearance(segs: Float64Array, x: number, y: number): number {
  let best = Infinity;
  for (let k = 0; k < segs.length; k += 4) {
    const d2 = pointSegmentDistanceSquared(x, y, segs[k], segs[k + 1], segs[k + 2], segs[k + 3]);
    if (d2 < best) best = d2;
  }
  return Math.sqrt(best);
}

/** Distance along the ray from (x, y) in direction (dx, dy) to the nearest outline edge, or Infinity. */
function rayHit(segs: Float64Array, x: number, y: number, dx: number, dy: number): number {
  let best = Infinity;
  for (let k = 0; k < segs.length; k += 4) {
    const ax = segs[k], ay = segs[k + 1], ex = segs[k + 2] - ax, ey = segs[k + 3] - ay;
    const den = dx * ey - dy * ex;
    if (den === 0) continue;
    const qx = ax - x, qy = ay - y;
    const t = (qx * ey - qy * ex) / den, u = (qx * dy - qy * dx) / den;
    if (t > 0 && t < best && u >= 0 && u <= 1) best = t;
  }
  return best;
}

/** Points along a polyline every `step` of arc length (the ends kept). */
function resample(pts: readonly [number, number][], step: number, closed: boolean): [number, number][] {
  const ring = closed ? [...pts, pts[0]] : pts;
  let L = 0;
  const cum = [0];
  for (let i = 1; i < ring.length; i++) cum.push((L += Math.hypot(ring[i][0] - ring[i - 1][0], ring[i][1] - ring[i - 1][1])));
  if (!(L > 0)) return [ring[0]];
  const n = Math.max(closed ? 3 : 1, Math.round(L / step));
  const out: [number, number][] = [];
  let j = 1;
  for (let k = 0; k <= (closed ? n - 1 : n); k++) {
    const at = (k / n) * L;
    while (j < ring.length - 1 && cum[j] < at) j++;
    const f = (at - cum[j - 1]) / (cum[j] - cum[j - 1] || 1);
    out.push([ring[j - 1][0] + f * (ring[j][0] - ring[j - 1][0]), ring[j - 1][1] + f * (ring[j][1] - ring[j - 1][1])]);
  }
  return out;
}

/**
 * A stroke resampled every quarter width, each point moved to the middle of the band where
 * rays cast both ways across the stroke meet the outline at a width within a quarter of w
 * (elsewhere, at corners, ends and junctions, the skeleton's point is kept); the widths found
 * are added to `widths`.
 */
function centre(st: Stroke, segs: Float64Array, w: number, widths: number[]): Stroke {
  const pts = resample(st.points, w / 4, st.closed);
  const n = pts.length;
  if (n < 3) return { points: pts, closed: st.closed };
  const k = 2;
  const at = (i: number) => (st.closed ? pts[(i + n) % n] : pts[Math.max(0, Math.min(n - 1, i))]);
  const out: [number, number][] = pts.map((p, i) => {
    const a = at(i - k), b = at(i + k);
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const d = Math.hypot(dx, dy);
    if (!(d > 0)) return p;
    const nx = -dy / d, ny = dx / d;
    const up = rayHit(segs, p[0], p[1], nx, ny), down = rayHit(segs, p[0], p[1], -nx, -ny);
    const across = up + down;
    if (!(Math.abs(across - w) <= w / 4)) return p;
    widths.push(across);
    const shift = (up - down) / 2;
    return [p[0] + nx * shift, p[1] + ny * shift];
  });
  return { points: out, closed: st.closed };
}

/**
 * An open stroke's ends redrawn to where the cap repaints the band's end: the last half width of
 * skeleton (bent by the medial axis's fork into the end's corners) is dropped, and the stroke
 * goes on straight, in the direction of the width before it, to the outline for a butt cap, or
 * half a width short of it for round and square caps.
 */
function extendEnds(st: Stroke, segs: Float64Array, w: number, cap: InkStroke['cap']): Stroke {
  if (st.closed || st.points.length < 2) return st;
  let pts = st.points.slice();
  const back = cap === 'butt' ? 0 : w / 2;
  // Samples are a quarter width apart: three are the three quarters of a width dropped (two on
  // short strokes), four more the direction.
  const drop = pts.length >= 16 ? 3 : pts.length >= 12 ? 2 : 0, span = Math.min(4, pts.length - 1 - 2 * drop);
  const end = (i: number, inward: 1 | -1): [number, number] | null => {
    const p = pts[i + inward * drop], q = pts[i + inward * (drop + Math.max(1, span))];
    const dx0 = p[0] - q[0], dy0 = p[1] - q[1];
    const d = Math.hypot(dx0, dy0);
    if (!(d > 0)) return null;
    const dx = dx0 / d, dy = dy0 / d;
    const e = rayHit(segs, p[0], p[1], dx, dy);
    if (!Number.isFinite(e) || e > 2 * w) return null;
    const m = e - back;
    return [p[0] + dx * m, p[1] + dy * m];
  };
  const first = end(0, 1), last = end(pts.length - 1, -1);
  if (first) pts = [first, ...pts.slice(drop + 1)];
  if (last) pts = [...pts.slice(0, pts.length - drop - 1), last];
  return { points: pts, closed: false };
}

/**
 * Sharp corners made exact: the skeleton rounds a mitred corner off (the medial axis bends
 * round the inner corner within about a width of it), so each corner sample is moved to where
 * the lines of the stroke on either side, read from 1¼ to 2¼ widths out, meet, and the samples
 * within a quarter width of it are dropped. A corner whose lines meet farther than a width away
 * is left as it is, and so is one whose sharp corner would not lie deep in the ink (`deep`: a
 * rounded corner). The samples within a width of it are moved onto their side's line.
 */
function sharpenCorners(
  pts: [number, number][], corners: number[], closed: boolean, w: number, deep: (x: number, y: number) => boolean,
): { pts: [number, number][]; corners: number[] } {
  const n = pts.length;
  const at = (i: number) => (closed ? pts[((i % n) + n) % n] : i >= 0 && i < n ? pts[i] : null);
  const moved = pts.slice();
  const drop = new Set<number>();
  for (const m of corners) {
    // Each side's line from 1¼ to 2¼ widths out (the skeleton bends round the inner corner
    // within about a width of it), or from ½ to 1½ where a side is shorter.
    const far = (dir: 1 | -1): [[number, number], [number, number]] | null => {
      for (const [i, j] of [[9, 5], [6, 2]]) {
        const p = at(m + dir * i), q = at(m + dir * j);
        if (p && q && (closed ? i < n / 2 : true)) return dir === -1 ? [p, q] : [q, p];
      }
      return null;
    };
    const before = far(-1), after = far(1);
    if (!before || !after) continue;
    const [a, b] = before, [c, e] = after;
    const ux = b[0] - a[0], uy = b[1] - a[1], vx = e[0] - c[0], vy = e[1] - c[1];
    const den = ux * vy - uy * vx;
    if (!(Math.abs(den) > 1e-12 * Math.hypot(ux, uy) * Math.hypot(vx, vy))) continue;
    const s = ((c[0] - b[0]) * vy - (c[1] - b[1]) * vx) / den;
    const x: [number, number] = [b[0] + s * ux, b[1] + s * uy];
    if (!(Math.hypot(x[0] - pts[m][0], x[1] - pts[m][1]) <= w) || !deep(x[0], x[1])) continue;
    moved[m] = x;
    for (const k of [m - 1, m + 1]) drop.add(closed ? (k + n) % n : k);
    // The samples within a width of the corner, onto their side's line.
    const onto = (k: number, px: number, py: number, dx: number, dy: number) => {
      const i = closed ? (k + n) % n : k;
      if (i < 0 || i >= n || corners.includes(i)) return;
      const d2 = dx * dx + dy * dy, u = ((pts[i][0] - px) * dx + (pts[i][1] - py) * dy) / d2;
      moved[i] = [px + u * dx, py + u * dy];
    };
    for (let k = 2; k <= 4; k++) {
      onto(m - k, b[0], b[1], ux, uy);
      onto(m + k, c[0], c[1], vx, vy);
    }
  }
  for (const m of corners) drop.delete(m);
  const keep: number[] = [];
  for (let i = 0; i < n; i++) if (!drop.has(i) || (!closed && (i === 0 || i === n - 1))) keep.push(i);
  const index = new Map(keep.map((i, k) => [i, k]));
  return { pts: keep.map((i) => moved[i]), corners: corners.map((m) => index.get(m)!).filter((k) => k !== undefined) };
}

/**
 * A stroke cut into the pieces its cubic Béziers are fitted to: split at its corners (a turn
 * over ± half a width above CORNER_TURN, the sharpest point of each run), the corners made
 * sharp (sharpenCorners). A closed stroke without corners is one piece round to its first point,
 * with one tangent at the seam.
 */
function strokePieces(st: Stroke, w: number, deep: (x: number, y: number) => boolean): StrokePieces {
  let pts = st.points;
  let n = pts.length;
  if (n === 1) return { closed: false, pieces: [], point: pts[0] };
  const k = 2;
  const turn = (i: number): number => {
    if (!st.closed && (i - k < 0 || i + k > n - 1)) return 0;
    const a = pts[(i - k + n) % n], p = pts[i], b = pts[(i + k) % n];
    const ux = p[0] - a[0], uy = p[1] - a[1], vx = b[0] - p[0], vy = b[1] - p[1];
    return Math.abs(Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy));
  };
  const turns = pts.map((_, i) => turn(i));
  let corners: number[] = [];
  for (let i = 0; i < n; i++) {
    if (turns[i] <= CORNER_TURN) continue;
    // The sharpest point of a run of sharp turns.
    let j = i;
    while (j + 1 < n && turns[j + 1] > CORNER_TURN) j++;
    let m = i;
    for (let q = i; q <= j; q++) if (turns[q] > turns[m]) m = q;
    corners.push(m);
    i = j;
  }
  ({ pts, corners } = sharpenCorners(pts, corners, st.closed, w, deep));
  n = pts.length;
  const pieces: Array<StrokePieces['pieces'][number]> = [];
  if (!st.closed) {
    const cuts = [0, ...corners, n - 1];
    for (let i = 0; i + 1 < cuts.length; i++) pieces.push({ pts: pts.slice(cuts[i], cuts[i + 1] + 1) });
  } else if (corners.length === 0) {
    const a = pts[n - 1], b = pts[1];
    const d = Math.hypot(b[0] - a[0], b[1] - a[1]) || 1;
    const t = [(b[0] - a[0]) / d, (b[1] - a[1]) / d];
    pieces.push({ pts: [...pts, pts[0]], left: t, right: [-t[0], -t[1]] });
  } else {
    const cuts = [...corners, corners[0] + n];
    for (let i = 0; i + 1 < cuts.length; i++) {
      const piece: [number, number][] = [];
      for (let q = cuts[i]; q <= cuts[i + 1]; q++) piece.push(pts[q % n]);
      pieces.push({ pts: piece });
    }
  }
  return { closed: st.closed, pieces };
}

/** A stroke's pieces (strokePieces): each a run of points fitted by Béziers, with its end tangents where given; `point` for a stroke of one point. */
interface StrokePieces {
  readonly closed: boolean;
  readonly pieces: ReadonlyArray<{ readonly pts: [number, number][]; readonly left?: number[]; readonly right?: number[] }>;
  readonly point?: [number, number];
}

/**
 * A stroke's pieces as cubic Béziers, each fitted to within a fortieth of the width (Schneider's
 * fit). `fits` holds the fits made so far in one reading, by the piece's points and tangents: the
 * caps change only the pieces at a line's ends (a ring's not at all), and the same piece is
 * fitted once.
 */
function fitPieces(sp: StrokePieces, w: number, fits: Map<string, number[][][]>): CubicContour {
  if (sp.point) return { closed: false, points: [sp.point[0], sp.point[1]] };
  const error = (w / 40) ** 2;
  const out: number[] = [];
  for (const { pts: piece, left, right } of sp.pieces) {
    const clean = piece.filter((p, i) => i === 0 || p[0] !== piece[i - 1][0] || p[1] !== piece[i - 1][1]);
    if (clean.length < 2) continue;
    const m = clean.length;
    const unit = (x: number, y: number) => { const d = Math.hypot(x, y) || 1; return [x / d, y / d]; };
    const lt = left ?? unit(clean[Math.min(m - 1, 2)][0] - clean[0][0], clean[Math.min(m - 1, 2)][1] - clean[0][1]);
    const rt = right ?? unit(clean[Math.max(0, m - 3)][0] - clean[m - 1][0], clean[Math.max(0, m - 3)][1] - clean[m - 1][1]);
    const key = m === 2 ? '' : `${lt[0]},${lt[1]};${rt[0]},${rt[1]};${clean.join(';')}`;
    let curves = m === 2 ? [[clean[0], lerp(clean[0], clean[1], 1 / 3), lerp(clean[0], clean[1], 2 / 3), clean[1]]] : fits.get(key);
    if (!curves) fits.set(key, (curves = fitCubic(clean, lt, rt, error)));
    for (const c of curves) {
      if (out.length === 0) out.push(c[0][0], c[0][1]);
      out.push(c[1][0], c[1][1], c[2][0], c[2][1], c[3][0], c[3][1]);
    }
  }
  if (!sp.closed) return { closed: false, points: out };
  // Closed exactly.
  if (out.length >= 4) {
    out[out.length - 2] = out[0];
    out[out.length - 1] = out[1];
  }
  return { closed: true, points: out };
}

/** A stroke's pieces as one polyline through their points (what the fit follows to within a fortieth of the width). */
function piecesPolyline(sp: StrokePieces): Polyline {
  if (sp.point) return { closed: false, vertices: [sp.point[0], sp.point[1]] };
  const v: number[] = [];
  for (const { pts } of sp.pieces) {
    for (let i = v.length === 0 ? 0 : 1; i < pts.length; i++) v.push(pts[i][0], pts[i][1]);
  }
  // A closed stroke's last point repeats its first.
  if (sp.closed && v.length >= 4) v.length -= 2;
  return { closed: sp.closed, vertices: v };
}

const lerp = (a: readonly number[], b: readonly number[], t: number): number[] => [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];

/** The median of a list (copied). */
function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/**
 * How well stroked lines repaint a filled ink: |S ∩ F| / |S ∪ F| on a lattice of
 * FIDELITY_RESOLUTION lines over the ink's box (grown by a width for the strokes' reach).
 */
function fidelityJudge(
  edges: ReturnType<typeof fillEdges>, fillRule: FillRule, minX: number, minY: number, size: number, width: number,
): { lines: (lines: readonly CubicContour[], style: InkStroke) => number; polylines: (lines: readonly Polyline[], style: InkStroke) => number; tolerance: number } {
  const h = (size + 2 * width) / FIDELITY_RESOLUTION;
  const lattice: InkLattice = { ox: minX - width, oy: minY - width, h };
  const rows = FIDELITY_RESOLUTION + 2;
  const eps = size * 1e-12;
  const filled: InkSpans = scanEdges(edges, lattice, 0, rows, fillRule, false, eps);
  const polylines = (lines: readonly Polyline[], style: InkStroke) => {
    const stroked = scanEdges(strokeEdges(lines, width / 2, style, true), lattice, 0, rows, 'nonzero', false, eps);
    const both = overlapArea(filled, stroked, h);
    const union = filled.area + stroked.area - both;
    return union > 0 ? both / union : 0;
  };
  return { lines: (lines, style) => polylines(inkPolylines(lines, h / 8), style), polylines, tolerance: h / 8 };
}
