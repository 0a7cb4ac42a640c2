import { useMemo } from 'react';
import { buildCamera, type CameraDoc, type PathDoc } from '../document/index';
import { createCurve, InvalidInputError, type CameraPath } from '../engine/index';
import type { CameraAxes } from '../preview/cameraRig';
import type { CurveModel, MotionModel } from './pathModel';
import type { CameraTarget } from './PathView';

/** How many poses the overview draws as triads along the path. */
export const TRIAD_COUNT = 48;
/** Frames checked for a flip at most (beyond, equal steps this many). */
const FLIP_SAMPLES = 2400;
/** A flip: the up turns this much from one frame to the next, and far more than the view does. */
const FLIP_ANGLE = Math.PI / 4;

export interface CameraModel {
  readonly path: CameraPath | null;
  readonly error: string | null;
  /** The camera's axes at TRIAD_COUNT + 1 equal steps in time: the exported pose, banking and target included. */
  readonly axes: CameraAxes | null;
  /** What the camera looks at, for the views to draw and drag: a point, or a second path's keys and the path through them. */
  readonly target: CameraTarget | null;
  /** Times (s) of the frames where the up turns over from the frame before: a flip the animator will see. */
  readonly flipsSec: readonly number[];
}

function sampleAxes(path: CameraPath): CameraAxes {
  const n = TRIAD_COUNT + 1;
  const axes = { positions: new Float64Array(3 * n), rights: new Float64Array(3 * n), ups: new Float64Array(3 * n), views: new Float64Array(3 * n) };
  const pose = new Float64Array(16);
  for (let i = 0; i < n; i++) {
    path.poseAt(Math.min(path.durationSec, (path.durationSec * i) / TRIAD_COUNT), pose);
    for (let d = 0; d < 3; d++) {
      axes.rights[3 * i + d] = pose[d]!;
      axes.ups[3 * i + d] = pose[4 + d]!;
      axes.views[3 * i + d] = -pose[8 + d]!;
      axes.positions[3 * i + d] = pose[12 + d]!;
    }
  }
  return axes;
}

/**
 * The frames where the camera's up turns by more than FLIP_ANGLE from the frame before
 * while its view turns less than a quarter of that: the shot turns over between two frames.
 */
function findFlips(path: CameraPath, fps: number): number[] {
  const steps = Math.max(1, Math.min(FLIP_SAMPLES, Math.round(path.durationSec * fps)));
  const flips: number[] = [];
  // one pose a frame: up is its column 1, the view its column 2 (negated, which no angle minds)
  const pose = new Float64Array(16), last = new Float64Array(16);
  const angle = (column: number) => {
    const o = 4 * column;
    return Math.acos(Math.min(1, Math.max(-1, pose[o]! * last[o]! + pose[o + 1]! * last[o + 1]! + pose[o + 2]! * last[o + 2]!)));
  };
  for (let i = 0; i <= steps; i++) {
    const t = Math.min(path.durationSec, (path.durationSec * i) / steps);
    path.poseAt(t, pose);
    if (i > 0) {
      const upTurn = angle(1);
      if (upTurn > FLIP_ANGLE && angle(2) < upTurn / 4) flips.push(t);
    }
    last.set(pose);
  }
  return flips;
}

function targetOf(camera: CameraDoc): CameraTarget | null {
  const look = camera.lookAt;
  if (look.kind === 'point') return { kind: 'point', keys: [look.point], line: null };
  if (look.kind !== 'path') return null;
  // the same curve buildCamera moves the target on
  const curve = createCurve({ kind: 'catmull-rom', points: look.path, parameterization: 'centripetal' });
  return { kind: 'path', keys: look.path, line: curve.pointsInto(new Float64Array(201).map((_, i) => i / 200), new Float64Array(201 * 3)) };
}

export function deriveCameraModel(camera: CameraDoc, pathDoc: PathDoc, curve: CurveModel, motion: MotionModel, fps: number): CameraModel {
  const target = targetOf(camera);
  if (!curve.curve || !motion.motion || !motion.ease) {
    const why = curve.curveError ?? motion.easeError ?? 'the path cannot be measured';
    return { path: null, error: `No camera move until the path works: ${why}`, axes: null, target, flipsSec: [] };
  }
  const built = buildCamera(camera, pathDoc, curve.curve, motion.motion, motion.ease);
  if (!built.ok) return { path: null, error: built.error.message, axes: null, target, flipsSec: [] };
  try {
    return { path: built.value, error: null, axes: sampleAxes(built.value), target, flipsSec: findFlips(built.value, fps) };
  } catch (error) {
    if (!(error instanceof InvalidInputError)) throw error;
    return { path: null, error: error.message, axes: null, target, flipsSec: [] };
  }
}

export function useCameraModel(camera: CameraDoc, path: PathDoc, curve: CurveModel, motion: MotionModel, fps: number): CameraModel {
  return useMemo(() => deriveCameraModel(camera, path, curve, motion, fps), [camera, path, curve, motion, fps]);
}
