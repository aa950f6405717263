// Named easings of the player (the CSS timing functions' usual polynomial stand-ins).

/** An easing: progress in [0, 1] → eased progress. */
export type Easing = (x: number) => number;

/** The named easings: linear, and cubic ease-in, ease-out, ease-in-out. */
export const easings: Record<'linear' | 'easeIn' | 'easeOut' | 'easeInOut', Easing> = {
  linear: (x) => x,
  easeIn: (x) => x * x * x,
  easeOut: (x) => 1 - (1 - x) ** 3,
  easeInOut: (x) => (x < 0.5 ? 4 * x * x * x : 1 - (2 - 2 * x) ** 3 / 2),
};
