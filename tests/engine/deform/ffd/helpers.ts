/**
 * What the FFD tests share: random lattices on skew axes, points given by their lattice
 * coordinates, and the seed's formula written as it stands (binomials and powers in the
 * triple sum) as the reference the engine is checked against.
 */
import fc from 'fast-check';
import { createLattice, type Lattice } from '../../../../src/engine/index';
import { uniform } from '../meshes';

export type V3 = [number, number, number];

/** C(n, k) by the product formula. */
export function binomial(n: number, k: number): number {
  let c = 1;
  for (let i = 1; i <= k; i++) c = (c * (n - k + i)) / i;
  return c;
}

/** The seed's B_i^d(t) = C(d, i) (1 - t)^(d - i) t^i. */
export function naiveBernstein(d: number, i: number, t: number): number {
  return binomial(d, i) * (1 - t) ** (d - i) * t ** i;
}

/** The seed's trivariate sum over `points` (the lattice's layout) at (s, t, u), in full (not the displacement form). */
export function naiveSum(lattice: Lattice, points: Float64Array, s: number, t: number, u: number): V3 {
  const [l, m, n] = lattice.divisions;
  const out: V3 = [0, 0, 0];
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        const w = naiveBernstein(l, i, s) * naiveBernstein(m, j, t) * naiveBernstein(n, k, u);
        const o = 3 * ((i * (m + 1) + j) * (n + 1) + k);
        for (let d = 0; d < 3; d++) out[d] += w * points[o + d]!;
      }
    }
  }
  return out;
}

/** P0 + s S + t T + u U. */
export function latticePoint(lattice: Lattice, s: number, t: number, u: number): V3 {
  const [S, T, U] = lattice.axes, P0 = lattice.origin;
  return [0, 1, 2].map((d) => P0[d]! + s * S[d]! + t * T[d]! + u * U[d]!) as V3;
}

export const vec3 = (bound: number): fc.Arbitrary<V3> => fc.tuple(uniform(-bound, bound), uniform(-bound, bound), uniform(-bound, bound));

/**
 * Skew axes: each axis a random vector of length 0.5 to 4, kept when the box they span is
 * not too flat (|S.(T x U)| >= 0.2 |S| |T| |U|), so registration keeps 15 digits.
 */
export const skewAxes: fc.Arbitrary<[V3, V3, V3]> = fc.tuple(vec3(3), vec3(3), vec3(3)).filter(([S, T, U]) => {
  const len = (a: V3) => Math.hypot(...a);
  if (len(S) < 0.5 || len(T) < 0.5 || len(U) < 0.5) return false;
  const c: V3 = [T[1] * U[2] - T[2] * U[1], T[2] * U[0] - T[0] * U[2], T[0] * U[1] - T[1] * U[0]];
  return Math.abs(S[0] * c[0] + S[1] * c[1] + S[2] * c[2]) >= 0.2 * len(S) * len(T) * len(U);
});

/** Random lattices: origin in [-3, 3]^3, skew axes, divisions 1..6 each (unequal degrees). */
export const latticeArb: fc.Arbitrary<Lattice> = fc.record({
  origin: vec3(3),
  axes: skewAxes,
  divisions: fc.tuple(fc.integer({ min: 1, max: 6 }), fc.integer({ min: 1, max: 6 }), fc.integer({ min: 1, max: 6 })),
}).map((o) => createLattice(o));

/** Lattice coordinates, a few of them outside [0, 1]. */
export const stuArb = (min = 0, max = 1): fc.Arbitrary<V3> => fc.tuple(uniform(min, max), uniform(min, max), uniform(min, max));

export function pointsAt(lattice: Lattice, coordinates: V3[]): Float64Array {
  return Float64Array.from(coordinates.flatMap(([s, t, u]) => latticePoint(lattice, s, t, u)));
}

/** Largest coordinate magnitude of the lattice's points (what errors are measured against), at least 1. */
export function extentOf(points: Float64Array): number {
  let m = 1;
  for (let k = 0; k < points.length; k++) m = Math.max(m, Math.abs(points[k]!));
  return m;
}
