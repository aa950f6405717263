// Types of shapeblend/vite's imports, for TypeScript: add
//   /// <reference types="shapeblend/vite/client" />
// to a declaration file of the app (e.g. src/vite-env.d.ts), or "shapeblend/vite/client" to
// compilerOptions.types.
//
// A module pattern may hold one "*" only, so the typed form ends in "&morph":
//   import doc from './cat.svg?to=./dog.svg&morph';
//   import a from './Courier.woff:a?to=./Tinos.ttf:a&stretch=2&morph';
// ("./cat.svg?morph=./dog.svg" builds the same document but ends in ".svg", so TypeScript
// types it by whatever declares "*.svg", such as vite/client's string.)
// A hand-written declaration file: under "module": "NodeNext" every .ts file is a module, and
// only a script can declare wildcard modules.

declare module '*&morph' {
  import type { BlendDocumentV1 } from 'shapeblend';
  /** The blend document, computed at build time. */
  const doc: BlendDocumentV1;
  export default doc;
}
