// shapeblend/text: text from fonts in, laid out and blended letter by letter
// (docs/design.md §11.7). Node and browsers; it brings opentype.js and fontkit, which the core
// entry does not.

export { shapeFromText, MAX_TEXT_LETTERS, type TextShape, type TextLetter, type TextLayoutOptions, type FontInput, type OpentypeFont } from './shape-from-text.js';
export { blendText, blendTextSequence, blendTextSolved, letterJobs, solveLetter, type TextBlendOptions, type LetterJob, type SolvedLetter } from './blend-text.js';
export { pairLetters, type LetterPairing, type LetterPair } from './pair-letters.js';
export { graphemes } from './graphemes.js';
export { TextError, type TextErrorCode } from './text-error.js';
