// The animation files the demo offers for the blend it shows: which exporter makes each, with
// which options, under which file name. No DOM here: the export worker runs these, and the
// e2e test reads the same table's names.

import { toAnimatedVectorDrawable, toCssKeyframes, toLottie, toSkia, toSmil, toVectorDrawable, type ExportOptions } from '../src/export/index.js';
import type { BlendDocumentV1 } from '../src/format/types.js';

/**
 * The stage's ink (--ink, #1d2433), opaque: one hex colour that every exporter reads (Lottie
 * takes only #rgb / #rrggbb, Android no CSS names or rgb(), Skia no currentColor). The stage's
 * 0.88 opacity is left out, so the files draw a solid shape.
 */
export const EXPORT_COLOUR = '#1d2433';

/** The stage's timing, as the player plays it: one run lasts `duration`, eased, back and forth, endlessly. */
export interface ExportTiming {
  readonly duration: number;
  readonly easing: 'linear' | 'easeInOut';
}

/**
 * The exporters' options for the stage's timing and colour. The stage loops back and forth
 * forever, which is the exporters' default too (iterations 'infinite', alternate true); they are
 * spelled out so the files keep playing as the stage does if those defaults ever change.
 */
export function exportOptions(timing: ExportTiming, name: string): ExportOptions {
  return { duration: timing.duration, easing: timing.easing, iterations: 'infinite', alternate: true, color: EXPORT_COLOUR, name };
}

/**
 * The animation's name (CSS class and @keyframes, Lottie's nm, Android's path names, the Skia
 * module's name) and the Android resource name: the JSON file's base name with '-' as '_', so it
 * is lower-case letters, digits and '_' only, as res/drawable file names and Android path names
 * must be. It starts with a letter and has at most 64 characters (the exporters' limit).
 */
export function animationName(base: string): string {
  let n = base.toLowerCase().replace(/[^a-z0-9_]/g, '_').replace(/^_+|_+$/g, '');
  if (!n) return 'shapeblend';
  if (!/^[a-z]/.test(n)) n = `blend_${n}`;
  return n.slice(0, 64).replace(/_+$/, '');
}

/** One exported file. */
export interface MadeFile {
  readonly text: string;
  /** Something the user must know about the file (the AVD's restart), in the page's words. */
  readonly note?: string;
  /** A short fact shown after the size: Android's lowest API level when it is above 21 (an evenodd fill needs 24). */
  readonly detail?: string;
}

/** A downloadable format: its link text, file name and MIME type, and how it is made. */
export interface ExportFormat {
  readonly id: 'css-svg' | 'css' | 'smil' | 'lottie' | 'avd' | 'vd' | 'skia';
  /** The link's text. */
  readonly label: string;
  /** Its tooltip: what the file is and where it plays. */
  readonly title: string;
  readonly mime: string;
  /** The file name, from the JSON file's base name (without .json) and the animation name. */
  fileName(base: string, name: string): string;
  make(doc: BlendDocumentV1, options: ExportOptions): MadeFile;
}

const seconds = (ms: number) => `${Number((ms / 1000).toFixed(2))} s`;

export const EXPORT_FORMATS: readonly ExportFormat[] = [
  {
    id: 'css-svg', label: 'CSS · SVG', mime: 'image/svg+xml',
    title: 'A standalone SVG with the @keyframes in its <style>: open it in Chromium or Firefox (Safari does not animate d in CSS: take SMIL there)',
    fileName: (base) => `${base}--css.svg`,
    make: (doc, o) => ({ text: toCssKeyframes(doc, o).svg }),
  },
  {
    id: 'css', label: 'CSS · stylesheet', mime: 'text/css',
    title: 'The @keyframes and the class rules alone, for an SVG path of your own page (the file’s comment says what to apply them to)',
    fileName: (base) => `${base}.css`,
    make: (doc, o) => ({ text: toCssKeyframes(doc, o).css }),
  },
  {
    id: 'smil', label: 'SMIL · SVG', mime: 'image/svg+xml',
    title: 'A standalone SVG animated by <animate attributeName="d">: plays in every browser, also as an <img>',
    fileName: (base) => `${base}--smil.svg`,
    make: (doc, o) => ({ text: toSmil(doc, o).svg }),
  },
  {
    id: 'lottie', label: 'Lottie · JSON', mime: 'application/json',
    title: 'A Lottie animation for lottie-web and the other Lottie players (they loop it)',
    fileName: (base) => `${base}--lottie.json`,
    make: (doc, o) => ({ text: toLottie(doc, o).json }),
  },
  {
    id: 'avd', label: 'Android AVD · XML', mime: 'application/xml',
    title: 'An AnimatedVectorDrawable (the morph) in one file, with inline aapt:attr resources: save it in res/drawable/ (API 21+, 24+ for an evenodd fill)',
    fileName: (_base, name) => `${name}_animated.xml`,
    make: (doc, o) => {
      const avd = toAnimatedVectorDrawable(doc, o);
      const note = avd.restartOnEnd
        ? `Android cannot repeat this animation by itself: the file plays one cycle (${seconds(avd.totalMs)}, there and back) and stops. ` +
          'To loop it as this page does, your app must start it again when it ends (call start() in the onAnimationEnd of a ' +
          'callback given to registerAnimationCallback).'
        : undefined;
      return { text: avd.xml, note, detail: avd.minSdk > 21 ? `API ${avd.minSdk}+` : undefined };
    },
  },
  {
    id: 'vd', label: 'Android VectorDrawable · t = 0', mime: 'application/xml',
    title: 'A still VectorDrawable of the blend at t = 0: save it in res/drawable/ (API 21+, 24+ for an evenodd fill)',
    fileName: (_base, name) => `${name}.xml`,
    make: (doc, o) => {
      const vd = toVectorDrawable(doc, o);
      return { text: vd.xml, detail: vd.minSdk > 21 ? `API ${vd.minSdk}+` : undefined };
    },
  },
  {
    id: 'skia', label: 'React Native Skia · TS', mime: 'text/plain',
    title: 'An ES module of keyframe paths and paint for usePathInterpolation (@shopify/react-native-skia); plain JavaScript, also valid TypeScript',
    fileName: (base) => `${base}--skia.ts`,
    make: (doc, o) => ({ text: toSkia(doc, o).module }),
  },
];
