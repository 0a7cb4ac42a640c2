import {
  createCameraPath, createCurve, createPathMotion,
  type CameraPath, type InvalidInputError, type LookAt,
} from '../../engine/index';
import type { Id } from '../ids';
import type { CameraDoc, Vec3 } from '../schema/index';
import { attempt, type Built } from './built';
import { lazy, memoize } from './memo';
import { isClosed } from './path';
import type { EvaluatedObject } from './object';

/** How many poses the overview draws as triads along the path. */
export const TRIAD_COUNT = 48;
/** Frames checked for a flip at most (beyond, equal steps this many). */
const FLIP_SAMPLES = 2400;
/** A flip: the up turns this much from one frame to the next, and far more than the view does. */
const FLIP_ANGLE = Math.PI / 4;

/** The camera's axes at sampled times, flat xyz each (right, up, view direction) and where it is. */
export interface CameraAxes {
  readonly positions: Float64Array;
  readonly rights: Float64Array;
  readonly ups: Float64Array;
  readonly views: Float64Array;
}

/** What the camera looks at, for views to draw and drag: a point, or a second path's keys and the path through them. */
export interface CameraTarget {
  readonly kind: 'point' | 'path';
  /** Each key's id (null: the look-at point) and position. */
  readonly keys: readonly { id: Id | null; position: Vec3 }[];
  /** The target's path sampled (flat xyz), or null for a point. */
  readonly line: Float64Array | null;
}

/**
 * The camera flying the path: its pose at any time from the path, the speed control and
 * the camera settings together (the engine's createCameraPath). A target path is flown by
 * the target in the same time with the same ease. Fails with the engine's reason (a target
 * path with fewer than two keys, up along the whole path for world-up, ...).
 */
export function buildCamera(camera: CameraDoc, rides: EvaluatedObject): Built<CameraPath> | null {
  const curve = rides.path?.curve, motion = rides.motion.motion, ease = rides.motion.ease;
  if (!curve || !motion || !ease || !rides.path) return null;
  const pathDoc = rides.path.path;
  return attempt(() => {
    const { lookAt } = camera;
    let target: LookAt;
    switch (lookAt.kind) {
      case 'point': target = { kind: 'point', point: lookAt.point }; break;
      case 'ahead': target = { kind: 'ahead', distance: lookAt.distance }; break;
      case 'path': {
        const targetCurve = createCurve({ kind: 'catmull-rom', points: lookAt.path.map((k) => k.position), parameterization: 'centripetal' });
        target = { kind: 'path', motion: createPathMotion(targetCurve, ease, { durationSec: motion.durationSec }) };
        break;
      }
      default: target = { kind: 'along-path' };
    }
    return createCameraPath(motion, curve, {
      orientation: camera.orientation,
      lookAt: target,
      up: camera.up,
      closed: isClosed(pathDoc),
      bank: camera.bank.scale > 0 ? { scale: camera.bank.scale, limit: (camera.bank.limitDeg * Math.PI) / 180, smoothing: camera.bank.smoothing } : undefined,
    });
  });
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

const targetOf = memoize((lookAt: CameraDoc['lookAt']): CameraTarget | null => {
  if (lookAt.kind === 'point') return { kind: 'point', keys: [{ id: null, position: lookAt.point }], line: null };
  if (lookAt.kind !== 'path') return null;
  const keys = lookAt.path.map((k) => ({ id: k.id, position: k.position }));
  // the same curve buildCamera moves the target on; a path it cannot build is drawn by its keys alone
  const built = attempt(() => createCurve({ kind: 'catmull-rom', points: lookAt.path.map((k) => k.position), parameterization: 'centripetal' }));
  const line = built.ok ? built.value.pointsInto(new Float64Array(201).map((_, i) => i / 200), new Float64Array(201 * 3)) : null;
  return { kind: 'path', keys, line };
});

/** Why there is no camera move: the object it rides does not move yet, or the camera's own settings. */
export type CameraProblem = { kind: 'rides'; error: InvalidInputError | null } | { kind: 'camera'; error: InvalidInputError };

export interface EvaluatedCamera {
  readonly camera: CameraDoc;
  readonly path: CameraPath | null;
  readonly problem: CameraProblem | null;
  readonly target: CameraTarget | null;
  /** The camera's axes at TRIAD_COUNT + 1 equal steps in time (computed when first read). */
  axes(): CameraAxes | null;
  /** Times (s) of the frames where the up turns over from the frame before (computed when first read). */
  flipsSec(): readonly number[];
}

/**
 * A camera of the project evaluated; memoized on its record, what it rides and the frame
 * rate. The move itself (its frames along the whole path) is built when first read, so an
 * edit that nobody looks at the camera through costs nothing.
 */
export const evaluateCamera = memoize((camera: CameraDoc, rides: EvaluatedObject | null, fps: number): EvaluatedCamera => {
  const target = targetOf(camera.lookAt);
  const built = lazy((): { path: CameraPath | null; problem: CameraProblem | null } => {
    if (!rides) return { path: null, problem: { kind: 'rides', error: null } };
    const made = buildCamera(camera, rides);
    if (!made) return { path: null, problem: { kind: 'rides', error: rides.path?.error ?? rides.motion.easeError } };
    if (!made.ok) return { path: null, problem: { kind: 'camera', error: made.error } };
    // the pose can still be refused at the ends: the move then says so instead of throwing
    const probe = attempt(() => made.value.poseAt(0, new Float64Array(16)) && made.value.poseAt(made.value.durationSec, new Float64Array(16)));
    return probe.ok ? { path: made.value, problem: null } : { path: null, problem: { kind: 'camera', error: probe.error } };
  });
  const axes = lazy(() => {
    const path = built().path;
    const sampled = path ? attempt(() => sampleAxes(path)) : null;
    return sampled?.ok ? sampled.value : null;
  });
  const flips = lazy(() => {
    const path = built().path;
    const found = path ? attempt(() => findFlips(path, fps)) : null;
    return found?.ok ? found.value : [];
  });
  return {
    camera, target,
    get path() { return built().path; },
    get problem() { return built().problem; },
    axes, flipsSec: flips,
  };
});
