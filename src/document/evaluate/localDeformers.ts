import {
  createCylindricalFfd, createCylindricalLattice, createFfd, createHinge, createGrid2D, createLattice, createWarp, grid2DDeformer, InvalidInputError, polylineDeformer,
  type CylindricalLattice, type Deformer, type Lattice, type TriangleMesh, type Warp,
} from '../../engine/index';
import { planeAxes, type DeformerDoc, type DeformPlane } from '../schema/index';
import { memoize } from './memo';

/*
 * The stack's local deformers (warp, grid, polyline, lattices, hinge) as the engine's, with
 * what is bound once per mesh (registrations, a warp's weights) memoized on its inputs.
 */

/** A warp's distances and weights, once per (mesh, seeds, n, k): dragging its displacement costs only p + S(i) d. */
export const warpOf = memoize((mesh: TriangleMesh, seeds: readonly number[], edges: number, power: number): Warp => createWarp(mesh, seeds, { edges, power }));

/** Barr's coordinates from the mesh's (or, inverse, back); in place allowed. */
export function permute(source: Float64Array, [a, b, c]: readonly [number, number, number], out: Float64Array, inverse: boolean): Float64Array {
  for (let i = 0; i < source.length; i += 3) {
    if (inverse) {
      const x = source[i]!, y = source[i + 1]!, z = source[i + 2]!;
      out[i + a] = x; out[i + b] = y; out[i + c] = z;
    } else {
      const x = source[i + a]!, y = source[i + b]!, z = source[i + c]!;
      out[i] = x; out[i + 1] = y; out[i + 2] = z;
    }
  }
  return out;
}

interface BoundLattice {
  readonly lattice: Lattice;
  readonly ffd: { apply(out: Float64Array): Float64Array };
  /** How many of the points bound lie outside the lattice (they keep their place). */
  readonly outside: number;
}

export function bindLattice(origin: readonly number[], axes: readonly (readonly number[])[], divisions: readonly [number, number, number], positions: Float64Array): BoundLattice {
  const lattice = createLattice({ origin, axes: [axes[0]!, axes[1]!, axes[2]!], divisions: [...divisions] });
  const ffd = createFfd(lattice, positions);
  return { lattice, ffd, outside: ffd.outside.length };
}

/** A lattice bound to the rest mesh, once per (mesh, origin, axes, divisions): dragging its points re-registers nothing. */
export const latticeOnRest = memoize((base: TriangleMesh, origin: readonly number[], axes: readonly (readonly number[])[], divisions: readonly [number, number, number]): BoundLattice =>
  bindLattice(origin, axes, divisions, base.positions));

interface BoundCylinder {
  readonly lattice: CylindricalLattice;
  readonly ffd: { apply(out: Float64Array): Float64Array };
}

function bindCylinder(origin: readonly number[], axis: readonly number[], reference: readonly number[], radius: number, divisions: readonly [number, number, number], positions: Float64Array): BoundCylinder {
  const lattice = createCylindricalLattice({ origin, axis, reference, radius, divisions: [...divisions] });
  return { lattice, ffd: createCylindricalFfd(lattice, positions) };
}

/** A cylindrical lattice bound to the rest mesh, once per (mesh, its frame and divisions). */
const cylinderOnRest = memoize((base: TriangleMesh, origin: readonly number[], axis: readonly number[], reference: readonly number[], radius: number, divisions: readonly [number, number, number]): BoundCylinder =>
  bindCylinder(origin, axis, reference, radius, divisions, base.positions));

/** The hinge's three lattices, once per shape (the angle is set each time it is applied). */
const hingeOf = memoize((radius: number, upperLength: number, lowerLength: number, jointLength: number, muscleUpper: number, muscleLower: number) =>
  createHinge({ radius, upperLength, lowerLength, jointLength, muscle: { upper: muscleUpper, lower: muscleLower } }));

/** The deformer as the engine's Deformer over 3D positions (2D ones on their plane, the third axis kept). */
export function engineDeformer(d: DeformerDoc, base: TriangleMesh): Deformer {
  switch (d.kind) {
    case 'warp': {
      const count = base.positions.length / 3;
      const bad = d.seeds.find((s) => s >= count);
      if (bad !== undefined) throw new InvalidInputError('seeds', `names vertex ${bad}, but the mesh has ${count}`);
      const warp = warpOf(base, d.seeds, d.edges, d.power);
      return { apply: (positions, out) => warp.applyTo(positions, d.displacement, out) };
    }
    case 'grid': {
      const grid = createGrid2D({ origin: [...d.origin], size: [...d.size], divisions: [...d.divisions] });
      return onPlane(d.plane, grid2DDeformer(grid, Float64Array.from(d.points)));
    }
    case 'polyline':
      return onPlane(d.plane, polylineDeformer(Float64Array.from(d.rest), Float64Array.from(d.points)));
    case 'lattice': {
      // registered against what reaches it: the rest mesh when it comes first (registration
      // kept across edits of its points), whatever the deformers before it made otherwise
      return {
        apply(positions, out) {
          const bound = positions === base.positions ? latticeOnRest(base, d.origin, d.axes, d.divisions) : bindLattice(d.origin, d.axes, d.divisions, positions);
          bound.lattice.controlPoints.set(d.points);
          return bound.ffd.apply(out);
        },
      };
    }
    case 'cylinder': {
      return {
        apply(positions, out) {
          const bound = positions === base.positions ? cylinderOnRest(base, d.origin, d.axis, d.reference, d.radius, d.divisions) : bindCylinder(d.origin, d.axis, d.reference, d.radius, d.divisions, positions);
          bound.lattice.controlPoints.set(d.points);
          return bound.ffd.apply(out);
        },
      };
    }
    case 'hinge': {
      const hinge = hingeOf(d.radius, d.upperLength, d.lowerLength, d.jointLength, d.muscleUpper, d.muscleLower);
      hinge.setAngle((d.angleDeg * Math.PI) / 180);
      // the hinge's own frame: the limb along +z, the joint at the origin, bending +z towards -y;
      // the mesh's y is its z (less the centre), the mesh's z its y and -x its x: a rotation
      // (right-handed), so the lower link swings towards the mesh's -z
      let scratch = new Float64Array(0);
      return {
        apply(positions, out) {
          if (scratch.length !== positions.length) scratch = new Float64Array(positions.length);
          for (let i = 0; i < positions.length; i += 3) {
            const x = positions[i]!, y = positions[i + 1]!, z = positions[i + 2]!;
            scratch[i] = -x; scratch[i + 1] = z; scratch[i + 2] = y - d.center;
          }
          hinge.apply(scratch, scratch);
          for (let i = 0; i < positions.length; i += 3) {
            const x = scratch[i]!, y = scratch[i + 1]!, z = scratch[i + 2]!;
            out[i] = -x; out[i + 1] = z + d.center; out[i + 2] = y;
          }
          return out;
        },
      };
    }
    default:
      throw new Error(`not a local deformer: ${d.kind}`);
  }
}

/** A 2D deformer (acting on x, y) acting on the plane's two axes instead. */
function onPlane(plane: DeformPlane, inner: Deformer): Deformer {
  const [u, v] = planeAxes(plane);
  if (u === 0 && v === 1) return inner;
  const w = 3 - u - v;
  const p: [number, number, number] = [u, v, w];
  let scratch = new Float64Array(0);
  return {
    apply(positions, out) {
      if (scratch.length !== positions.length) scratch = new Float64Array(positions.length);
      permute(positions, p, scratch, false);
      inner.apply(scratch, scratch);
      return permute(scratch, p, out, true);
    },
  };
}

