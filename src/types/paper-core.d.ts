// Local type declaration for the part of paper.js 0.12.20 (`paper/dist/paper-core.js`, the build
// without PaperScript, canvas or DOM) that src/overlap uses: paths of cubic segments, their
// crossings resolved and their orientation fixed.
// Reference: paper.js 0.12.20, dist/paper-core.js (PathItem#resolveCrossings, PathItem#reorient).
//
// paper ships its own declarations for 'paper/dist/paper-core' (no extension), which Node's ESM
// resolution does not accept: the module is a CommonJS/UMD build imported with a default import
// of 'paper/dist/paper-core.js' (docs/design.md §10.6), declared here with `export =`.

declare module 'paper/dist/paper-core.js' {
  namespace paperCore {
    interface Point { readonly x: number; readonly y: number }
    interface Segment { readonly point: Point; readonly handleIn: Point; readonly handleOut: Point }
    interface PathItem {
      readonly className: string;
      readonly children?: PathItem[];
      readonly segments?: Segment[];
      readonly closed?: boolean;
      resolveCrossings(): PathItem;
      reorient(nonZero?: boolean, clockwise?: boolean): PathItem;
      unite(other: PathItem, options?: { insert?: boolean }): PathItem;
      exclude(other: PathItem, options?: { insert?: boolean }): PathItem;
      contains(point: Point): boolean;
      readonly interiorPoint: Point;
      remove(): boolean;
    }
    interface SegmentLike { point: [number, number]; handleIn?: [number, number]; handleOut?: [number, number] }
    interface Settings { insertItems: boolean }
    interface PaperScope {
      settings: Settings;
      setup(size: Size): void;
      Size: new (w: number, h: number) => Size;
      Path: new (props: { segments: SegmentLike[]; closed: boolean; insert?: boolean }) => PathItem;
      CompoundPath: new (props: { children: PathItem[]; fillRule?: 'nonzero' | 'evenodd'; insert?: boolean }) => PathItem;
      PaperScope: new () => PaperScope;
    }
    // eslint-disable-next-line @typescript-eslint/no-empty-object-type
    interface Size {}
  }
  const paperCore: paperCore.PaperScope;
  export = paperCore;
}
