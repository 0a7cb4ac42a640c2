import { useMemo } from 'react';
import { buildRotation, type RotationBuild, type RotationDoc } from '../document/index';
import { QUATERNION_METHODS, rotateVector, rotationAngle, type QuaternionMethod, type SpeedCurve } from '../engine/index';

export interface RotationModel {
  /** null when there are no keys (the object faces along the path) or they cannot be used. */
  readonly build: RotationBuild | null;
  readonly error: string | null;
}

export function deriveRotationModel(rotation: RotationDoc, durationSec: number, ease: SpeedCurve | null): RotationModel {
  const built = buildRotation(rotation, durationSec, ease);
  return built.ok ? { build: built.value, error: null } : { build: null, error: built.error.message };
}

export function useRotationModel(rotation: RotationDoc, durationSec: number, ease: SpeedCurve | null): RotationModel {
  return useMemo(() => deriveRotationModel(rotation, durationSec, ease), [rotation, durationSec, ease]);
}

/** One method's orientation sampled at equal times, what the sphere view and the speed plot draw. */
export interface MethodSamples {
  readonly method: QuaternionMethod;
  /** The local +z (the nose) turned by each sample, 3 numbers each. */
  readonly forward: Float64Array;
  /** Angular speed between successive samples, in degrees per second (samples - 1 values). */
  readonly speedDegPerSec: Float64Array;
}

const NOSE = Float64Array.of(0, 0, 1);

/** Samples every method on the same keys and timing, at count + 1 equal times over the motion. */
export function sampleMethods(rotation: RotationDoc, durationSec: number, ease: SpeedCurve | null, count: number): MethodSamples[] {
  if (rotation.keys.length < 2) return [];
  const q = new Float64Array(4), previous = new Float64Array(4);
  const out: MethodSamples[] = [];
  for (const method of QUATERNION_METHODS) {
    const built = buildRotation({ ...rotation, method }, durationSec, ease);
    if (!built.ok || !built.value) continue;
    const forward = new Float64Array((count + 1) * 3);
    const speed = new Float64Array(count);
    const dt = durationSec / count;
    for (let i = 0; i <= count; i++) {
      built.value.orientationAt(Math.min(durationSec, i * dt), q);
      rotateVector(forward.subarray(i * 3, i * 3 + 3), q, NOSE);
      if (i > 0) speed[i - 1] = (rotationAngle(previous, q) / dt) * (180 / Math.PI);
      previous.set(q);
    }
    out.push({ method, forward, speedDegPerSec: speed });
  }
  return out;
}

export function useMethodSamples(rotation: RotationDoc, durationSec: number, ease: SpeedCurve | null, count: number): MethodSamples[] {
  return useMemo(() => sampleMethods(rotation, durationSec, ease, count), [rotation, durationSec, ease, count]);
}
