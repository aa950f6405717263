// Documents that need the intrinsic vertex path, for the tests of issue 26 ("intrinsic documents
// just work"): Carbon's locked → unlocked (32 px) as `shapeblend blend locked.svg unlocked.svg`
// writes it with default options (the quality guard sent contour 0, the shackle, to the intrinsic
// path: the linear one crosses itself), test/fixtures/intrinsic/carbon-locked-unlocked.json; and
// the golden open-wave, intrinsic throughout.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { BlendDocumentV1 } from '../../src/format/types.js';
import { load } from './player-doubles.js';

export const carbonLock = JSON.parse(readFileSync(resolve(import.meta.dirname, '../fixtures/intrinsic/carbon-locked-unlocked.json'), 'utf8')) as BlendDocumentV1;
export const wave = load('open-wave.json');
export const CARBON = resolve(import.meta.dirname, '../../node_modules/@carbon/icons/svg/32');
