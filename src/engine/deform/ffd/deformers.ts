/**
 * The free-form deformations behind the one Deformer interface (deform/deformer.ts), so a
 * lattice sits in a stack like any other deformer (the chapter's sequential composition:
 * applyStack runs them in order, each on what the one before left). Each apply registers
 * the positions it is given (a deformer in a stack must be a function of its input) and
 * reads the lattice's control points as they are then, in one pass with no stored weights
 * and no allocation beyond the control points' displacements. To deform the same vertices
 * frame after frame, createFfd / createCylindricalFfd register once instead.
 */
import { requireFlatPoints, requireOut } from '../../mesh';
import type { Deformer } from '../deformer';
import { deformCylindricalInto, requireCylindricalLattice, type CylindricalLattice } from './cylindrical';
import { deformInto, prepareLattice, type PreparedLattice } from './ffd';
import { requireLattice, type Lattice } from './lattice';

/** The FFD of `lattice` as a Deformer: out = positions deformed by the control points as they are now. */
export function ffdDeformer(lattice: Lattice): Deformer {
  requireLattice(lattice);
  let prepared: PreparedLattice | undefined;
  return {
    apply(positions, out) {
      requireFlatPoints(positions, 3, 'positions');
      requireOut(out, positions.length);
      requireLattice(lattice);
      prepared = prepareLattice(lattice, prepared);
      return deformInto(prepared, positions, out);
    },
  };
}

/** The cylindrical FFD of `lattice` as a Deformer. */
export function cylindricalFfdDeformer(lattice: CylindricalLattice): Deformer {
  requireCylindricalLattice(lattice);
  return {
    apply(positions, out) {
      requireFlatPoints(positions, 3, 'positions');
      requireOut(out, positions.length);
      requireCylindricalLattice(lattice);
      return deformCylindricalInto(lattice, positions, out);
    },
  };
}
