/**
 * Seeded fast-check helpers shared by the engine tests. Every property test runs with a
 * fixed seed so a failure reproduces on every machine; pass the printed counterexample
 * back in to debug it.
 */
import fc from 'fast-check';

export const SEED = 42;

/** fc.assert parameters: fixed seed, `numRuns` runs (200 unless a test says why not). */
export function seeded(numRuns = 200): { seed: number; numRuns: number } {
  return { seed: SEED, numRuns };
}

export type Point3 = [number, number, number];

/** A coordinate in [-bound, bound], never NaN or infinite. */
export function coordinate(bound = 10): fc.Arbitrary<number> {
  return fc.double({ min: -bound, max: bound, noNaN: true, noDefaultInfinity: true });
}

export function point3(bound = 10): fc.Arbitrary<Point3> {
  return fc.tuple(coordinate(bound), coordinate(bound), coordinate(bound));
}

export function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
}

export interface PointSetOptions {
  minLength: number;
  maxLength: number;
  /** Coordinates lie in [-bound, bound]; default 10. */
  bound?: number;
  /**
   * Smallest allowed distance between consecutive points (default 0: repeats allowed).
   * Chordal and centripetal knots divide by these distances, so tests of them ask for a gap.
   */
  minGap?: number;
  /** Also keep the last and first point apart (closed curves). */
  closed?: boolean;
}

/** A list of random 3D points. */
export function pointSet(options: PointSetOptions): fc.Arbitrary<Point3[]> {
  const { minLength, maxLength, bound = 10, minGap = 0, closed = false } = options;
  const points = fc.array(point3(bound), { minLength, maxLength });
  if (minGap <= 0) return points;
  return points.filter((ps) => {
    for (let i = 1; i < ps.length; i++) if (distance(ps[i - 1]!, ps[i]!) < minGap) return false;
    if (closed && distance(ps[ps.length - 1]!, ps[0]!) < minGap) return false;
    return true;
  });
}

/**
 * Random points built as a walk of steps between `minStep` and `maxStep` long, so that
 * consecutive points are well apart without filtering (fast-check's bias towards equal
 * values would otherwise throw many samples away).
 */
export function walk(options: { minLength: number; maxLength: number; minStep?: number; maxStep?: number }): fc.Arbitrary<Point3[]> {
  const { minLength, maxLength, minStep = 0.5, maxStep = 4 } = options;
  const direction = fc
    .tuple(coordinate(1), coordinate(1), coordinate(1))
    .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1);
  const step = fc.tuple(direction, fc.double({ min: minStep, max: maxStep, noNaN: true }));
  return fc.tuple(point3(5), fc.array(step, { minLength: minLength - 1, maxLength: maxLength - 1 })).map(([start, steps]) => {
    const out: Point3[] = [start];
    let [x, y, z] = start;
    for (const [[dx, dy, dz], length] of steps) {
      const k = length / Math.hypot(dx, dy, dz);
      x += dx * k;
      y += dy * k;
      z += dz * k;
      out.push([x, y, z]);
    }
    return out;
  });
}

/** A u in [0, 1], ends included (fast-check's bias makes 0 and 1 frequent). */
export const parameter = fc.double({ min: 0, max: 1, noNaN: true });
