import { createFfd, createLattice, joinLattices, type Deformer, type Ffd, type Lattice, type TriangleMesh } from '../../engine/index';
import type { DeformerDoc } from '../schema/index';
import { memoize } from './memo';

export type LatticeDoc = Extract<DeformerDoc, { kind: 'lattice' }>;
/** A lattice joined to the one before it in the stack (its `join` set). */
export type JoinedLatticeDoc = LatticeDoc & { join: NonNullable<LatticeDoc['join']> };

export function isJoined(d: DeformerDoc | undefined): d is JoinedLatticeDoc {
  return d?.kind === 'lattice' && d.join !== null;
}

type Frame = Pick<LatticeDoc, 'origin' | 'axes' | 'divisions'>;

/** An engine lattice at rest with a document lattice's frame. */
function latticeOfFrame(d: Frame): Lattice {
  return createLattice({ origin: d.origin, axes: [d.axes[0], d.axes[1], d.axes[2]], divisions: [...d.divisions] });
}

/** An engine lattice with a document lattice's frame and points. */
export function engineLattice(d: LatticeDoc): Lattice {
  const lattice = latticeOfFrame(d);
  lattice.controlPoints.set(d.points);
  return lattice;
}

/**
 * The points of two joined lattices after one of them was edited: the engine's joinLattices
 * rule (the shared face's points the same, and for C1 the layers either side collinear with
 * it), the other lattice's face and next layer following the `edited` one. Refused by the
 * engine (InvalidInputError naming faceB) where the faces do not lie on each other at rest.
 */
export function enforceJoin(a: LatticeDoc, b: JoinedLatticeDoc, edited: 'a' | 'b'): { a: Float64Array; b: Float64Array } {
  const la = engineLattice(a), lb = engineLattice(b);
  // joinLattices makes b follow a as it joins them; b's own edit is put back before it leads
  const join = joinLattices(la, lb, { faceA: b.join.partnerFace, faceB: b.join.face, continuity: b.join.continuity });
  if (edited === 'b') {
    lb.controlPoints.set(b.points);
    join.enforce('b');
  }
  return { a: la.controlPoints, b: lb.controlPoints };
}

interface BoundPair {
  readonly a: Lattice;
  readonly b: Lattice;
  readonly ffdA: Ffd;
  /** The vertices outside a, and b bound to just those (null when a holds them all). */
  readonly outsideA: Uint32Array;
  readonly ffdB: Ffd | null;
  readonly outB: Float64Array;
}

function bindPair(a: Frame, b: Frame, positions: Float64Array): BoundPair {
  const la = latticeOfFrame(a), lb = latticeOfFrame(b);
  const ffdA = createFfd(la, positions);
  const outsideA = ffdA.outside;
  const gathered = new Float64Array(3 * outsideA.length);
  for (let q = 0; q < outsideA.length; q++) gathered.set(positions.subarray(3 * outsideA[q]!, 3 * outsideA[q]! + 3), 3 * q);
  return { a: la, b: lb, ffdA, outsideA, ffdB: outsideA.length > 0 ? createFfd(lb, gathered) : null, outB: new Float64Array(gathered.length) };
}

/** The pair bound to the rest mesh, once per (mesh, both frames): dragging points of either re-registers nothing. */
const pairOnRest = memoize((base: TriangleMesh, aOrigin: LatticeDoc['origin'], aAxes: LatticeDoc['axes'], aDivisions: LatticeDoc['divisions'],
  bOrigin: LatticeDoc['origin'], bAxes: LatticeDoc['axes'], bDivisions: LatticeDoc['divisions']): BoundPair =>
  bindPair({ origin: aOrigin, axes: aAxes, divisions: aDivisions }, { origin: bOrigin, axes: bAxes, divisions: bDivisions }, base.positions));

/**
 * Two joined lattices as one step of the stack, applied side by side rather than one after
 * the other (the chapter's joined solids make one volume): each vertex moved by the lattice
 * that holds it, a first (on the shared face both give the same place), the others kept.
 * `b`'s points are taken as they are: deformerAt has already made them follow `a`.
 */
export function joinedDeformer(a: LatticeDoc, b: JoinedLatticeDoc, base: TriangleMesh): Deformer {
  // refused here, before any vertex moves, where the faces do not meet
  enforceJoin(a, b, 'a');
  return {
    apply(positions, out) {
      const bound = positions === base.positions
        ? pairOnRest(base, a.origin, a.axes, a.divisions, b.origin, b.axes, b.divisions)
        : bindPair(a, b, positions);
      bound.a.controlPoints.set(a.points);
      bound.ffdA.apply(out);
      if (bound.ffdB) {
        bound.b.controlPoints.set(b.points);
        bound.ffdB.apply(bound.outB);
        const { outsideA, outB } = bound;
        for (let q = 0; q < outsideA.length; q++) {
          const o = 3 * outsideA[q]!;
          out[o] = outB[3 * q]!; out[o + 1] = outB[3 * q + 1]!; out[o + 2] = outB[3 * q + 2]!;
        }
      }
      return out;
    },
  };
}
