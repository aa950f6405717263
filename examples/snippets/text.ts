// Text from fonts, blended letter by letter: one document that the player draws.
import { readFileSync } from 'node:fs';
import { blendText, shapeFromText } from 'shapeblend/text';

export function signedHeadline(fromFont: string, toFont: string) {
  const from = shapeFromText(readFileSync(fromFont), 'Sign in');
  const to = shapeFromText(readFileSync(toFont), 'Signed');
  // S, i, g, n stay paired (and still, in one font); " in" becomes "ed".
  return blendText(from, to, { pairing: 'lcs', align: 'center' });
}
