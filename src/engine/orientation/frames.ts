import { requireParameter, type Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import { requireInteger, type Vec3Like } from '../validate';
import { frenetNormals } from './frenet';
import { carryNormal, PARALLEL_SINE, rotationMinimizingNormals } from './rotationMinimizing';
import {
  MAX_FRAME_COUNT, requireCurve, samplePath, stationaryTangent, tangentAndCurvature, type PathSamples,
} from './samples';
import { incrementalUpNormals, requireUp, worldUpNormals } from './upVector';
import { crossAt, doubleReflect, orthonormalizeAgainst, rotateAbout, signedAngle } from './vectors';

/**
 * How the frame along a path turns about its tangent:
 * - 'rotation-minimizing' (default): as little as possible (double reflection, Wang et al. 2008); never flips.
 * - 'frenet': N towards the centre of curvature; flips at inflections.
 * - 'world-up': N = the part of `up` perpendicular to T ("head up").
 * - 'incremental-up': the chapter's u = w x v_old, v = u x w, starting from `up`.
 */
export type FrameMethod = 'frenet' | 'rotation-minimizing' | 'world-up' | 'incremental-up';
export const FRAME_METHODS: readonly FrameMethod[] = ['rotation-minimizing', 'frenet', 'world-up', 'incremental-up'];

export interface FrameOptions {
  /** Default 'rotation-minimizing'. */
  method?: FrameMethod;
  /**
   * The up direction, default [0, 1, 0]. world-up keeps N as near it as it can at every
   * sample; incremental-up and rotation-minimizing start from it ("head up" where the path
   * starts) and frenet uses it only on a path with no curvature at all.
   */
  up?: Vec3Like;
  /**
   * The path ends where it starts (P(1) = P(0); refused otherwise). The methods that carry
   * a frame along (rotation-minimizing, incremental-up) then spread the twist left over
   * after one round evenly by distance, so the last frame agrees with the first; frenet
   * fills a straight run across the seam from both sides. world-up frames depend on the
   * local tangent only and need nothing.
   */
  closed?: boolean;
}

/**
 * Frames at u_i = i / count, i = 0 .. count, 3 numbers per vector (vector i at 3i): the unit
 * tangent T = P'/|P'|, the normal N (the camera's up) and the binormal B = T x N (its
 * right); right-handed and orthonormal.
 */
export interface Frames {
  readonly tangents: Float64Array;
  readonly normals: Float64Array;
  readonly binormals: Float64Array;
}

/** Throws unless `method` is one of FRAME_METHODS. */
export function requireMethod(method: unknown, field = 'method'): FrameMethod {
  if (!(FRAME_METHODS as readonly unknown[]).includes(method)) {
    throw new InvalidInputError(field, `must be one of ${FRAME_METHODS.join(', ')}, got ${String(method)}`);
  }
  return method as FrameMethod;
}

/** Throws unless `closed` is a boolean (or undefined, false) and, when true, the path closes. */
export function requireClosed(s: PathSamples, closed: unknown, field = 'closed'): boolean {
  if (closed === undefined || closed === false) return false;
  if (closed !== true) throw new InvalidInputError(field, `must be true or false, got ${String(closed)}`);
  const p = s.points, e = 3 * s.count;
  const gap = Math.hypot(p[e]! - p[0]!, p[e + 1]! - p[1]!, p[e + 2]! - p[2]!);
  if (!(gap <= 1e-9 * s.length)) {
    throw new InvalidInputError(field, `is true but the path does not close: P(1) is ${gap} from P(0) (path length ${s.length})`);
  }
  return true;
}

/** Writes B = T x N for every sample. */
function fillBinormals(tangents: Float64Array, normals: Float64Array, binormals: Float64Array): void {
  for (let o = 0; o < tangents.length; o += 3) crossAt(binormals, o, tangents, o, normals, o);
}

/** The samples, the frames on them, and the options they were made with. */
export interface SampledFrames {
  readonly samples: PathSamples;
  readonly frames: Frames;
  readonly method: FrameMethod;
  readonly up: Float64Array;
  readonly closed: boolean;
}

/** computeFrames, keeping the samples (for the frame field, banking and the camera). */
export function sampleFrames(curve: Curve, count: number, options: FrameOptions = {}, field = ''): SampledFrames {
  const name = (f: string) => (field ? `${field}.${f}` : f);
  if (!options || typeof options !== 'object') throw new InvalidInputError(field || 'options', 'must be an object');
  const method = requireMethod(options.method ?? 'rotation-minimizing', name('method'));
  const up = requireUp(options.up, new Float64Array(3), name('up'));
  const samples = samplePath(curve, count);
  const closed = requireClosed(samples, options.closed, name('closed'));
  const normals = new Float64Array(samples.tangents.length);
  switch (method) {
    case 'rotation-minimizing': rotationMinimizingNormals(samples, normals, up, closed); break;
    case 'frenet': frenetNormals(samples, normals, up, closed); break;
    case 'world-up': worldUpNormals(samples, normals, up); break;
    case 'incremental-up': incrementalUpNormals(samples, normals, up, closed); break;
  }
  const binormals = new Float64Array(normals.length);
  fillBinormals(samples.tangents, normals, binormals);
  return { samples, frames: { tangents: samples.tangents, normals, binormals }, method, up, closed };
}

/**
 * The frame of `curve` at count + 1 evenly spaced parameters u = i / count, by `method`
 * (default 'rotation-minimizing'). T = P'/|P'| (where the curve stands still, the limit of
 * it, from P''); N by the method; B = T x N. Sources: the seed chapter (Frenet frame and its
 * remedy where the curvature vanishes, "head up" world up, the incremental up vector) and
 * Wang, Juttler, Zheng and Liu, "Computation of rotation minimizing frames" (ACM TOG 2008)
 * for the double reflection method. Refuses a count that is not a whole number in
 * [1, 1e6], an unknown method, a zero or non-finite `up`, `closed` on a path that does not
 * close, and (world-up, incremental-up) an `up` along the whole path.
 */
export function computeFrames(curve: Curve, count: number, options: FrameOptions = {}): Frames {
  return sampleFrames(curve, count, options).frames;
}

/** The frame at any u, not only at samples. */
export interface FrameField {
  readonly method: FrameMethod;
  /** The frames at the samples the field interpolates (u = i / sampleCount). */
  readonly frames: Frames;
  readonly sampleCount: number;
  /**
   * The frame at u in [0, 1] as 9 numbers T, N, B (a column-major mat3 with columns T, N, B),
   * written into `out` and returned.
   */
  frameAt(u: number, out?: Float64Array): Float64Array;
  /** The curvature vector dT/ds at u (zero where the curve is straight or stands still). */
  curvatureAt(u: number, out?: Float64Array): Float64Array;
}

export interface FrameFieldOptions extends FrameOptions {
  /** Samples the frames are carried between; default 64 per curve segment, within [256, 4096]. */
  samples?: number;
}

/** The default number of samples of a frame field for `curve`. */
export function defaultSampleCount(curve: Curve): number {
  const segments = Number.isInteger(curve.segmentCount) && curve.segmentCount > 0 ? curve.segmentCount : 1;
  return Math.min(4096, Math.max(256, 64 * segments));
}

const point = new Float64Array(3), d = new Float64Array(3), dd = new Float64Array(3), kv = new Float64Array(3);
const turned = new Float64Array(3);

class SampledFrameField implements FrameField {
  readonly method: FrameMethod;
  readonly frames: Frames;
  readonly sampleCount: number;
  private readonly s: PathSamples;
  private readonly up: Float64Array;
  /** Per interval k: the angle about T_{k+1} from N_k carried to sample k+1 to N_{k+1}. */
  private readonly twist: Float64Array;

  constructor(private readonly curve: Curve, sampled: SampledFrames) {
    this.method = sampled.method;
    this.frames = sampled.frames;
    this.s = sampled.samples;
    this.sampleCount = this.s.count;
    this.up = sampled.up;
    const n = this.s.count, normals = sampled.frames.normals, tangents = this.s.tangents;
    this.twist = new Float64Array(n);
    for (let k = 0; k < n; k++) {
      carryNormal(this.s, normals, k, k + 1, turned, 0);
      this.twist[k] = signedAngle(turned, 0, normals, 3 * k + 3, tangents, 3 * k + 3);
    }
  }

  /** Writes T(u) into out[0..2] and the curvature vector into kv; returns 1 where straight. */
  private tangentAt(u: number, out: Float64Array, k: number, w: number): number {
    const curve = this.curve, s = this.s;
    curve.point(u, point);
    curve.derivative(u, d);
    curve.secondDerivative(u, dd);
    const speed = Math.hypot(d[0]!, d[1]!, d[2]!);
    if (!Number.isFinite(speed) || !Number.isFinite(dd[0]! + dd[1]! + dd[2]!) || !Number.isFinite(point[0]! + point[1]! + point[2]!)) {
      throw new InvalidInputError('curve', `gives a value that is not a finite number at u = ${u}`);
    }
    if (speed > 1e-10 * s.maxSpeed) return tangentAndCurvature(out, kv, 0, d, 0, dd, 0, speed, s.length);
    kv.fill(0);
    if (!stationaryTangent(out, 0, dd, 0, u)) {
      const from = 3 * (w < 0.5 ? k : k + 1);
      out[0] = s.tangents[from]!; out[1] = s.tangents[from + 1]!; out[2] = s.tangents[from + 2]!;
    }
    return 1;
  }

  frameAt(u: number, out: Float64Array = new Float64Array(9)): Float64Array {
    requireParameter(u);
    if (!(out instanceof Float64Array) || out.length < 9) throw new InvalidInputError('out', 'must be a Float64Array of at least 9 numbers (T, N, B)');
    const s = this.s, n = s.count;
    const k = u >= 1 ? n - 1 : Math.floor(u * n);
    const w = u * n - k;
    const straight = this.tangentAt(u, out, k, w);
    let direct = false;
    if (this.method === 'world-up') {
      const up = this.up;
      const sine = Math.hypot(up[1]! * out[2]! - up[2]! * out[1]!, up[2]! * out[0]! - up[0]! * out[2]!, up[0]! * out[1]! - up[1]! * out[0]!);
      if (sine > PARALLEL_SINE) {
        out[3] = up[0]!; out[4] = up[1]!; out[5] = up[2]!;
        direct = true;
      }
    } else if (this.method === 'frenet' && !straight && !s.straight[k] && !s.straight[k + 1]) {
      out[3] = kv[0]!; out[4] = kv[1]!; out[5] = kv[2]!;
      direct = true;
    }
    if (direct) {
      orthonormalizeAgainst(out, 3, out, 0);
    } else {
      // carry the frame of the sample before u to u, then turn it by the share w of the
      // interval's twist, so the field meets the next sample's frame exactly
      const normals = this.frames.normals, tiny = 1e-14 * s.length;
      doubleReflect(out, 3, normals, 3 * k, s.points, s.tangents, 3 * k, point, out, 0, tiny * tiny);
      rotateAbout(out, 3, out, 0, w * this.twist[k]!);
    }
    crossAt(out, 6, out, 0, out, 3);
    return out;
  }

  curvatureAt(u: number, out: Float64Array = new Float64Array(3)): Float64Array {
    requireParameter(u);
    if (!(out instanceof Float64Array) || out.length < 3) throw new InvalidInputError('out', 'must be a Float64Array of at least 3 numbers');
    const n = this.s.count;
    const k = u >= 1 ? n - 1 : Math.floor(u * n);
    this.tangentAt(u, turned, k, u * n - k);
    out[0] = kv[0]!; out[1] = kv[1]!; out[2] = kv[2]!;
    return out;
  }
}

/**
 * Frames of `curve` at any u in [0, 1], by the same methods and options as computeFrames.
 * The frames are computed at `samples` + 1 evenly spaced parameters; at any u, T is exact
 * (from P'), frenet and world-up normals are computed directly where they are defined, and
 * otherwise the frame of the sample before u is carried to u by one double reflection and
 * turned by the matching share of the twist to the next sample, so the field is continuous
 * and passes through every sampled frame.
 */
export function createFrameField(curve: Curve, options: FrameFieldOptions = {}, field = ''): FrameField {
  requireCurve(curve);
  if (!options || typeof options !== 'object') throw new InvalidInputError(field || 'options', 'must be an object');
  const count = options.samples === undefined ? defaultSampleCount(curve)
    : requireInteger(options.samples, 1, MAX_FRAME_COUNT, field ? `${field}.samples` : 'samples');
  return frameFieldOf(curve, sampleFrames(curve, count, options, field));
}

/** The frame field through frames already sampled from `curve` by sampleFrames. */
export function frameFieldOf(curve: Curve, sampled: SampledFrames): FrameField {
  return new SampledFrameField(curve, sampled);
}
