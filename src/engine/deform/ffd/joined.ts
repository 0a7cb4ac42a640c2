/**
 * Joined lattices (the chapter: "multiple Bezier solids can be joined. The continuity is
 * controlled by co-planarity of control points"): two lattices whose rest boxes share a
 * face, kept continuous across it while the animator edits either one.
 *
 * The rule, for each point f of the shared face, a_in its neighbour one layer into a, and
 * b_in its neighbour one layer into b:
 *   C0: the face's points are the same points: P_f(b) = P_f(a).
 *   C1: also P_b_in - P_f = c (P_f - P_a_in), c = |rest step into b| / |rest step into a|:
 *       the three points collinear with the face point between them and spaced as at rest
 *       (c = 1: equally spaced, the face point the midpoint).
 * Why C1: at the face, both volumes give the same face patch (the same points, and Bernstein
 * is symmetric under the flips and swaps a face correspondence can make), so every
 * derivative along the face agrees; across it, a's derivative along its rest step w_a is
 * sum B_j B_k (P_f - P_a_in) and b's along w_b = c w_a is sum B_j B_k (P_b_in - P_f), so they
 * agree along w_a, and the whole Jacobian is continuous. C1 needs b's rest step across the
 * face to be parallel to a's (refused otherwise).
 *
 * enforce(edited) makes the other lattice follow: enforce('a') copies a's face points into b
 * and (C1) sets b's inner layer to P_f + c (P_f - P_a_in); enforce('b') copies b's face into
 * a and sets a's inner layer to P_f - (P_b_in - P_f) / c. Only the other lattice's face and
 * (C1) next layer move; joinLattices enforces from a once, so the two start joined.
 */
import { InvalidInputError } from '../../errors';
import { requireFlatPoints, requireOut } from '../../mesh';
import type { Deformer } from '../deformer';
import { displacementAt, prepareLattice, type PreparedLattice } from './ffd';
import { requireLattice, type Lattice } from './lattice';

/** A face of a lattice: s0 is i = 0, s1 is i = l; t0 / t1 are j = 0 / m; u0 / u1 are k = 0 / n. */
export const LATTICE_FACES = ['s0', 's1', 't0', 't1', 'u0', 'u1'] as const;
export type LatticeFace = (typeof LATTICE_FACES)[number];
export type JoinContinuity = 'C0' | 'C1';

export interface JoinOptions {
  faceA: LatticeFace;
  faceB: LatticeFace;
  continuity: JoinContinuity;
}

export interface LatticeJoin extends Deformer {
  readonly a: Lattice;
  readonly b: Lattice;
  readonly faceA: LatticeFace;
  readonly faceB: LatticeFace;
  readonly continuity: JoinContinuity;
  /** |b's rest step across the face| / |a's|. */
  readonly ratio: number;
  /** Point indices: pairs[2q] in a's face, pairs[2q + 1] the same point of b's face. */
  readonly pairs: Uint32Array;
  /** Moves the other lattice's dependent points (see the file's comment) after `edited` was edited. */
  enforce(edited: 'a' | 'b'): void;
  /** Each point deformed by the first lattice that holds it (a, then b; on the face both agree); the others stay. */
  apply(positions: Float64Array, out: Float64Array): Float64Array;
}

/** The indices of a face's points and of their neighbours one layer in. */
function faceLayers(lattice: Lattice, face: LatticeFace): { face: number[]; inner: number[] } {
  const [l, m, n] = lattice.divisions;
  const axis = 'stu'.indexOf(face[0]!), far = face[1] === '1';
  const size = [l, m, n][axis]!;
  const layer = far ? size : 0, next = far ? size - 1 : 1;
  const index = (i: number, j: number, k: number) => (i * (m + 1) + j) * (n + 1) + k;
  const out = { face: [] as number[], inner: [] as number[] };
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        const c = [i, j, k];
        if (c[axis] !== layer) continue;
        out.face.push(index(i, j, k));
        c[axis] = next;
        out.inner.push(index(c[0]!, c[1]!, c[2]!));
      }
    }
  }
  return out;
}

function extent(points: Float64Array): number {
  let m = 1;
  for (let q = 0; q < points.length; q++) m = Math.max(m, Math.abs(points[q]!));
  return m;
}

/**
 * Joins `a` and `b` along faceA of a and faceB of b, whose rest points must coincide one to
 * one (to 1e-9 of the lattices' extent; refused naming `faceB` otherwise). For C1, b's rest
 * step across its face must be a positive multiple of a's (refused naming `faceB`).
 */
export function joinLattices(a: Lattice, b: Lattice, options: JoinOptions): LatticeJoin {
  requireLattice(a, 'a');
  requireLattice(b, 'b');
  if (a === b) throw new InvalidInputError('b', 'must be another lattice than a');
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { faceA, faceB, continuity }');
  const { faceA, faceB, continuity } = options;
  if (!LATTICE_FACES.includes(faceA as LatticeFace)) throw new InvalidInputError('faceA', `must be one of ${LATTICE_FACES.join(', ')}, got ${String(faceA)}`);
  if (!LATTICE_FACES.includes(faceB as LatticeFace)) throw new InvalidInputError('faceB', `must be one of ${LATTICE_FACES.join(', ')}, got ${String(faceB)}`);
  if (continuity !== 'C0' && continuity !== 'C1') throw new InvalidInputError('continuity', `must be 'C0' or 'C1', got ${String(continuity)}`);
  const A = faceLayers(a, faceA), B = faceLayers(b, faceB);
  const ra = a.restPoints, rb = b.restPoints;
  const tolerance = 1e-9 * Math.max(extent(ra), extent(rb));
  if (A.face.length !== B.face.length) {
    throw new InvalidInputError('faceB', `must have as many points as faceA (${A.face.length}), got ${B.face.length}`);
  }
  // pair each of a's face points with the one of b's face at the same rest place
  const pairs = new Uint32Array(2 * A.face.length), innerA = new Uint32Array(A.face.length), innerB = new Uint32Array(A.face.length);
  const taken = new Uint8Array(B.face.length);
  A.face.forEach((fa, q) => {
    let found = -1;
    for (let p = 0; p < B.face.length && found < 0; p++) {
      const fb = B.face[p]!;
      if (!taken[p] && Math.abs(ra[3 * fa]! - rb[3 * fb]!) <= tolerance && Math.abs(ra[3 * fa + 1]! - rb[3 * fb + 1]!) <= tolerance
        && Math.abs(ra[3 * fa + 2]! - rb[3 * fb + 2]!) <= tolerance) found = p;
    }
    if (found < 0) {
      throw new InvalidInputError('faceB', `must lie on faceA at rest: a's face point ${fa} has no point of b's face at its place`);
    }
    taken[found] = 1;
    pairs[2 * q] = fa; pairs[2 * q + 1] = B.face[found]!;
    innerA[q] = A.inner[q]!; innerB[q] = B.inner[found]!;
  });
  // the rest steps across the face: into a (face - a_in) and into b (b_in - face)
  const wa = [0, 1, 2].map((d) => ra[3 * pairs[0]! + d]! - ra[3 * innerA[0]! + d]!);
  const wb = [0, 1, 2].map((d) => rb[3 * innerB[0]! + d]! - rb[3 * pairs[1]! + d]!);
  const la = Math.hypot(wa[0]!, wa[1]!, wa[2]!), lb = Math.hypot(wb[0]!, wb[1]!, wb[2]!);
  const ratio = lb / la;
  if (continuity === 'C1') {
    const off = Math.max(...[0, 1, 2].map((d) => Math.abs(wb[d]! - ratio * wa[d]!)));
    if (!(off <= 1e-9 * lb)) {
      throw new InvalidInputError('faceB', 'for C1, b\'s rest step across the face must point the same way as a\'s (b\'s axis across the face parallel to a\'s)');
    }
  }
  const enforce = (edited: 'a' | 'b'): void => {
    if (edited !== 'a' && edited !== 'b') throw new InvalidInputError('edited', `must be 'a' or 'b', got ${String(edited)}`);
    const ca = a.controlPoints, cb = b.controlPoints;
    requireFlatPoints(edited === 'a' ? ca : cb, 3, `${edited}.controlPoints`);
    for (let q = 0; q < innerA.length; q++) {
      const fa = 3 * pairs[2 * q]!, fb = 3 * pairs[2 * q + 1]!, na = 3 * innerA[q]!, nb = 3 * innerB[q]!;
      for (let d = 0; d < 3; d++) {
        if (edited === 'a') {
          const f = ca[fa + d]!;
          cb[fb + d] = f;
          if (continuity === 'C1') cb[nb + d] = f + ratio * (f - ca[na + d]!);
        } else {
          const f = cb[fb + d]!;
          ca[fa + d] = f;
          if (continuity === 'C1') ca[na + d] = f - (cb[nb + d]! - f) / ratio;
        }
      }
    }
  };
  enforce('a');
  let pa: PreparedLattice | undefined, pb: PreparedLattice | undefined;
  const acc = new Float64Array(3);
  return {
    a, b, faceA, faceB, continuity, ratio, pairs, enforce,
    apply(positions, out) {
      requireFlatPoints(positions, 3, 'positions');
      requireOut(out, positions.length);
      requireLattice(a, 'a');
      requireLattice(b, 'b');
      pa = prepareLattice(a, pa); pb = prepareLattice(b, pb);
      for (let o = 0; o < positions.length; o += 3) {
        const x = positions[o]!, y = positions[o + 1]!, z = positions[o + 2]!;
        if (displacementAt(pa, x, y, z, acc) || displacementAt(pb, x, y, z, acc)) {
          out[o] = x + acc[0]!; out[o + 1] = y + acc[1]!; out[o + 2] = z + acc[2]!;
        } else {
          out[o] = x; out[o + 1] = y; out[o + 2] = z;
        }
      }
      return out;
    },
  };
}
