import {
  createCurve, createKeyedRotation, parameterizeByAngle, createQuaternionSpline, createRotationMotion, distanceTimeCurve, easeConstantAcceleration, easeCubic, easeLinear, easeSine,
  easeSinePiecewise, InvalidInputError, velocityTimeCurve,
  createCameraPath, createPathMotion,
  type CameraPath, type Curve, type CurveSpec, type LookAt, type PathMotion, type QuaternionSpline, type SpeedCurve,
} from '../engine/index';
import type { CameraDoc, PathDoc, RotationDoc, TimingDoc, Vec3 } from './schema';

/** Curve kinds whose keys carry tangents the user can drag. */
export const TANGENT_KINDS = new Set(['hermite', 'bezier']);
/** Curve kinds that can close into a loop. */
export const CLOSABLE_KINDS = new Set(['catmull-rom', 'kochanek-bartels']);
/** Kinds and the knot spacings they accept. */
export const PARAMETERIZATIONS: Partial<Record<string, readonly PathDoc['parameterization'][]>> = {
  'catmull-rom': ['uniform', 'centripetal', 'chordal'],
  'blended-parabolas': ['uniform', 'chordal'],
};

/**
 * The tangent a key uses in Hermite and Bezier paths: its own when the user set one,
 * otherwise the automatic one of uniform Catmull-Rom, (P_{i+1} - P_{i-1}) / 2, with
 * one-sided chords at the ends (as Blender's "auto" handles follow their neighbours).
 */
export function keyTangent(path: PathDoc, index: number): Vec3 {
  const key = path.keys[index]!;
  if (key.tangent) return key.tangent;
  const keys = path.keys;
  const before = keys[Math.max(0, index - 1)]!.position;
  const after = keys[Math.min(keys.length - 1, index + 1)]!.position;
  const scale = index === 0 || index === keys.length - 1 ? 1 : 0.5;
  return [0, 1, 2].map((d) => (after[d]! - before[d]!) * scale) as Vec3;
}

/** The engine spec for the document's path. */
export function curveSpecFromPath(path: PathDoc): CurveSpec {
  const points = path.keys.map((key) => key.position);
  switch (path.kind) {
    case 'catmull-rom':
      return { kind: 'catmull-rom', points, parameterization: path.parameterization, closed: path.closed };
    case 'blended-parabolas':
      return { kind: 'blended-parabolas', points, parameterization: path.parameterization === 'chordal' ? 'chordal' : 'uniform' };
    case 'kochanek-bartels':
      return {
        kind: 'kochanek-bartels', points, closed: path.closed,
        tension: path.keys.map((k) => k.tension), continuity: path.keys.map((k) => k.continuity), bias: path.keys.map((k) => k.bias),
      };
    case 'hermite':
      return { kind: 'hermite', points, tangents: path.keys.map((_, i) => keyTangent(path, i)) };
    case 'bezier':
      return { kind: 'bezier', points: bezierControlPoints(path) };
    default:
      return { kind: path.kind, points };
  }
}

/**
 * Bezier control points from keys and tangents: between keys K_i and K_{i+1}, the handles
 * K_i + T_i / 3 and K_{i+1} - T_{i+1} / 3, since a cubic Bezier's end tangent is three
 * times its first control leg. The Bezier path then equals the Hermite path on the same
 * keys: the interior control points play the role of the tangents.
 */
export function bezierControlPoints(path: PathDoc): Vec3[] {
  const out: Vec3[] = [];
  path.keys.forEach((key, i) => {
    const t = keyTangent(path, i);
    const p = key.position;
    if (i > 0) out.push([p[0] - t[0] / 3, p[1] - t[1] / 3, p[2] - t[2] / 3]);
    out.push(p);
    if (i < path.keys.length - 1) out.push([p[0] + t[0] / 3, p[1] + t[1] / 3, p[2] + t[2] / 3]);
  });
  return out;
}

export type Built<T> = { ok: true; value: T } | { ok: false; error: InvalidInputError };

function attempt<T>(build: () => T): Built<T> {
  try {
    return { ok: true, value: build() };
  } catch (error) {
    if (error instanceof InvalidInputError) return { ok: false, error };
    throw error;
  }
}

/** The path as an engine curve, or the engine's reason it cannot be built (too few keys, ...). */
export function buildCurve(path: PathDoc): Built<Curve> {
  return attempt(() => createCurve(curveSpecFromPath(path)));
}

/** The speed control the timing describes, as an ease with its velocity. */
export function buildEase(timing: TimingDoc): Built<SpeedCurve> {
  return attempt(() => {
    const { preset } = timing;
    switch (timing.mode) {
      case 'distance-time':
        return distanceTimeCurve(timing.distanceKeys);
      case 'velocity-time':
        return velocityTimeCurve(timing.velocityKeys);
      case 'preset':
        switch (preset.kind) {
          case 'linear': return easeLinear();
          case 'sine': return easeSine();
          case 'sine-piecewise': return easeSinePiecewise(preset.k1, preset.k2);
          case 'cubic': return easeCubic();
          case 'constant-acceleration': return easeConstantAcceleration(preset.t1, preset.t2);
        }
    }
  });
}

/** The orientation track as the engine sees it: the curve through the keys and orientation over time. */
export interface RotationBuild {
  /** null with fewer than two keys. */
  readonly spline: QuaternionSpline | null;
  /** When the motion reaches each key: the keys' own times, or where the pace puts them. */
  readonly keyTimesSec: readonly number[];
  /** Orientation at any time of the motion: held before the first key and after the last. */
  orientationAt(timeSec: number, out: Float64Array): Float64Array;
}

/**
 * Orientation over [0, durationSec] from the keys: with 'keys' timing each key is reached at
 * its time; 'even' turns at constant angular speed over the whole motion; 'path-ease' turns
 * by the fraction of the path covered (the speed control's ease). null without keys (the
 * object then faces along the path).
 */
export function buildRotation(rotation: RotationDoc, durationSec: number, ease: SpeedCurve | null): Built<RotationBuild | null> {
  return attempt(() => {
    const keys = rotation.keys;
    if (keys.length === 0) return null;
    if (keys.length === 1) {
      const q = keys[0]!.q;
      return { spline: null, keyTimesSec: [keys[0]!.timeSec], orientationAt: (_t: number, out: Float64Array) => (out.set(q), out) };
    }
    const times = keys.map((k) => k.timeSec);
    if (rotation.timing === 'keys') {
      // tangents scaled by the key spacing: smooth in time, not only from key to key
      const spline = createQuaternionSpline(keys.map((k) => k.q), { method: rotation.method, keyTimesSec: times });
      const keyed = createKeyedRotation(spline, times);
      const first = keys[0]!.timeSec, last = keys[keys.length - 1]!.timeSec;
      return { spline, keyTimesSec: times, orientationAt: (t: number, out: Float64Array) => keyed.orientationAt(Math.min(last, Math.max(first, t)), out) };
    }
    const spline = createQuaternionSpline(keys.map((k) => k.q), { method: rotation.method });
    const byAngle = parameterizeByAngle(spline);
    const paced = createRotationMotion(spline, rotation.timing === 'even' || !ease ? easeLinear() : ease, { durationSec, byAngle });
    // when each key is reached: where the angle turned so far equals the key's share of the whole
    const paceOf = rotation.timing === 'even' || !ease ? (t: number) => t : ease;
    const reached = keys.map((_, i) => durationSec * invertMonotone(paceOf, byAngle.angleAt(i / (keys.length - 1)) / byAngle.totalAngle));
    return { spline, keyTimesSec: reached, orientationAt: (t: number, out: Float64Array) => paced.orientationAt(Math.min(durationSec, Math.max(0, t)), out) };
  });
}

/** The t in [0, 1] where the increasing function `f` reaches `value`, by bisection (to 1e-12). */
function invertMonotone(f: (t: number) => number, value: number): number {
  let lo = 0, hi = 1;
  for (let i = 0; i < 45; i++) {
    const mid = (lo + hi) / 2;
    if (f(mid) < value) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

/**
 * The camera flying the path: its pose at any time from the path, the speed control and
 * the camera settings together (the engine's createCameraPath). A target path is flown by
 * the target in the same time with the same ease. Fails with the engine's reason (a target
 * path with fewer than two keys, up along the whole path for world-up, ...).
 */
export function buildCamera(camera: CameraDoc, path: PathDoc, curve: Curve, motion: PathMotion, ease: SpeedCurve): Built<CameraPath> {
  return attempt(() => {
    const { lookAt } = camera;
    let target: LookAt;
    switch (lookAt.kind) {
      case 'point': target = { kind: 'point', point: lookAt.point }; break;
      case 'ahead': target = { kind: 'ahead', distance: lookAt.distance }; break;
      case 'path': {
        const targetCurve = createCurve({ kind: 'catmull-rom', points: lookAt.path, parameterization: 'centripetal' });
        target = { kind: 'path', motion: createPathMotion(targetCurve, ease, { durationSec: motion.durationSec }) };
        break;
      }
      default: target = { kind: 'along-path' };
    }
    return createCameraPath(motion, curve, {
      orientation: camera.orientation,
      lookAt: target,
      up: camera.up,
      closed: path.closed && CLOSABLE_KINDS.has(path.kind),
      bank: camera.bank.scale > 0 ? { scale: camera.bank.scale, limit: (camera.bank.limitDeg * Math.PI) / 180, smoothing: camera.bank.smoothing } : undefined,
    });
  });
}
