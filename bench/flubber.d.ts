// Minimal types of flubber 0.4.2 (MIT), the peer the benchmarks compare against.
declare module 'flubber' {
  type Interpolator = (t: number) => string;
  interface Options { maxSegmentLength?: number; string?: boolean; single?: boolean }
  const flubber: {
    interpolate(from: string, to: string, options?: Options): Interpolator;
    interpolateAll(from: string[], to: string[], options?: Options): Interpolator[];
    separate(from: string, to: string[], options?: Options): Interpolator[];
    combine(from: string[], to: string, options?: Options): Interpolator[];
  };
  export default flubber;
}
