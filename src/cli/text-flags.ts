// How two texts' letters pair and line up, as the command line (--pairing, --align), a batch
// manifest ("pairing", "align" in an entry's options) and the Vite plugin's query (pairing=lcs,
// align=center) write it: blendText's options `pairing` and `align`.
// Reference: src/text/blend-text.ts (TextBlendOptions).

import type { TextChoices } from './blend-inputs.js';

/** The values of each choice, the default first. */
export const TEXT_CHOICES = {
  pairing: ['position', 'lcs'],
  align: ['start', 'center', 'end'],
} as const satisfies Record<keyof TextChoices, readonly string[]>;

/** Whether `key` is one of the text choices (pairing, align). */
export function isTextChoice(key: string): key is keyof TextChoices {
  return key === 'pairing' || key === 'align';
}

/**
 * One choice's value checked.
 * @param fail makes the caller's error from a message that names the values
 */
export function textChoice<K extends keyof TextChoices>(key: K, value: unknown, fail: (message: string) => Error): NonNullable<TextChoices[K]> {
  const values: readonly string[] = TEXT_CHOICES[key];
  if (typeof value !== 'string' || !values.includes(value)) {
    throw fail(`expected ${values.slice(0, -1).map((v) => `"${v}"`).join(', ')} or "${values[values.length - 1]}"`);
  }
  return value as NonNullable<TextChoices[K]>;
}
