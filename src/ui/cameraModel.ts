import { useMemo } from 'react';
import { buildCamera, type CameraDoc, type PathDoc } from '../document/index';
import { createCurve, type CameraPath } from '../engine/index';
import type { CameraAxes } from '../preview/cameraRig';
import type { CurveModel, MotionModel } from './pathModel';

/** How many poses the overview draws as triads along the path. */
export const TRIAD_COUNT = 48;

export interface CameraModel {
  readonly path: CameraPath | null;
  readonly error: string | null;
  /** The camera's axes at TRIAD_COUNT + 1 equal steps in time: the exported pose, banking and target included. */
  readonly axes: CameraAxes | null;
  /** The target path drawn (for 'path' look-at), flat xyz. */
  readonly targetPoints: Float64Array | null;
}

const NONE: CameraModel = { path: null, error: null, axes: null, targetPoints: null };

function sampleAxes(path: CameraPath): CameraAxes {
  const n = TRIAD_COUNT + 1;
  const axes = { positions: new Float64Array(3 * n), rights: new Float64Array(3 * n), ups: new Float64Array(3 * n), views: new Float64Array(3 * n) };
  const pose = new Float64Array(16);
  for (let i = 0; i < n; i++) {
    path.poseAt((path.durationSec * i) / TRIAD_COUNT, pose);
    for (let d = 0; d < 3; d++) {
      axes.rights[3 * i + d] = pose[d]!;
      axes.ups[3 * i + d] = pose[4 + d]!;
      axes.views[3 * i + d] = -pose[8 + d]!;
      axes.positions[3 * i + d] = pose[12 + d]!;
    }
  }
  return axes;
}

export function deriveCameraModel(camera: CameraDoc, pathDoc: PathDoc, curve: CurveModel, motion: MotionModel): CameraModel {
  if (!curve.curve || !motion.motion || !motion.ease) {
    const why = curve.curveError ?? motion.easeError ?? 'the path cannot be measured';
    return { ...NONE, error: `No camera move until the path works: ${why}` };
  }
  const built = buildCamera(camera, pathDoc, curve.curve, motion.motion, motion.ease);
  if (!built.ok) return { ...NONE, error: built.error.message };
  let targetPoints: Float64Array | null = null;
  if (camera.lookAt.kind === 'path') {
    const target = createCurve({ kind: 'catmull-rom', points: camera.lookAt.path, parameterization: 'centripetal' });
    targetPoints = target.pointsInto(new Float64Array(201).map((_, i) => i / 200), new Float64Array(201 * 3));
  }
  return { path: built.value, error: null, axes: sampleAxes(built.value), targetPoints };
}

export function useCameraModel(camera: CameraDoc, path: PathDoc, curve: CurveModel, motion: MotionModel): CameraModel {
  return useMemo(() => deriveCameraModel(camera, path, curve, motion), [camera, path, curve, motion]);
}
