import type { Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import { requireFinite } from '../validate';
import { sampleFrames, type FrameOptions } from './frames';
import type { PathSamples } from './samples';
import { dotAt } from './vectors';

/**
 * Banking: the camera rolls into turns, by an angle that grows with the curvature of the
 * path and is signed by the side the path turns to.
 */
export interface BankOptions {
  /**
   * Roll per unit of sideways curvature, in radians times length: a gentle turn of radius R
   * banks by about scale / R. (A vehicle at speed v banks by atan(v^2 / (g R)); scale plays
   * the part of v^2 / g.) Negative scales lean out of turns.
   */
  scale: number;
  /** The largest roll in radians, in (0, pi/2]; default pi/4. */
  limit?: number;
  /**
   * The width of the smoothing, as a distance along the path (the standard deviation of a
   * Gaussian over arc length, cut off at 3 widths); default 0, no smoothing.
   */
  smoothing?: number;
}

export interface ResolvedBank {
  readonly scale: number;
  readonly limit: number;
  readonly smoothing: number;
}

/** Throws unless `bank` holds a finite scale, a limit in (0, pi/2] and a smoothing >= 0. */
export function requireBank(bank: BankOptions, prefix = ''): ResolvedBank {
  const name = (f: string) => (prefix ? `${prefix}.${f}` : f);
  if (!bank || typeof bank !== 'object') throw new InvalidInputError(prefix || 'bank', 'must be an object { scale, limit?, smoothing? }');
  const scale = requireFinite(bank.scale, name('scale'));
  const limit = requireFinite(bank.limit ?? Math.PI / 4, name('limit'));
  if (!(limit > 0 && limit <= Math.PI / 2)) throw new InvalidInputError(name('limit'), `must lie in (0, pi/2] radians, got ${limit}`);
  const smoothing = requireFinite(bank.smoothing ?? 0, name('smoothing'));
  if (!(smoothing >= 0)) throw new InvalidInputError(name('smoothing'), `must be a distance >= 0, got ${smoothing}`);
  return { scale, limit, smoothing };
}

/**
 * The roll about the tangent (right-handed, radians) for the sideways curvature
 * k = (dT/ds) . B: limit tanh(scale k / limit). A left turn bends towards -B, so k < 0 and
 * the roll is negative, which tilts the up vector N towards -B: the camera banks left.
 * tanh keeps the roll strictly inside the limit and eases into it, where a clamp would
 * put a kink in the motion; for gentle turns the roll is scale k.
 */
export function bankFromCurvature(sideCurvature: number, bank: ResolvedBank): number {
  return bank.limit * Math.tanh((bank.scale * sideCurvature) / bank.limit);
}

/**
 * Smooths `values` (one per sample of `s`) by a Gaussian of standard deviation `width`
 * over distance along the path, cut off at 3 widths, with trapezoid weights for uneven
 * sample spacing; on a closed path the window wraps round the seam (sample count is
 * sample 0). It is a weighted average, so it never leaves the range of the values, it is
 * exactly zero farther than 3 widths from any turn, and, being over distance and not
 * time, it needs no clock or state: the same pose comes out at any frame rate, scrubbing
 * or playing.
 */
export function smoothAlongPath(s: PathSamples, values: Float64Array, width: number, closed: boolean, out: Float64Array): Float64Array {
  const n = s.count, dist = s.distances;
  if (!(width > 0)) {
    out.set(values);
    return out;
  }
  const reach = 3 * width, twoVar = 2 * width * width;
  if (!closed) {
    for (let i = 0; i <= n; i++) {
      let sum = 0, weights = 0;
      for (let j = i; j >= 0 && dist[i]! - dist[j]! <= reach; j--) {
        const g = Math.exp(-((dist[i]! - dist[j]!) ** 2) / twoVar) * (dist[Math.min(n, j + 1)]! - dist[Math.max(0, j - 1)]!);
        sum += g * values[j]!; weights += g;
      }
      for (let j = i + 1; j <= n && dist[j]! - dist[i]! <= reach; j++) {
        const g = Math.exp(-((dist[j]! - dist[i]!) ** 2) / twoVar) * (dist[Math.min(n, j + 1)]! - dist[Math.max(0, j - 1)]!);
        sum += g * values[j]!; weights += g;
      }
      out[i] = weights > 0 ? sum / weights : values[i]!;
    }
    return out;
  }
  // closed: samples 0 .. n-1 are distinct; the step after sample j is dist[j+1] - dist[j]
  const step = (j: number) => dist[j + 1]! - dist[j]!;
  const half = s.length / 2, wide = Math.min(reach, half);
  for (let i = 0; i < n; i++) {
    let sum = 0, weights = 0;
    for (let k = 0, j = i, d = 0; k < n && d <= wide; k++) {
      const g = Math.exp(-(d * d) / twoVar) * (step(j) + step((j + n - 1) % n));
      sum += g * values[j]!; weights += g;
      d += step(j);
      j = (j + 1) % n;
    }
    for (let k = 1, j = (i + n - 1) % n, d = step(j); k < n && d < wide; k++) {
      const g = Math.exp(-(d * d) / twoVar) * (step(j) + step((j + n - 1) % n));
      sum += g * values[j]!; weights += g;
      j = (j + n - 1) % n;
      d += step(j);
    }
    out[i] = weights > 0 ? sum / weights : values[i]!;
  }
  out[n] = out[0]!;
  return out;
}

/** The bank at every sample, from the frames' binormals, smoothed as `bank` asks. */
export function bankAtSamples(s: PathSamples, binormals: Float64Array, bank: ResolvedBank, closed: boolean): Float64Array {
  const raw = new Float64Array(s.count + 1);
  for (let i = 0; i <= s.count; i++) raw[i] = bankFromCurvature(dotAt(s.curvatures, 3 * i, binormals, 3 * i), bank);
  if (!(bank.smoothing > 0)) return raw;
  const smooth = smoothAlongPath(s, raw, bank.smoothing, closed, new Float64Array(s.count + 1));
  // an average of values within the limit is within it, but for the last bit of rounding
  for (let i = 0; i <= s.count; i++) smooth[i] = Math.min(bank.limit, Math.max(-bank.limit, smooth[i]!));
  return smooth;
}

/**
 * The bank angle at u_i = i / count, i = 0 .. count: the roll about the tangent, in radians
 * (right-handed about T; negative banks left), that turns the frames computeFrames gives
 * with `frameOptions` into the turn. It comes from the sideways curvature (dT/ds) . B,
 * through bankFromCurvature (scale, and limit by tanh), then smoothing by a Gaussian over
 * arc length (smoothAlongPath). With 'frenet' frames it is zero: B is perpendicular to the
 * curvature there, the Frenet frame already leans fully into every turn.
 */
export function computeBankAngles(curve: Curve, count: number, bank: BankOptions, frameOptions: FrameOptions = {}): Float64Array {
  const resolved = requireBank(bank);
  const { samples, frames, closed } = sampleFrames(curve, count, frameOptions);
  return bankAtSamples(samples, frames.binormals, resolved, closed);
}
