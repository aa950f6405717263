// Text inputs as the command line and the Vite plugin write them: FONT:"TEXT", the text between
// double quotes that are part of the argument (so a text is never taken for a glyph name: no
// glyph name holds a quote). Inside the quotes:
//
//   \"            a double quote
//   \\            a backslash
//   \U+XXXX       the code point XXXX: 4 to 6 hex digits, read greedily (up to 6), so a code
//                 point followed by a hex digit is written with 6 digits: "\U+0000E9F" is "éF"
//
// and a backslash before anything else is refused, naming its place, so that new escapes can be
// added later without changing what an argument means.
// Node and browsers: no imports (the plugin's specifier parsing loads it before the core).

/** The first and last character of a text pick. */
const QUOTE = '"';

/** A quoted text that cannot be read, with the place of the fault in the argument. */
export class TextSpecError extends Error {
  /** The character at fault, counted in code points from 1 over the whole argument. */
  readonly position: number;
  constructor(message: string, position: number) {
    super(message);
    this.name = 'TextSpecError';
    this.position = position;
  }
}

/** Whether an input's pick (what follows FONT's colon) is a quoted text rather than a glyph. */
export function isQuotedText(pick: string): boolean {
  // A lone quote stays the glyph of the character '"' (FONT:" as before texts existed).
  return pick.length >= 2 && pick.startsWith(QUOTE);
}

const HEX = /^[0-9A-Fa-f]$/;

/**
 * The text of a quoted pick: `"Hello"` → `Hello`, escapes read (see the module comment).
 * @param quoted the pick, starting with its opening quote
 * @param before how many characters (code points) of the argument come before the opening quote,
 *   so that messages count places in the whole argument
 * @throws TextSpecError for an unknown escape, a short or too large `\U+`, a missing closing
 *   quote, or anything after it
 */
export function parseQuotedText(quoted: string, before = 0): string {
  const chars = Array.from(quoted);
  const at = (i: number) => before + i + 1;
  if (chars[0] !== QUOTE) throw new TextSpecError(`a text starts with a double quote at character ${at(0)}`, at(0));
  let out = '';
  for (let i = 1; i < chars.length; i++) {
    const c = chars[i];
    if (c === QUOTE) {
      if (i !== chars.length - 1) {
        throw new TextSpecError(`the text's closing quote at character ${at(i)} is not the end of the argument (a quote inside the text is written \\")`, at(i));
      }
      return out;
    }
    if (c !== '\\') {
      out += c;
      continue;
    }
    const next = chars[i + 1];
    if (next === QUOTE || next === '\\') {
      out += next;
      i++;
      continue;
    }
    if (next === 'U' && chars[i + 2] === '+') {
      let digits = '';
      for (let k = i + 3; k < chars.length && digits.length < 6 && HEX.test(chars[k]); k++) digits += chars[k];
      if (digits.length < 4) {
        throw new TextSpecError(`the escape \\U+ at character ${at(i)} takes 4 to 6 hex digits, as in \\U+00E9`, at(i));
      }
      const cp = parseInt(digits, 16);
      if (cp > 0x10ffff) throw new TextSpecError(`the escape \\U+${digits} at character ${at(i)} is past the last code point, U+10FFFF`, at(i));
      out += String.fromCodePoint(cp);
      i += 2 + digits.length;
      continue;
    }
    const what = next === undefined ? 'ends the argument' : `before "${next}" is not an escape`;
    throw new TextSpecError(`the backslash at character ${at(i)} ${what}: inside the quotes, \\" is a quote, \\\\ a backslash and \\U+ with 4 to 6 hex digits a code point`, at(i));
  }
  throw new TextSpecError(`the text opened at character ${at(0)} has no closing quote`, at(0));
}

/** Characters written as \U+ escapes by quoteText: controls, line breaks, lone surrogates. */
function needsEscape(ch: string): boolean {
  const cp = ch.codePointAt(0)!;
  return cp < 0x20 || (cp >= 0x7f && cp < 0xa0) || cp === 0x2028 || cp === 0x2029 || (cp >= 0xd800 && cp <= 0xdfff);
}

/**
 * A text as a quoted pick that parseQuotedText reads back exactly: `"` and `\` escaped, control
 * characters, line breaks and lone surrogates as \U+ escapes (4 digits, or 6 when a hex digit
 * follows, since the digits are read greedily).
 */
export function quoteText(text: string): string {
  const chars = Array.from(text);
  let out = QUOTE;
  chars.forEach((ch, i) => {
    if (ch === QUOTE || ch === '\\') out += `\\${ch}`;
    else if (needsEscape(ch)) {
      const hex = ch.codePointAt(0)!.toString(16).toUpperCase();
      const next = chars[i + 1];
      out += `\\U+${hex.padStart(next !== undefined && HEX.test(next) ? 6 : 4, '0')}`;
    } else out += ch;
  });
  return out + QUOTE;
}
