import { InvalidInputError } from '../errors';
import type { Ease } from '../speed/ease';
import { requireFinite, requireTimeIn } from '../validate';
import { parameterizeByAngle, type AngleParameterization } from './angularParameterization';
import type { OrientationCurve } from './orientationCurve';

/** Orientation over time. */
export interface RotationMotion {
  readonly durationSec: number;
  /** The curve parameter u at timeSec. */
  parameterAt(timeSec: number): number;
  orientationAt(timeSec: number, out?: Float64Array): Float64Array;
}

function requireDuration(durationSec: number): number {
  requireFinite(durationSec, 'durationSec');
  if (!(durationSec > 0)) throw new InvalidInputError('durationSec', `must be positive, got ${durationSec}`);
  return durationSec;
}

/**
 * Turning through the whole curve over `durationSec` at the pace of `ease` measured in
 * angle: at normalized time t the object has turned ease(t) of the total angle. With
 * easeLinear the angular speed is constant, whatever the curve's own pace between keys.
 */
export function createRotationMotion(spline: OrientationCurve, ease: Ease, options: { durationSec?: number; byAngle?: AngleParameterization } = {}): RotationMotion & { readonly totalAngle: number } {
  if (typeof ease !== 'function') throw new InvalidInputError('ease', 'must be a function from normalized time to normalized angle');
  const durationSec = requireDuration(options.durationSec ?? 1);
  const byAngle = options.byAngle ?? parameterizeByAngle(spline);
  const parameterAt = (time: number): number => {
    const timeSec = requireTimeIn(time, 0, durationSec);
    const fraction = ease(timeSec / durationSec);
    if (!(fraction >= -1e-12 && fraction <= 1 + 1e-12)) {
      throw new InvalidInputError('ease', `must map [0, 1] into [0, 1]; at t = ${timeSec / durationSec} it gave ${String(fraction)}`);
    }
    return byAngle.parameterAt(Math.min(1, Math.max(0, fraction)) * byAngle.totalAngle);
  };
  return {
    durationSec,
    totalAngle: byAngle.totalAngle,
    parameterAt,
    orientationAt: (timeSec, out = new Float64Array(4)) => spline.at(parameterAt(timeSec), out),
  };
}

/**
 * Reaching key i at keyTimesSec[i] (increasing), as keyframes do: between two keys the
 * curve parameter advances linearly in time, so each segment keeps the curve's own pace.
 */
export function createKeyedRotation(spline: OrientationCurve, keyTimesSec: ReadonlyArray<number>): RotationMotion {
  const count = spline.segmentCount + 1;
  if (!Array.isArray(keyTimesSec) || keyTimesSec.length !== count) {
    throw new InvalidInputError('keyTimesSec', `needs one time per key (${count}), got ${Array.isArray(keyTimesSec) ? keyTimesSec.length : String(keyTimesSec)}`);
  }
  const times = Float64Array.from(keyTimesSec, (t, i) => requireFinite(t, `keyTimesSec[${i}]`));
  for (let i = 1; i < count; i++) {
    if (!(times[i]! > times[i - 1]!)) {
      throw new InvalidInputError(`keyTimesSec[${i}]`, `must be later than the key before (${times[i - 1]}), got ${times[i]}`);
    }
  }
  const start = times[0]!, end = times[count - 1]!;
  let last = 0;
  const parameterAt = (time: number): number => {
    const timeSec = requireTimeIn(time, start, end, 'timeSec', `between the first and last key, [${start}, ${end}]`);
    let i = last;
    if (!(times[i]! <= timeSec && timeSec <= times[i + 1]!)) {
      i = 0;
      while (i < count - 2 && times[i + 1]! < timeSec) i++;
      last = i;
    }
    return (i + (timeSec - times[i]!) / (times[i + 1]! - times[i]!)) / (count - 1);
  };
  return {
    durationSec: end - start,
    parameterAt,
    orientationAt: (timeSec, out = new Float64Array(4)) => spline.at(Math.min(1, parameterAt(timeSec)), out),
  };
}
