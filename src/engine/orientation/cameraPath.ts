import { mat3, mat4, quat, type ReadonlyVec3 } from 'gl-matrix';
import type { Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import type { PathMotion } from '../speed/pathMotion';
import { requireInteger, type Vec3Like } from '../validate';
import { bankAtSamples, bankFromCurvature, requireBank, type BankOptions, type ResolvedBank } from './banking';
import { createCenterOfInterest, requireMotion, type LookAt, type LookAtKind } from './centerOfInterest';
import { defaultSampleCount, frameFieldOf, requireMethod, sampleFrames, type FrameField, type FrameMethod } from './frames';
import { PARALLEL_SINE } from './rotationMinimizing';
import { MAX_FRAME_COUNT, requireCurve } from './samples';
import { requireUp } from './upVector';

export interface CameraPathOptions {
  /** How the camera's up turns along the path (see FrameMethod); default 'rotation-minimizing'. */
  orientation?: FrameMethod;
  /** Where the camera looks; default { kind: 'along-path' }. */
  lookAt?: LookAt;
  /** World up, default [0, 1, 0] (see FrameOptions.up). */
  up?: Vec3Like;
  /** The path ends where it starts: frames close up and 'ahead' wraps round (see FrameOptions.closed). */
  closed?: boolean;
  /** Roll into turns (see BankOptions); default none. */
  bank?: BankOptions;
  /** Samples of the frame field (see FrameFieldOptions.samples). */
  samples?: number;
}

/**
 * A camera flying a path. Its pose is a world matrix (column-major 4x4, gl-matrix's
 * layout) as gluLookAt builds its frame: columns x (right), y (up), z (back) and the
 * position. The camera looks down its -z, as OpenGL and three.js cameras do, so the
 * matrix can be given to a three.js camera as its matrixWorld (or position + quaternion
 * from positionAt and orientationAt); its inverse is the view matrix (mat4.lookAt).
 */
export interface CameraPath {
  readonly durationSec: number;
  readonly orientation: FrameMethod;
  readonly lookAt: LookAtKind;
  /** The frames of the path the camera's up comes from. */
  readonly field: FrameField;
  /** The world matrix at timeSec in [0, durationSec]. */
  poseAt(timeSec: number, out?: Float64Array): Float64Array;
  /** The camera's position, p = P(U(S(t))). */
  positionAt(timeSec: number, out?: Float64Array): Float64Array;
  /** The point the camera looks at. */
  targetAt(timeSec: number, out?: Float64Array): Float64Array;
  /** Unit view direction, the pose's -z. */
  forwardAt(timeSec: number, out?: Float64Array): Float64Array;
  /** Unit up, the pose's y. */
  upAt(timeSec: number, out?: Float64Array): Float64Array;
  /** Unit right, the pose's x. */
  rightAt(timeSec: number, out?: Float64Array): Float64Array;
  /** The roll into the turn in radians, right-handed about the view direction (negative = banked left). */
  bankAt(timeSec: number): number;
  /**
   * How far the horizon is tilted: the roll in radians, right-handed about the view
   * direction, from the "head up" pose for world up (up perpendicular to the view, towards
   * world up), in (-pi, pi]; beyond pi / 2 either way the shot is upside down. 0 for
   * 'world-up' without banking (and its bank with it); NaN looking straight along world up.
   */
  horizonRollAt(timeSec: number): number;
  /** The pose's rotation as a unit quaternion [x, y, z, w]. */
  orientationAt(timeSec: number, out?: Float64Array): Float64Array;
}

const frame = new Float64Array(9), eye = new Float64Array(3), target = new Float64Array(3), hint = new Float64Array(3);
const curvature = new Float64Array(3), pose = new Float64Array(16), rotation = new Float64Array(9), view = new Float64Array(3);
const VIEW_UP_SAMPLES = 2048;
const state = { timeSec: 0, distance: 0, position: eye, tangent: frame.subarray(0, 3) };

function requireOut(out: Float64Array, size: number): Float64Array {
  if (!(out instanceof Float64Array) || out.length < size) throw new InvalidInputError('out', `must be a Float64Array of at least ${size} numbers`);
  return out;
}

/** Refuses a curve that is not the one `motion` moves along (checked at start, middle and end). */
function requireSameCurve(motion: PathMotion, curve: Curve): void {
  const a = new Float64Array(3), b = new Float64Array(3);
  for (const f of [0, 0.5, 1]) {
    const t = f * motion.durationSec;
    motion.positionAt(t, a);
    curve.point(motion.parameterAt(t), b);
    const gap = Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
    if (!(gap <= 1e-9 * (motion.length + Math.hypot(b[0]!, b[1]!, b[2]!)))) {
      throw new InvalidInputError('curve', `is not the curve \`motion\` moves along: at ${t} s they are ${gap} apart`);
    }
  }
}

/**
 * Rolls the camera axes x (columns 0-2) and y (4-6) of a pose by `angle` about the view
 * direction -z, right-handed: x' = x cos - y sin, y' = x sin + y cos (up tilts to the right
 * for a positive angle).
 */
function roll(m: Float64Array, angle: number): void {
  if (angle === 0) return;
  const c = Math.cos(angle), s = Math.sin(angle);
  for (let k = 0; k < 3; k++) {
    const x = m[k]!, y = m[4 + k]!;
    m[k] = c * x - s * y;
    m[4 + k] = s * x + c * y;
  }
}

/** The sine of the angle between unit a and (not necessarily unit) d of length dn. */
function sineTo(a: ArrayLike<number>, ia: number, d: ArrayLike<number>, dn: number): number {
  const x = a[ia + 1]! * d[2]! - a[ia + 2]! * d[1]!, y = a[ia + 2]! * d[0]! - a[ia]! * d[2]!, z = a[ia]! * d[1]! - a[ia + 1]! * d[0]!;
  return Math.hypot(x, y, z) / dn;
}

/**
 * The camera of the chapter put together: position from the path and the speed control
 * (`motion`, from createPathMotion on `curve`: p = P(U(S(t)))), view direction from the
 * center of interest (`lookAt`), up from the orientation mode's frame at the camera's u
 * (for 'world-up', `up` itself), then the world matrix as gluLookAt builds it: mat4.targetTo
 * with z = (eye - target) / |eye - target|, x = up x z normalized, y = z x x. Banking rolls
 * the result about the view direction by the bank of the path frame at u (BankOptions).
 * Degenerate cases: a target at the camera's own position makes it look along the path;
 * a view direction along the up hint pitches the camera as its limit does (up = -T when
 * looking straight up the hint, +T when straight down). Refuses bad options with the field
 * named (orientation, lookAt.*, up, closed, bank.*, samples), a motion that is not a
 * PathMotion and a curve that is not the motion's.
 */
export function createCameraPath(motion: PathMotion, curve: Curve, options: CameraPathOptions = {}): CameraPath {
  requireMotion(motion, 'motion');
  requireCurve(curve);
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be an object');
  const method = requireMethod(options.orientation ?? 'rotation-minimizing', 'orientation');
  const up = requireUp(options.up, new Float64Array(3));
  const bank: ResolvedBank | null = options.bank === undefined ? null : requireBank(options.bank, 'bank');
  const count = options.samples === undefined ? defaultSampleCount(curve) : requireInteger(options.samples, 1, MAX_FRAME_COUNT, 'samples');
  requireSameCurve(motion, curve);
  const sampled = sampleFrames(curve, count, { method, up, closed: options.closed });
  const field = frameFieldOf(curve, sampled);
  const interest = createCenterOfInterest(motion, curve, options.lookAt, sampled.closed);
  const banks = bank && bank.smoothing > 0 ? bankAtSamples(sampled.samples, sampled.frames.binormals, bank, sampled.closed) : null;
  const worldUp = method === 'world-up';
  const tooClose = 1e-12 * motion.length;

  /** Bank at u, with the frame at u already in `frame`. */
  const bankAtParameter = (u: number): number => {
    if (!bank) return 0;
    if (!banks) {
      field.curvatureAt(u, curvature);
      return bankFromCurvature(curvature[0]! * frame[6]! + curvature[1]! * frame[7]! + curvature[2]! * frame[8]!, bank);
    }
    const k = u >= 1 ? count - 1 : Math.floor(u * count), w = u * count - k;
    return (1 - w) * banks[k]! + w * banks[k + 1]!;
  };

  /**
   * Eye, target and view direction at timeSec into eye, target and `view` (unit); the
   * frame at the camera's u into `frame`. Returns u.
   */
  const aim = (timeSec: number): number => {
    const u = motion.parameterAt(timeSec);
    field.frameAt(u, frame);
    curve.point(u, eye);
    state.timeSec = timeSec;
    state.distance = interest.kind === 'ahead' ? motion.distanceAt(timeSec) : 0;
    interest.targetAt(state, target);
    let dx = target[0]! - eye[0]!, dy = target[1]! - eye[1]!, dz = target[2]! - eye[2]!;
    let dn = Math.hypot(dx, dy, dz);
    if (!(dn > tooClose)) {
      // the target is at the camera: look along the path
      dx = frame[0]!; dy = frame[1]!; dz = frame[2]!; dn = 1;
      target[0] = eye[0]! + dx; target[1] = eye[1]! + dy; target[2] = eye[2]! + dz;
    }
    view[0] = dx / dn; view[1] = dy / dn; view[2] = dz / dn;
    return u;
  };

  /** The up hint from the path frame (already in `frame`) for the view in `view`, into `hint`. */
  const frameHint = (): void => {
    // world up itself for 'world-up' ("head up" about the view direction), else the frame's N
    const source = worldUp ? up : frame, at = worldUp ? 0 : 3;
    const sine = sineTo(source, at, view, 1);
    const along = source[at]! * view[0]! + source[at + 1]! * view[1]! + source[at + 2]! * view[2]!;
    if (sine > PARALLEL_SINE) {
      hint[0] = source[at]!; hint[1] = source[at + 1]!; hint[2] = source[at + 2]!;
    } else if (sineTo(frame, 0, view, 1) > PARALLEL_SINE) {
      // looking along the hint: pitch, as the limit does (up -T looking up the hint, +T down it)
      const sign = along > 0 ? -1 : 1;
      hint[0] = sign * frame[0]!; hint[1] = sign * frame[1]!; hint[2] = sign * frame[2]!;
    } else {
      hint[0] = frame[3]!; hint[1] = frame[4]!; hint[2] = frame[5]!;
    }
  };

  // Looking anywhere but along the path, the path's frames say nothing about the view
  // direction: an up taken from them tilts towards the view and flips when it gets there.
  // The two methods that promise no flips carry their up along the view direction itself,
  // sampled densely over the motion: rotation-minimizing by the smallest rotation from one
  // view direction to the next, incremental-up by the chapter's u = w x v_old, v = u x w.
  const viewUps = interest.kind !== 'along-path' && (method === 'rotation-minimizing' || method === 'incremental-up')
    ? carryUpAlongView(motion.durationSec, method, up, (t) => { aim(t); frameHint(); }, sampled.closed)
    : null;

  const poseAt = (timeSec: number, out: Float64Array = new Float64Array(16)): Float64Array => {
    requireOut(out, 16);
    const u = aim(timeSec);
    if (viewUps) viewUpAt(viewUps, timeSec / motion.durationSec, hint);
    else frameHint();
    mat4.targetTo(out as unknown as mat4, eye as unknown as ReadonlyVec3, target as unknown as ReadonlyVec3, hint as unknown as ReadonlyVec3);
    roll(out, bankAtParameter(u));
    return out;
  };

  const column = (timeSec: number, out: Float64Array, offset: number, sign: number): Float64Array => {
    requireOut(out, 3);
    poseAt(timeSec, pose);
    out[0] = sign * pose[offset]!; out[1] = sign * pose[offset + 1]!; out[2] = sign * pose[offset + 2]!;
    return out;
  };

  return {
    durationSec: motion.durationSec,
    orientation: method,
    lookAt: interest.kind,
    field,
    poseAt,
    positionAt: (timeSec, out = new Float64Array(3)) => column(timeSec, out, 12, 1),
    targetAt: (timeSec, out = new Float64Array(3)) => {
      requireOut(out, 3);
      poseAt(timeSec, pose);
      out.set(target);
      return out;
    },
    forwardAt: (timeSec, out = new Float64Array(3)) => column(timeSec, out, 8, -1),
    upAt: (timeSec, out = new Float64Array(3)) => column(timeSec, out, 4, 1),
    rightAt: (timeSec, out = new Float64Array(3)) => column(timeSec, out, 0, 1),
    bankAt: (timeSec) => {
      const u = motion.parameterAt(timeSec);
      field.frameAt(u, frame);
      return bankAtParameter(u);
    },
    horizonRollAt: (timeSec) => {
      poseAt(timeSec, pose);
      // head up h = up - (up . f) f for the view f = -z; its right f x h; the camera's up y
      const fx = -pose[8]!, fy = -pose[9]!, fz = -pose[10]!;
      const along = up[0]! * fx + up[1]! * fy + up[2]! * fz;
      const hx = up[0]! - along * fx, hy = up[1]! - along * fy, hz = up[2]! - along * fz;
      if (!(Math.hypot(hx, hy, hz) > PARALLEL_SINE * Math.hypot(up[0]!, up[1]!, up[2]!))) return NaN;
      const rx = fy * hz - fz * hy, ry = fz * hx - fx * hz, rz = fx * hy - fy * hx;
      // roll() turns y to x0 sin + y0 cos: the angle is atan2(y . x0, y . y0)
      return Math.atan2(pose[4]! * rx + pose[5]! * ry + pose[6]! * rz, pose[4]! * hx + pose[5]! * hy + pose[6]! * hz);
    },
    orientationAt: (timeSec, out = new Float64Array(4)) => {
      requireOut(out, 4);
      poseAt(timeSec, pose);
      for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) rotation[3 * c + k] = pose[4 * c + k]!;
      quat.fromMat3(out as unknown as quat, rotation as unknown as mat3);
      return quat.normalize(out as unknown as quat, out as unknown as quat) as unknown as Float64Array;
    },
  };
}

/**
 * The up vector carried along the view direction over the motion, at VIEW_UP_SAMPLES + 1
 * equal times (3 numbers each). `sample(t)` leaves the view direction in `view` and the
 * frame's up hint in `hint`; the carried up starts head up (world `up` made perpendicular
 * to the first view), or from the hint where the first view is along `up`. rotation-minimizing: v' = v + 2 (w . v) w' - ((w + w') . v) / (1 + w . w') (w + w'),
 * the smallest rotation taking w to w'; incremental-up: x = w' x v, v' = x x w' (the
 * chapter's update), normalized. Where two view directions are opposite (a half turn in one
 * sample), the up is kept and made perpendicular again. On a closed path, where the camera
 * ends as it starts (and, looking at a second path, only if that ends looking as it
 * started), the up carried once round comes back turned about the view: that turn is
 * spread evenly over the time, so the last pose is the first.
 */
function carryUpAlongView(durationSec: number, method: FrameMethod, up: Float64Array, sample: (timeSec: number) => void, closed: boolean): Float64Array {
  const n = VIEW_UP_SAMPLES;
  const ups = new Float64Array(3 * (n + 1));
  let wx = 0, wy = 0, wz = 0, vx = 0, vy = 0, vz = 0, startX = 0, startY = 0, startZ = 0;
  for (let i = 0; i <= n; i++) {
    sample((durationSec * i) / n);
    const ax = view[0]!, ay = view[1]!, az = view[2]!;
    if (i === 0) {
      // head up to begin with; the frame's hint only when the first view is along world up
      const along = up[0]! * ax + up[1]! * ay + up[2]! * az;
      if (sineTo(up, 0, view, Math.hypot(up[0]!, up[1]!, up[2]!)) > PARALLEL_SINE) {
        vx = up[0]! - along * ax; vy = up[1]! - along * ay; vz = up[2]! - along * az;
      } else {
        vx = hint[0]!; vy = hint[1]!; vz = hint[2]!;
      }
      startX = ax; startY = ay; startZ = az;
    } else if (method === 'rotation-minimizing') {
      const c = 1 + wx * ax + wy * ay + wz * az;
      if (c > 1e-12) {
        const sx = wx + ax, sy = wy + ay, sz = wz + az;
        const wv = wx * vx + wy * vy + wz * vz, sv = (sx * vx + sy * vy + sz * vz) / c;
        vx += 2 * wv * ax - sv * sx; vy += 2 * wv * ay - sv * sy; vz += 2 * wv * az - sv * sz;
      }
    } else {
      const xx = ay * vz - az * vy, xy = az * vx - ax * vz, xz = ax * vy - ay * vx;
      if (Math.hypot(xx, xy, xz) > 1e-12) {
        vx = xy * az - xz * ay; vy = xz * ax - xx * az; vz = xx * ay - xy * ax;
      }
    }
    // keep v unit and perpendicular to the view (rounding, and the cases skipped above)
    const along = vx * ax + vy * ay + vz * az;
    vx -= along * ax; vy -= along * ay; vz -= along * az;
    const norm = Math.hypot(vx, vy, vz);
    if (norm > 1e-12) { vx /= norm; vy /= norm; vz /= norm; }
    ups[3 * i] = vx; ups[3 * i + 1] = vy; ups[3 * i + 2] = vz;
    wx = ax; wy = ay; wz = az;
  }
  // a target path that does not close leaves the last view elsewhere: nothing to close up
  if (closed && wx * startX + wy * startY + wz * startZ > 1 - 1e-9) {
    // the turn from the carried end up to the start's up, about the (shared) view direction
    const sx = ups[0]!, sy = ups[1]!, sz = ups[2]!;
    const cross = (vy * sz - vz * sy) * wx + (vz * sx - vx * sz) * wy + (vx * sy - vy * sx) * wz;
    const phi = Math.atan2(cross, vx * sx + vy * sy + vz * sz);
    for (let i = 1; i <= n; i++) {
      sample((durationSec * i) / n);
      rotateAboutView(ups, 3 * i, (phi * i) / n);
    }
  }
  return ups;
}

/** Turns the unit vector at ups[o] by `angle` about the unit view direction in `view` (Rodrigues; v is perpendicular to it). */
function rotateAboutView(ups: Float64Array, o: number, angle: number): void {
  const c = Math.cos(angle), s = Math.sin(angle);
  const x = ups[o]!, y = ups[o + 1]!, z = ups[o + 2]!;
  const ax = view[0]!, ay = view[1]!, az = view[2]!;
  ups[o] = c * x + s * (ay * z - az * y);
  ups[o + 1] = c * y + s * (az * x - ax * z);
  ups[o + 2] = c * z + s * (ax * y - ay * x);
}

/** The carried up at normalized time t in [0, 1], between its two samples, into out. */
function viewUpAt(ups: Float64Array, t: number, out: Float64Array): void {
  const n = ups.length / 3 - 1;
  const x = Math.min(n, Math.max(0, t * n));
  const k = Math.min(n - 1, Math.floor(x)), f = x - k;
  for (let d = 0; d < 3; d++) out[d] = (1 - f) * ups[3 * k + d]! + f * ups[3 * k + 3 + d]!;
}
