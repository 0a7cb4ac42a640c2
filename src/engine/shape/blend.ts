/**
 * Shape interpolation when both shapes share one vertex-edge topology (the chapter's
 * "Matching Topology": the vertices move vertex by vertex) and the multivariate blend of
 * several targets by weights (blend shapes / morph targets, relative to a base as glTF's
 * morph targets and Blender's relative shape keys are).
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints } from '../mesh';
import { requireFinite } from '../validate';

/** Throws unless `values` is a Float64Array of `length` numbers; names `field`. */
function requireSameLength(values: unknown, length: number, field: string): Float64Array {
  if (!(values instanceof Float64Array)) throw new InvalidInputError(field, `must be a Float64Array of ${length} numbers`);
  if (values.length !== length) {
    throw new InvalidInputError(field, `must have ${length} numbers (as many as the first shape), got ${values.length}`,
      'invalid', { needed: length, got: values.length });
  }
  return values;
}

/**
 * out = (1 - t) a + t b, coordinate by coordinate (positions 3 a vertex, one topology):
 * written as a + t (b - a), which is exact at t = 0; at t = 1 the result is within an ulp of b.
 * `t` may lie outside [0, 1] (extrapolation). `out` may be `a` or `b`. Returns `out`.
 */
export function interpolateVertices(a: Float64Array, b: Float64Array, t: number, out: Float64Array): Float64Array {
  requireFlatPoints(a, 3, 'a');
  const n = a.length;
  requireSameLength(b, n, 'b');
  requireFlatPoints(b, 3, 'b');
  requireFinite(t, 't');
  requireSameLength(out, n, 'out');
  if (t === 1) {
    // (1 - t) a + t b at t = 1 is b exactly: copy it so the last frame is the target itself
    if (out !== b) out.set(b);
    return out;
  }
  for (let i = 0; i < n; i++) {
    const ai = a[i]!;
    out[i] = ai + t * (b[i]! - ai);
  }
  return out;
}

/**
 * The relative multivariate blend: out = base + sum_i w_i (target_i - base), any number of
 * targets (none gives the base back). Weights may be any finite numbers (negative and
 * above 1 extrapolate). Refused: a target or out of another length than base (field
 * `targets[i]` / `out`), a non-finite coordinate or weight (`base`, `targets[i]`,
 * `weights[i]`), and a weights list of another length than targets (`weights`).
 * Summed in target order, base + w_0 d_0 + w_1 d_1 + ... (d_k = target_k - base), the same
 * rounding whether `out` is a new array (target by target) or `base` or a target (then
 * coordinate by coordinate, each read before it is written). Returns `out`.
 */
export function blendShapes(base: Float64Array, targets: ReadonlyArray<Float64Array>, weights: ArrayLike<number>,
  out: Float64Array): Float64Array {
  requireFlatPoints(base, 3, 'base');
  const n = base.length;
  if (!targets || typeof targets.length !== 'number') throw new InvalidInputError('targets', 'must be an array of Float64Arrays');
  if (!weights || typeof weights.length !== 'number') throw new InvalidInputError('weights', 'must be an array of numbers');
  if (weights.length !== targets.length) {
    throw new InvalidInputError('weights', `needs one weight a target (${targets.length}), got ${weights.length}`,
      'invalid', { needed: targets.length, got: weights.length });
  }
  for (let k = 0; k < targets.length; k++) {
    requireSameLength(targets[k], n, `targets[${k}]`);
    requireFlatPoints(targets[k], 3, `targets[${k}]`);
    requireFinite(weights[k]!, `weights[${k}]`);
  }
  requireSameLength(out, n, 'out');
  const count = targets.length;
  let aliased = out === base;
  for (let k = 0; k < count; k++) if (targets[k] === out) aliased = true;
  if (!aliased) {
    // target by target over contiguous rows (the fast order): out = base, then out += w_k (target_k - base)
    out.set(base);
    for (let k = 0; k < count; k++) {
      const w = weights[k]!, target = targets[k]!;
      if (w === 0) continue;
      for (let i = 0; i < n; i++) out[i] += w * (target[i]! - base[i]!);
    }
    return out;
  }
  for (let i = 0; i < n; i++) {
    // out is base or a target: coordinate by coordinate, each read before it is written
    const b = base[i]!;
    let value = b;
    for (let k = 0; k < count; k++) value += weights[k]! * (targets[k]![i]! - b);
    out[i] = value;
  }
  return out;
}
