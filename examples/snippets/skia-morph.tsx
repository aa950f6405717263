// Recipe: React Native Skia draws a blend exported with `shapeblend export DOC.json --to skia -o
// morph.ts`; Reanimated drives the progress, usePathInterpolation lets Skia interpolate the
// keyframes on the UI thread. The easing is already sampled into the keyframes, so the timing
// is linear; repeats and direction are the app's (withRepeat).
// This repository does not install React Native: the two package imports and the generated
// module are unresolved here (hence @ts-ignore); in an app they type-check against their own types.
import { useEffect, useMemo } from 'react';
// @ts-ignore: resolved in an app that has @shopify/react-native-skia
import { Canvas, FitBox, Path, Skia, interpolate, rect, usePathInterpolation } from '@shopify/react-native-skia';
// @ts-ignore: resolved in an app that has react-native-reanimated
import { Easing, useDerivedValue, useSharedValue, withRepeat, withTiming, type SharedValue } from 'react-native-reanimated';
// @ts-ignore: the module `shapeblend export … --to skia` writes
import * as morph from './morph';

/** One part of the blend (a fill document has one, a stroke document one per contour). */
function MorphPart({ progress, part }: { progress: SharedValue<number>; part: number }) {
  // Parsed once: every keyframe of a part has the same commands, which Skia needs to interpolate.
  const keyframes = useMemo(() => morph.paths[part].map((d: string) => Skia.Path.MakeFromSVGString(d)!), [part]);
  const path = usePathInterpolation(progress, morph.times, keyframes);
  // Plain values for the worklets below (they run on the UI thread).
  const times: number[] = morph.times;
  const widths: number[] = morph.strokeWidths;
  const [from, to]: number[] = morph.visible[part];
  const strokeWidth = useDerivedValue(() => interpolate(progress.value, times, widths));
  // A stroked part the player leaves out is a point in the keyframes: hidden, or round caps would draw a dot.
  const opacity = useDerivedValue(() => (progress.value > from && progress.value < to ? 1 : 0));
  return (
    <Path
      path={path}
      style={morph.style}
      color={morph.color}
      fillType={morph.fillType}
      strokeWidth={strokeWidth}
      strokeCap={morph.strokeCap}
      strokeJoin={morph.strokeJoin}
      opacity={opacity}
    />
  );
}

/** The blend at `progress` (0 = first shape, 1 = second), fitted into width × height. */
export function Morph({ progress, width = morph.size.width, height = morph.size.height }: { progress: SharedValue<number>; width?: number; height?: number }) {
  const { x, y, width: w, height: h } = morph.viewBox;
  return (
    <Canvas style={{ width, height }}>
      <FitBox src={rect(x, y, w, h)} dst={rect(0, 0, width, height)}>
        {morph.paths.map((_: string[], i: number) => <MorphPart key={i} progress={progress} part={i} />)}
      </FitBox>
    </Canvas>
  );
}

/** Plays the blend there and back forever (the export's suggested duration, iterations and direction). */
export function MorphLoop() {
  const progress = useSharedValue(0);
  useEffect(() => {
    // Easing.linear: withTiming eases by default, which would ease a second time.
    progress.value = withRepeat(withTiming(1, { duration: morph.duration, easing: Easing.linear }), morph.iterations, morph.alternate);
  }, [progress]);
  return <Morph progress={progress} />;
}

/** Morphs into the second shape while `on` is true and back when it turns false. */
export function MorphToggle({ on }: { on: boolean }) {
  const progress = useSharedValue(on ? 1 : 0);
  useEffect(() => {
    progress.value = withTiming(on ? 1 : 0, { duration: morph.duration, easing: Easing.linear });
  }, [on, progress]);
  return <Morph progress={progress} />;
}
