import { useMemo } from 'react';
import { buildCurve, buildEase, type PathDoc, type TimingDoc } from '../document/index';
import {
  createPathMotion, InvalidInputError, parameterizeByArcLength,
  type ArcLengthParameterization, type Curve, type PathMotion, type SpeedCurve,
} from '../engine/index';
import { describeCurveProblem, describeTimingProblem } from './messages';

export const CURVE_SAMPLES = 400;

/** The path as the engine sees it, derived from the document (never stored). */
export interface CurveModel {
  readonly curve: Curve | null;
  /** Why the path cannot be built or measured (the engine's message), when it cannot. */
  readonly curveError: string | null;
  /** CURVE_SAMPLES + 1 points at equal u. */
  readonly samples: Float64Array | null;
  readonly arcLength: ArcLengthParameterization | null;
}

export interface MotionModel {
  readonly ease: SpeedCurve | null;
  readonly easeError: string | null;
  readonly motion: PathMotion | null;
}

export function deriveCurveModel(path: PathDoc): CurveModel {
  const built = buildCurve(path);
  if (!built.ok) return { curve: null, curveError: describeCurveProblem(path, built.error), samples: null, arcLength: null };
  const curve = built.value;
  const us = new Float64Array(CURVE_SAMPLES + 1).map((_, i) => i / CURVE_SAMPLES);
  const samples = curve.pointsInto(us, new Float64Array(us.length * 3));
  try {
    return { curve, curveError: null, samples, arcLength: parameterizeByArcLength(curve) };
  } catch (error) {
    if (!(error instanceof InvalidInputError)) throw error;
    return { curve, curveError: describeCurveProblem(path, error), samples, arcLength: null };
  }
}

export function deriveMotionModel(curve: CurveModel, timing: TimingDoc): MotionModel {
  const built = buildEase(timing);
  if (!built.ok) return { ease: null, easeError: describeTimingProblem(built.error), motion: null };
  if (!curve.curve || !curve.arcLength) return { ease: built.value, easeError: null, motion: null };
  const motion = createPathMotion(curve.curve, built.value, { durationSec: timing.durationSec, parameterization: curve.arcLength });
  return { ease: built.value, easeError: null, motion };
}

export function useCurveModel(path: PathDoc): CurveModel {
  return useMemo(() => deriveCurveModel(path), [path]);
}

export function useMotionModel(curve: CurveModel, timing: TimingDoc): MotionModel {
  return useMemo(() => deriveMotionModel(curve, timing), [curve, timing]);
}
