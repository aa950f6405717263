// Types of the benchmark peers' entry points that ship none TypeScript can resolve.

// gsap's package exports list "import" before "types", so TypeScript resolves the plugin's
// JavaScript and finds no declarations; the benchmark only registers the plugin.
declare module 'gsap/MorphSVGPlugin.js' {
  export const MorphSVGPlugin: object;
}

// jsdom ships no types (DefinitelyTyped's lag its releases); the benchmark uses a window only.
declare module 'jsdom' {
  export class JSDOM {
    constructor(html?: string);
    readonly window: Window & typeof globalThis;
  }
}
