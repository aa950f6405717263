// Recipe: react-spring springs a progress value, pathAt turns it into the path's d.
import { animated, useSpring, type SpringValue } from '@react-spring/web';
import { pathAt, type BlendDocument } from 'shapeblend/player';

/** A <path> whose outline follows `progress` (0 = first shape, 1 = second): any SpringValue. */
export function MorphPath({ doc, progress }: { doc: BlendDocument; progress: SpringValue<number> }) {
  return <animated.path d={progress.to((t) => pathAt(doc, t))} fill="currentColor" fillRule={doc.fillRule} />;
}

/** Springs into the second shape while `on` is true and back when it turns false. */
export function MorphToggle({ doc, on, viewBox, onRest }: { doc: BlendDocument; on: boolean; viewBox: string; onRest?: () => void }) {
  // clamp: a spring that overshoots 1 would only repeat the last frame (pathAt clamps t).
  const { t } = useSpring({ t: on ? 1 : 0, config: { tension: 210, friction: 24, clamp: true }, onRest });
  return (
    <svg viewBox={viewBox}>
      <MorphPath doc={doc} progress={t} />
    </svg>
  );
}
