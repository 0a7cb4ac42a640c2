import { useMemo } from 'react';
import { buildCamera, CLOSABLE_KINDS, type CameraDoc, type PathDoc } from '../document/index';
import { computeFrames, createCurve, InvalidInputError, type CameraPath, type Frames } from '../engine/index';
import type { CurveModel, MotionModel } from './pathModel';

/** How many frames the overview draws as triads along the path. */
export const TRIAD_COUNT = 48;

export interface CameraModel {
  readonly path: CameraPath | null;
  readonly error: string | null;
  /** The orientation method's frames at TRIAD_COUNT + 1 equal steps in u, and where they sit. */
  readonly frames: Frames | null;
  readonly framePositions: Float64Array | null;
  /** The target path drawn (for 'path' look-at), flat xyz. */
  readonly targetPoints: Float64Array | null;
}

const NONE: CameraModel = { path: null, error: null, frames: null, framePositions: null, targetPoints: null };

export function deriveCameraModel(camera: CameraDoc, pathDoc: PathDoc, curve: CurveModel, motion: MotionModel): CameraModel {
  if (!curve.curve || !motion.motion || !motion.ease) return NONE;
  const built = buildCamera(camera, pathDoc, curve.curve, motion.motion, motion.ease);
  if (!built.ok) return { ...NONE, error: built.error.message };
  let frames: Frames | null = null;
  let framePositions: Float64Array | null = null;
  try {
    frames = computeFrames(curve.curve, TRIAD_COUNT, {
      method: camera.orientation, up: camera.up, closed: pathDoc.closed && CLOSABLE_KINDS.has(pathDoc.kind),
    });
    framePositions = curve.curve.pointsInto(new Float64Array(TRIAD_COUNT + 1).map((_, i) => i / TRIAD_COUNT), new Float64Array((TRIAD_COUNT + 1) * 3));
  } catch (error) {
    if (!(error instanceof InvalidInputError)) throw error;
  }
  let targetPoints: Float64Array | null = null;
  if (camera.lookAt.kind === 'path') {
    const target = createCurve({ kind: 'catmull-rom', points: camera.lookAt.path, parameterization: 'centripetal' });
    targetPoints = target.pointsInto(new Float64Array(201).map((_, i) => i / 200), new Float64Array(201 * 3));
  }
  return { path: built.value, error: null, frames, framePositions, targetPoints };
}

export function useCameraModel(camera: CameraDoc, path: PathDoc, curve: CurveModel, motion: MotionModel): CameraModel {
  return useMemo(() => deriveCameraModel(camera, path, curve, motion), [camera, path, curve, motion]);
}
