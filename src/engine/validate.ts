import { InvalidInputError } from './errors';

/** Any array-like of 3 numbers: `[x, y, z]`, a Float64Array, a three.js-free tuple. */
export type Vec3Like = ArrayLike<number>;

/** Throws unless `value` is a finite number. */
export function requireFinite(value: number, field: string): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new InvalidInputError(field, `must be a finite number, got ${String(value)}`, 'not-finite', { value: String(value) });
  }
  return value;
}

/** Throws unless `value` is finite and lies in [min, max]. */
export function requireInRange(value: number, min: number, max: number, field: string): number {
  requireFinite(value, field);
  if (value < min || value > max) {
    throw new InvalidInputError(field, `must lie in [${min}, ${max}], got ${value}`, 'out-of-range', { min, max, value });
  }
  return value;
}

/**
 * A time in [startSec, endSec], clamped into it; refused (naming `field`) when it is not a
 * number or lies outside by more than rounding: a time computed as durationSec * i / n
 * lands an ulp past the end, and that is no mistake (1e-12 of the span, as arc length's s).
 */
export function requireTimeIn(timeSec: number, startSec: number, endSec: number, field = 'timeSec', what = `[${startSec}, ${endSec}]`): number {
  const slack = 1e-12 * Math.max(endSec - startSec, Math.abs(endSec));
  if (!(timeSec >= startSec - slack && timeSec <= endSec + slack)) {
    throw new InvalidInputError(field, `must lie in ${what}, got ${String(timeSec)}`);
  }
  return Math.min(endSec, Math.max(startSec, timeSec));
}

/** Throws unless `value` is an integer in [min, max]. */
export function requireInteger(value: number, min: number, max: number, field: string): number {
  requireInRange(value, min, max, field);
  if (!Number.isInteger(value)) throw new InvalidInputError(field, `must be a whole number, got ${value}`, 'not-integer', { value });
  return value;
}

/**
 * Copies a list of 3D points into one flat Float64Array (stride 3), refusing fewer than
 * `minCount` points and any coordinate that is not finite.
 */
export function flattenPoints(points: ReadonlyArray<Vec3Like> | undefined, minCount: number, field: string): Float64Array {
  if (!points || typeof points.length !== 'number') {
    throw new InvalidInputError(field, 'must be an array of [x, y, z] points');
  }
  if (points.length < minCount) {
    throw new InvalidInputError(field, `needs at least ${minCount} points, got ${points.length}`, 'too-few-points', { needed: minCount, got: points.length });
  }
  const flat = new Float64Array(points.length * 3);
  for (let i = 0; i < points.length; i++) {
    const p = points[i];
    if (!p || p.length !== 3) {
      throw new InvalidInputError(`${field}[${i}]`, 'must have exactly 3 coordinates');
    }
    for (let d = 0; d < 3; d++) {
      const value = p[d] as number;
      if (typeof value !== 'number' || !Number.isFinite(value)) {
        throw new InvalidInputError(`${field}[${i}]`, `coordinate ${'xyz'[d]} must be a finite number, got ${String(value)}`, 'not-finite', { index: i, value: String(value) });
      }
      flat[i * 3 + d] = value;
    }
  }
  return flat;
}

/**
 * A per-point parameter given as one number for all points or one number per point
 * (Kochanek-Bartels tension, continuity, bias), expanded to one value per point.
 */
export function perPoint(value: number | ReadonlyArray<number> | undefined, count: number, fallback: number, field: string): Float64Array {
  const out = new Float64Array(count);
  if (value === undefined) return out.fill(fallback);
  if (typeof value === 'number') return out.fill(requireFinite(value, field));
  if (value.length !== count) {
    throw new InvalidInputError(field, `needs one value per point (${count}), got ${value.length}`);
  }
  for (let i = 0; i < count; i++) out[i] = requireFinite(value[i] as number, `${field}[${i}]`);
  return out;
}

/**
 * How far a long computation is (the sphere merge, its embedding, recursive sheets): `done` of
 * `total` units of its own (faces walked, sweeps, sheets reduced), called from inside it at
 * points it names; never after it returns or throws.
 */
export type ProgressCallback = (done: number, total: number) => void;

/** An onProgress option: undefined, or a function (else refused naming the field). */
export function requireProgress(value: unknown, field = 'onProgress'): ProgressCallback | undefined {
  if (value === undefined) return undefined;
  if (typeof value !== 'function') throw new InvalidInputError(field, 'must be a function (done, total) or left out');
  return value as ProgressCallback;
}
