// <ShapeBlend>: a blend document drawn as an <svg><path> (default) or on a <canvas>.

import type { AriaAttributes, AriaRole, CSSProperties } from 'react';
import { a11yAttrs, canvasSize } from '../player/attach-blend.js';
import type { ShapeBlendData } from '../player/load-sequence.js';
import { useShapeBlend, type UseShapeBlendOptions } from './use-shape-blend.js';

export interface ShapeBlendProps extends UseShapeBlendOptions, AriaAttributes {
  /**
   * The blend document (from `blend()` or a decoded JSON file), or several as one timeline, or a
   * blend sequence (from `blendSequence()`, format "shapeblend-sequence") played as one animation
   * with per-step timing `steps`.
   */
  data: ShapeBlendData;
  /** 'svg' (default): an <svg> with one <path>; 'canvas': a <canvas> sized by width/height. */
  renderer?: 'svg' | 'canvas';
  className?: string;
  style?: CSSProperties;
  id?: string;
  /**
   * Without aria-label, aria-labelledby, title or role the morph is decorative: aria-hidden="true"
   * (and focusable="false" on the <svg>). A label makes it role="img" unless a role is given.
   */
  role?: AriaRole;
  /** An accessible name (and tooltip): the <svg>'s <title>, or the <canvas>'s title attribute. */
  title?: string;
  tabIndex?: number;
  [data: `data-${string}`]: string | number | boolean | undefined;
}

/**
 * A blend document at `progress` (0…1) or, without it, playing (duration, easing, loop,
 * alternate, playing, onEnd…). The SVG's view box is the box of both ends' control points unless
 * `viewBox` is given; its <path> has `d` = pathAt(doc, progress) and the document's paint: a fill
 * document is filled (`fill`, currentColor) with its fill rule; a stroke document is stroked
 * (`stroke`, currentColor) with its width at that frame, its caps and joins. Other attributes
 * (className, style, role, aria-*, data-*) go to the root element; an unlabelled morph is
 * decorative (aria-hidden, see a11yAttrs). A server render emits the static frame (progress ?? 0).
 * Reduced motion (`reducedMotion`, 'user' by default): a run cross-fades from its start frame to
 * its end frame instead of morphing; a morph looping forever stands still (attachBlend).
 * A blend sequence plays A → B → C as one animation (see useShapeBlend): `steps` gives each step's
 * duration and easing, `progress` is progress over the whole sequence, and reverse() plays it
 * back C → B → A.
 */
export function ShapeBlend(props: ShapeBlendProps) {
  const {
    data, renderer = 'svg',
    progress, playing, duration, easing, steps, loop, alternate, path, intrinsic, reducedMotion, onEnd, onFrame, scheduler,
    viewBox: viewBoxProp, width, height, fill, stroke, strokeWidth, pixelRatio,
    title, style, ...rest
  } = props;
  const opts = { progress, playing, duration, easing, steps, loop, alternate, path, intrinsic, reducedMotion, onEnd, onFrame, scheduler, viewBox: viewBoxProp, width, height, fill, stroke, strokeWidth, pixelRatio };
  const { ref, d, viewBox, paint } = useShapeBlend(data, opts);
  const a11y = a11yAttrs(rest as Record<string, unknown>, title, renderer !== 'canvas');
  if (renderer === 'canvas') {
    const [w, h] = canvasSize(viewBox, width, height);
    return <canvas ref={ref} width={Math.round(w)} height={Math.round(h)} style={{ width: `${w}px`, height: `${h}px`, ...style }} title={title} {...a11y} {...rest} />;
  }
  return (
    <svg viewBox={viewBox.join(' ')} width={width} height={height} style={style} {...a11y} {...rest}>
      {title ? <title>{title}</title> : null}
      <path
        ref={ref}
        d={d}
        fill={paint.fill as string}
        fillRule={paint['fill-rule'] as 'nonzero' | 'evenodd' | undefined}
        stroke={paint.stroke as string | undefined}
        strokeWidth={paint['stroke-width']}
        strokeLinecap={paint['stroke-linecap'] as 'butt' | 'round' | 'square' | undefined}
        strokeLinejoin={paint['stroke-linejoin'] as 'miter' | 'round' | 'bevel' | undefined}
      />
    </svg>
  );
}
