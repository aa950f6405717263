// Recipe: Motion for React animates a progress value, pathAt turns it into the path's d.
import { animate, motion, useMotionValue, useTransform, type MotionValue } from 'motion/react';
import { useEffect } from 'react';
import { pathAt, type BlendDocument } from 'shapeblend/player';

/** A <path> whose outline follows `progress` (0 = first shape, 1 = second): any MotionValue. */
export function MorphPath({ doc, progress }: { doc: BlendDocument; progress: MotionValue<number> }) {
  const d = useTransform(progress, (t) => pathAt(doc, t));
  return <motion.path d={d} fill="currentColor" fillRule={doc.fillRule} />;
}

/** Morphs into the second shape while `on` is true and back when it turns false. */
export function MorphToggle({ doc, on, viewBox, onComplete }: { doc: BlendDocument; on: boolean; viewBox: string; onComplete?: () => void }) {
  const t = useMotionValue(on ? 1 : 0);
  useEffect(() => {
    const controls = animate(t, on ? 1 : 0, { duration: 0.6, ease: 'easeInOut', onComplete });
    return () => controls.stop();
  }, [t, on]);
  return (
    <svg viewBox={viewBox}>
      <MorphPath doc={doc} progress={t} />
    </svg>
  );
}
