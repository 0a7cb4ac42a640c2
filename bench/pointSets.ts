/**
 * The point sets the bench runs on. Each case is one Catmull-Rom curve built twice, once
 * by the engine and once by three.js CatmullRomCurve3, from the same points.
 */
import type { CatmullRomParameterization } from '../src/engine/index';

export type Point = readonly [number, number, number];

export interface BenchCase {
  readonly name: string;
  readonly points: readonly Point[];
  readonly parameterization: CatmullRomParameterization;
  readonly closed: boolean;
}

/**
 * 10 irregularly spaced points (chords from 0.05 to about 3.4) with a hairpin: the path runs
 * out along +x, turns back within a few hundredths around (6.3, 2.9), and returns.
 */
const HAIRPIN: readonly Point[] = [
  [0, 0, 0],
  [0.4, 0.1, 0.05],
  [2.6, 0.7, 0.3],
  [5.1, 1.6, 0.8],
  [6.2, 2.6, 1.0],
  [6.27, 2.9, 1.04],
  [6.22, 2.95, 1.06],
  [5.6, 2.7, 1.2],
  [2.9, 2.2, 1.7],
  [2.5, 3.9, 2.3],
];

/**
 * 12 points of a camera move: a rising, uneven spiral with one near-reversal (points 6-8)
 * and a short hop (points 9-10).
 */
const CAMERA: readonly Point[] = [
  [0, 1, 0],
  [3, 1.2, 1],
  [4.5, 1.8, 4],
  [2, 2.5, 6.5],
  [-1.5, 3, 5.5],
  [-3, 3.1, 2],
  [-2.4, 3.3, 0.4],
  [-2.3, 3.35, 0.25],
  [-2.6, 3.4, 0.5],
  [0.5, 4, -2],
  [0.7, 4.05, -2.1],
  [4, 5, -1],
];

export const CASES: readonly BenchCase[] = [
  { name: 'hairpin, centripetal', points: HAIRPIN, parameterization: 'centripetal', closed: false },
  { name: 'hairpin, uniform', points: HAIRPIN, parameterization: 'uniform', closed: false },
  { name: 'camera, chordal', points: CAMERA, parameterization: 'chordal', closed: false },
  { name: 'camera, centripetal, closed', points: CAMERA, parameterization: 'centripetal', closed: true },
];

/** three.js's name for the parameterization ('catmullrom' is its uniform, tension 0.5). */
export function threeCurveType(p: CatmullRomParameterization): 'catmullrom' | 'centripetal' | 'chordal' {
  return p === 'uniform' ? 'catmullrom' : p;
}
