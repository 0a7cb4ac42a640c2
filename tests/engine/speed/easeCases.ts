/** Every ease and speed curve the engine builds, with the t where its pieces join. */
import {
  distanceTimeCurve, easeConstantAcceleration, easeCubic, easeInOut, easeLinear, easeReverse, easeSine,
  easeSinePiecewise, velocityTimeCurve, type SpeedCurve,
} from '../../../src/engine/index';

export interface EaseCase {
  readonly name: string;
  readonly ease: SpeedCurve;
  /** Where the pieces join: velocity is continuous there, its slope may jump. */
  readonly joins: readonly number[];
}

/** Joins of easeInOut(e): e's joins squeezed into each half, and 1/2. */
const inOutJoins = (joins: readonly number[]) => [...joins.map((t) => t / 2), 0.5, ...joins.map((t) => 1 - t / 2)];

// (t, s) pairs in seconds and metres: t' = (t - 2) / 4, s' = (s - 10) / 40, with a hold from 3 s to 4 s
export const DISTANCE_PAIRS: [number, number][] = [[2, 10], [3, 14], [4, 14], [5, 40], [6, 50]];
// a drawn velocity: start from rest, a bump, a slower cruise, then stop
export const VELOCITY_PAIRS: [number, number][] = [[0, 0], [0.2, 3], [0.5, 1], [0.9, 1], [1, 0]];

export const EASE_CASES: readonly EaseCase[] = [
  { name: 'easeLinear()', ease: easeLinear(), joins: [] },
  { name: 'easeSine()', ease: easeSine(), joins: [] },
  { name: 'easeSinePiecewise(0.2, 0.7)', ease: easeSinePiecewise(0.2, 0.7), joins: [0.2, 0.7] },
  { name: 'easeSinePiecewise(0.5, 0.5)', ease: easeSinePiecewise(0.5, 0.5), joins: [0.5] },
  { name: 'easeSinePiecewise(0, 0.6)', ease: easeSinePiecewise(0, 0.6), joins: [0.6] },
  { name: 'easeSinePiecewise(0.3, 1)', ease: easeSinePiecewise(0.3, 1), joins: [0.3] },
  { name: 'easeSinePiecewise(0, 1)', ease: easeSinePiecewise(0, 1), joins: [] },
  { name: 'easeCubic()', ease: easeCubic(), joins: [] },
  { name: 'easeConstantAcceleration(0.3, 0.6)', ease: easeConstantAcceleration(0.3, 0.6), joins: [0.3, 0.6] },
  { name: 'easeConstantAcceleration(0.5, 0.5)', ease: easeConstantAcceleration(0.5, 0.5), joins: [0.5] },
  { name: 'easeConstantAcceleration(0, 0.4)', ease: easeConstantAcceleration(0, 0.4), joins: [0.4] },
  { name: 'easeConstantAcceleration(0.3, 1)', ease: easeConstantAcceleration(0.3, 1), joins: [0.3] },
  { name: 'easeConstantAcceleration(0.001, 1)', ease: easeConstantAcceleration(0.001, 1), joins: [0.001] },
  { name: 'easeConstantAcceleration(0, 1)', ease: easeConstantAcceleration(0, 1), joins: [] },
  { name: 'easeReverse(easeConstantAcceleration(0.1, 0.5))', ease: easeReverse(easeConstantAcceleration(0.1, 0.5)), joins: [0.5, 0.9] },
  { name: 'easeReverse(easeSine())', ease: easeReverse(easeSine()), joins: [] },
  { name: 'easeInOut(easeCubic())', ease: easeInOut(easeCubic()), joins: inOutJoins([]) },
  { name: 'easeInOut(easeSine())', ease: easeInOut(easeSine()), joins: inOutJoins([]) },
  { name: 'easeInOut(easeConstantAcceleration(0.4, 0.8))', ease: easeInOut(easeConstantAcceleration(0.4, 0.8)), joins: inOutJoins([0.4, 0.8]) },
  { name: 'easeInOut(easeReverse(easeSinePiecewise(0.3, 0.6)))', ease: easeInOut(easeReverse(easeSinePiecewise(0.3, 0.6))), joins: inOutJoins([0.4, 0.7]) },
  { name: 'distanceTimeCurve(5 pairs with a hold)', ease: distanceTimeCurve(DISTANCE_PAIRS), joins: [0.25, 0.5, 0.75] },
  { name: 'velocityTimeCurve(5 pairs)', ease: velocityTimeCurve(VELOCITY_PAIRS), joins: [0.2, 0.5, 0.9] },
];
