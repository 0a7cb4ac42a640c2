/**
 * One interface for every deformer, so that a stack of them is a list: each takes 3D
 * positions (3 numbers a vertex) and writes the deformed ones to `out` (same length; may be
 * the input itself). Adapters put each technique behind it; the parameters an animator
 * moves (a warp's displacement, a grid's points, a polyline's points) are read when `apply`
 * runs, so moving them needs no new deformer.
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints, requireOut } from '../mesh';
import type { Vec3Like } from '../validate';
import { deformByGridInto, requireGridAndPoints, type Grid2D } from './grid2D';
import { bindInto, placeInto, polylineFrame } from './polyline';
import type { Warp } from './warp';

export interface Deformer {
  /** The deformed positions in out (same length as positions; may be positions). */
  apply(positions: Float64Array, out: Float64Array): Float64Array;
}

/** A warp (createWarp) by `displacement`, added to the positions it is given. */
export function warpDeformer(warp: Warp, displacement: Vec3Like): Deformer {
  return { apply: (positions, out) => warp.applyTo(positions, displacement, out) };
}

/**
 * The 2D grid deformation on x and y of 3D positions, z kept: each vertex bilinear in its
 * rest cell of `grid`, mapped into `gridPoints` (the moved grid, 2 numbers a point).
 */
export function grid2DDeformer(grid: Grid2D, gridPoints: Float64Array): Deformer {
  requireGridAndPoints(grid, gridPoints);
  return {
    apply(positions, out) {
      requireGridAndPoints(grid, gridPoints);
      requireFlatPoints(positions, 3, 'positions');
      requireOut(out, positions.length);
      return deformByGridInto(grid, gridPoints, positions, 3, out);
    },
  };
}

/**
 * Polyline bending on x and y of 3D positions, z kept: each vertex bound to `rest` (2
 * numbers a point) and re-placed on `moved` (as many points). The binding is made from the
 * positions each apply is given (so the deformer is a function of its input, as a stack
 * needs), into arrays kept between calls.
 */
export function polylineDeformer(rest: Float64Array, moved: Float64Array): Deformer {
  const restFrame = polylineFrame(rest, 'rest');
  polylineFrame(moved, 'moved');
  if (moved.length !== rest.length) {
    throw new InvalidInputError('moved', `must have as many points as rest (${rest.length / 2}), got ${moved.length / 2}`);
  }
  let segment = new Int32Array(0), distance = new Float64Array(0), ratio = new Float64Array(0);
  return {
    apply(positions, out) {
      const count = requireFlatPoints(positions, 3, 'positions');
      requireOut(out, positions.length);
      if (moved.length !== rest.length) {
        throw new InvalidInputError('moved', `must have as many points as rest (${rest.length / 2}), got ${moved.length / 2}`);
      }
      const movedFrame = polylineFrame(moved, 'moved');
      if (segment.length !== count) {
        segment = new Int32Array(count); distance = new Float64Array(count); ratio = new Float64Array(count);
      }
      bindInto(restFrame, positions, 3, segment, distance, ratio, 'positions');
      placeInto(movedFrame, segment, distance, ratio, 3, positions, out);
      return out;
    },
  };
}

/**
 * The deformers one after another: the first from `positions` into out, each next one on
 * out as the one before left it. No deformers: out is a copy of positions.
 */
export function applyStack(deformers: ReadonlyArray<Deformer>, positions: Float64Array, out: Float64Array): Float64Array {
  if (!Array.isArray(deformers)) throw new InvalidInputError('deformers', 'must be an array of deformers');
  requireFlatPoints(positions, 3, 'positions');
  requireOut(out, positions.length);
  if (deformers.length === 0) {
    if (out !== positions) out.set(positions);
    return out;
  }
  deformers.forEach((d, i) => {
    if (!d || typeof d.apply !== 'function') throw new InvalidInputError(`deformers[${i}]`, 'must have an apply(positions, out) method');
  });
  deformers[0]!.apply(positions, out);
  for (let i = 1; i < deformers.length; i++) deformers[i]!.apply(out, out);
  return out;
}
