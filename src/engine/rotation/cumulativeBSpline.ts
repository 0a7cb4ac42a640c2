import { InvalidInputError } from '../errors';
import { keyAt } from './keys';
import { double } from './operators';
import { conjugate, exp, log, multiply, rotationAngle } from './quaternion';

const MAX_FIT_ITERATIONS = 400;
const FIT_TOLERANCE = 1e-14;
const step = new Float64Array(4), inverse = new Float64Array(4), scaled = new Float64Array(3), partial = new Float64Array(4);

/**
 * A C2 rotation curve: Kim, Kim and Shin's cumulative form of the uniform cubic B-spline
 * (SIGGRAPH 1995, "A general construction scheme for unit quaternion curves with simple
 * high order derivatives"). With the cumulative basis B~_j = sum_{l >= j} B_l, segment i is
 *   q(v) = c_{i-1} exp(w_i B~1(v)) exp(w_{i+1} B~2(v)) exp(w_{i+2} B~3(v)),  w_k = log(c_{k-1}^-1 c_k),
 * B~1 = 1 - (1 - v)^3 / 6, B~2 = (1 + 3v + 3v^2 - 2v^3) / 6, B~3 = v^3 / 6: a product of
 * rotations whose angular velocity and acceleration are continuous because the B~ are C2.
 * A B-spline passes near its control points, not through them, so the control points are
 * fitted (each corrected by 1.5 times its key's residual rotation, the Jacobi step of the
 * 1 4 1 / 6 system, until the curve meets every key to 1e-14 rad); reflected phantom
 * control points at the ends make the end keys exact.
 */
export class CumulativeBSpline {
  readonly segmentCount: number;
  /** c_{-1} .. c_N at index k + 1. */
  private readonly control: Float64Array;
  /** w_k = log(c_{k-1}^-1 c_k) for k = 0 .. N, 3 numbers each. */
  private readonly steps: Float64Array;

  constructor(keys: Float64Array) {
    const count = keys.length / 4;
    this.segmentCount = count - 1;
    this.control = new Float64Array((count + 2) * 4);
    this.control.set(keys, 4);
    this.steps = new Float64Array((count + 1) * 3);
    this.fit(keys);
  }

  at(segment: number, v: number, out: Float64Array): Float64Array {
    const u = 1 - v;
    const b1 = 1 - (u * u * u) / 6;
    const b2 = (1 + 3 * v + 3 * v * v - 2 * v * v * v) / 6;
    const b3 = (v * v * v) / 6;
    out.set(this.control.subarray(segment * 4, segment * 4 + 4));
    this.applyStep(out, segment, b1);
    this.applyStep(out, segment + 1, b2);
    return this.applyStep(out, segment + 2, b3);
  }

  /** out = out exp(b w_k). */
  private applyStep(out: Float64Array, k: number, b: number): Float64Array {
    const o = k * 3;
    scaled[0] = this.steps[o]! * b;
    scaled[1] = this.steps[o + 1]! * b;
    scaled[2] = this.steps[o + 2]! * b;
    partial.set(out);
    return multiply(out, partial, exp(step, scaled));
  }

  private point(k: number): Float64Array {
    return this.control.subarray((k + 1) * 4, (k + 2) * 4);
  }

  private updateSteps(): void {
    const count = this.segmentCount + 1;
    double(this.point(-1), this.point(1), this.point(0));
    double(this.point(count), this.point(count - 2), this.point(count - 1));
    for (let k = 0; k <= count; k++) {
      conjugate(inverse, this.point(k - 1));
      log(this.steps.subarray(k * 3, k * 3 + 3), multiply(step, inverse, this.point(k)));
    }
  }

  private fit(keys: Float64Array): void {
    const count = this.segmentCount + 1;
    const value = new Float64Array(4), residual = new Float64Array(4);
    const corrections = new Float64Array(count * 3);
    this.updateSteps();
    let worst = Infinity;
    for (let iteration = 0; iteration < MAX_FIT_ITERATIONS && worst > FIT_TOLERANCE; iteration++) {
      // Jacobi: every residual from the same control points, then every correction
      worst = 0;
      for (let k = 1; k < count - 1; k++) {
        this.at(k, 0, value);
        worst = Math.max(worst, rotationAngle(value, keyAt(keys, k)));
        multiply(residual, conjugate(inverse, value), keyAt(keys, k));
        log(corrections.subarray(k * 3, k * 3 + 3), residual);
      }
      for (let k = 1; k < count - 1; k++) {
        for (let i = 0; i < 3; i++) scaled[i] = 1.5 * corrections[k * 3 + i]!;
        const c = this.point(k);
        partial.set(c);
        multiply(c, partial, exp(step, scaled));
      }
      this.updateSteps();
    }
    if (worst > 1e-9) {
      throw new InvalidInputError('keys', `no C2 curve through these keys was found (off by ${worst.toExponential(1)} rad); are two neighbouring keys almost half a turn apart?`);
    }
  }
}
