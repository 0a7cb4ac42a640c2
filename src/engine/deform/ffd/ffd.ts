/**
 * The free-form deformation itself: the chapter's trivariate Bezier (Bernstein) sum over the
 * control points,
 *   P(s, t, u) = sum_i B_i^l(s) sum_j B_j^m(t) sum_k B_k^n(u) P_ijk,
 * computed in its displacement form
 *   P(s, t, u) = p + sum_i B_i^l(s) sum_j B_j^m(t) sum_k B_k^n(u) (P_ijk - P_ijk rest),
 * with p the point itself (P0 + s S + t T + u U). The two are the same map: the Bernstein
 * weights sum to 1 and reproduce linear functions (sum_i B_i^l(s) i / l = s), so the sum over
 * the rest points is p. But the second gives p back exactly, not to rounding, while no
 * control point has moved (every difference is 0), and moves a point by nothing but the
 * control points' moves: an affine move of all of them moves it affinely, one control point
 * moved by d moves it by B_i(s) B_j(t) B_k(u) d. Points with s, t or u outside [0, 1] keep
 * their rest position.
 */
import { InvalidInputError } from '../../errors';
import { requireFlatPoints, requireOut } from '../../mesh';
import { requireVec3, clamp01, isInside, registerInto, registrationRows, requireLattice, type Lattice } from './lattice';
import { bernsteinDerivativeInto, bernsteinInto } from './bernstein';

/** controlPoints - restPoints into `into` (made when missing or of another length). */
export function displacements(lattice: Lattice, into?: Float64Array): Float64Array {
  const c = lattice.controlPoints, r = lattice.restPoints;
  const d = into && into.length === r.length ? into : new Float64Array(r.length);
  for (let k = 0; k < r.length; k++) d[k] = c[k]! - r[k]!;
  return d;
}

/**
 * The tensor contraction for one point: sum_i ws[i] sum_j wt[j] sum_k wu[k] D_ijk, the
 * weights at w[base ..] (l + 1 of s, then m + 1 of t, then n + 1 of u), into acc[0..2].
 * Sums over k, then j, then i, reading D in its storage order.
 */
function contract(D: Float64Array, l: number, m: number, n: number, w: Float64Array, base: number, acc: Float64Array): void {
  const bt = base + l + 1, bu = bt + m + 1;
  let x = 0, y = 0, z = 0, p = 0;
  for (let i = 0; i <= l; i++) {
    let xi = 0, yi = 0, zi = 0;
    for (let j = 0; j <= m; j++) {
      let xj = 0, yj = 0, zj = 0;
      for (let k = 0; k <= n; k++, p += 3) {
        const wk = w[bu + k]!;
        xj += wk * D[p]!; yj += wk * D[p + 1]!; zj += wk * D[p + 2]!;
      }
      const wj = w[bt + j]!;
      xi += wj * xj; yi += wj * yj; zi += wj * zj;
    }
    const wi = w[base + i]!;
    x += wi * xi; y += wi * yi; z += wi * zi;
  }
  acc[0] = x; acc[1] = y; acc[2] = z;
}

/**
 * The same for l = m = n = 3 (the cubic lattice of 4 x 4 x 4 points), written out: the u
 * weights held in locals, the loops over k and j unrolled. What the bench times.
 */
function contract333(D: Float64Array, w: Float64Array, base: number, acc: Float64Array): void {
  const u0 = w[base + 8]!, u1 = w[base + 9]!, u2 = w[base + 10]!, u3 = w[base + 11]!;
  const t0 = w[base + 4]!, t1 = w[base + 5]!, t2 = w[base + 6]!, t3 = w[base + 7]!;
  let x = 0, y = 0, z = 0;
  for (let i = 0, p = 0; i < 4; i++, p += 48) {
    // row (i, j) of 4 points at p + 12 j
    let q = p;
    const x0 = u0 * D[q]! + u1 * D[q + 3]! + u2 * D[q + 6]! + u3 * D[q + 9]!;
    const y0 = u0 * D[q + 1]! + u1 * D[q + 4]! + u2 * D[q + 7]! + u3 * D[q + 10]!;
    const z0 = u0 * D[q + 2]! + u1 * D[q + 5]! + u2 * D[q + 8]! + u3 * D[q + 11]!;
    q += 12;
    const x1 = u0 * D[q]! + u1 * D[q + 3]! + u2 * D[q + 6]! + u3 * D[q + 9]!;
    const y1 = u0 * D[q + 1]! + u1 * D[q + 4]! + u2 * D[q + 7]! + u3 * D[q + 10]!;
    const z1 = u0 * D[q + 2]! + u1 * D[q + 5]! + u2 * D[q + 8]! + u3 * D[q + 11]!;
    q += 12;
    const x2 = u0 * D[q]! + u1 * D[q + 3]! + u2 * D[q + 6]! + u3 * D[q + 9]!;
    const y2 = u0 * D[q + 1]! + u1 * D[q + 4]! + u2 * D[q + 7]! + u3 * D[q + 10]!;
    const z2 = u0 * D[q + 2]! + u1 * D[q + 5]! + u2 * D[q + 8]! + u3 * D[q + 11]!;
    q += 12;
    const x3 = u0 * D[q]! + u1 * D[q + 3]! + u2 * D[q + 6]! + u3 * D[q + 9]!;
    const y3 = u0 * D[q + 1]! + u1 * D[q + 4]! + u2 * D[q + 7]! + u3 * D[q + 10]!;
    const z3 = u0 * D[q + 2]! + u1 * D[q + 5]! + u2 * D[q + 8]! + u3 * D[q + 11]!;
    const wi = w[base + i]!;
    x += wi * (t0 * x0 + t1 * x1 + t2 * x2 + t3 * x3);
    y += wi * (t0 * y0 + t1 * y1 + t2 * y2 + t3 * y3);
    z += wi * (t0 * z0 + t1 * z1 + t2 * z2 + t3 * z3);
  }
  acc[0] = x; acc[1] = y; acc[2] = z;
}

const ACC = new Float64Array(3);
const MAX_WEIGHTS = 3 * 17;
const SCRATCH = new Float64Array(MAX_WEIGHTS);

/**
 * The move of one point (x, y, z) by `lattice` (registration rows `rows`, displacements D)
 * into acc: sum B_i sum B_j sum B_k D_ijk. Returns false (acc untouched) when the point
 * lies outside the lattice. Unchecked; what every one-pass deformer here is made of.
 */
export function displacementAt(lattice: Lattice, rows: Float64Array, D: Float64Array, x: number, y: number, z: number, acc: Float64Array): boolean {
  const [l, m, n] = lattice.divisions;
  const dx = x - lattice.origin[0]!, dy = y - lattice.origin[1]!, dz = z - lattice.origin[2]!;
  const r = rows;
  const s = r[0]! * dx + r[1]! * dy + r[2]! * dz, t = r[3]! * dx + r[4]! * dy + r[5]! * dz, u = r[6]! * dx + r[7]! * dy + r[8]! * dz;
  if (!isInside(s, t, u)) return false;
  const w = SCRATCH;
  bernsteinInto(l, clamp01(s), w, 0);
  bernsteinInto(m, clamp01(t), w, l + 1);
  bernsteinInto(n, clamp01(u), w, l + m + 2);
  if (l === 3 && m === 3 && n === 3) contract333(D, w, 0, acc); else contract(D, l, m, n, w, 0, acc);
  return true;
}

/**
 * Registers, weighs and deforms in one pass (no stored weights): out = the deformed
 * positions by `lattice` with displacements D (controlPoints - restPoints). Reads each point
 * before writing it, so out may be positions. Unchecked.
 */
export function deformInto(lattice: Lattice, D: Float64Array, positions: Float64Array, out: Float64Array): Float64Array {
  const rows = registrationRows(lattice), acc = ACC;
  for (let o = 0; o < positions.length; o += 3) {
    const x = positions[o]!, y = positions[o + 1]!, z = positions[o + 2]!;
    if (displacementAt(lattice, rows, D, x, y, z, acc)) {
      out[o] = x + acc[0]!; out[o + 1] = y + acc[1]!; out[o + 2] = z + acc[2]!;
    } else {
      out[o] = x; out[o + 1] = y; out[o + 2] = z;
    }
  }
  return out;
}

/**
 * Deformed positions of registered points `stu` (s, t, u, 3 a point, as registerPoints
 * gives): the trivariate Bernstein sum of degrees l, m, n over the lattice's controlPoints
 * as they are now, in the displacement form above with p = P0 + s S + t T + u U; a point
 * with s, t or u outside [0, 1] keeps that rest position. out may be stu.
 */
export function deformPoints(lattice: Lattice, stu: Float64Array, out: Float64Array): Float64Array {
  requireLattice(lattice);
  requireFlatPoints(stu, 3, 'stu');
  requireOut(out, stu.length);
  const [l, m, n] = lattice.divisions;
  const D = displacements(lattice);
  const [S, T, U] = lattice.axes, P0 = lattice.origin;
  const w = SCRATCH, acc = ACC;
  for (let o = 0; o < stu.length; o += 3) {
    const s = stu[o]!, t = stu[o + 1]!, u = stu[o + 2]!;
    const x = P0[0]! + s * S[0]! + t * T[0]! + u * U[0]!;
    const y = P0[1]! + s * S[1]! + t * T[1]! + u * U[1]!;
    const z = P0[2]! + s * S[2]! + t * T[2]! + u * U[2]!;
    if (isInside(s, t, u)) {
      bernsteinInto(l, clamp01(s), w, 0);
      bernsteinInto(m, clamp01(t), w, l + 1);
      bernsteinInto(n, clamp01(u), w, l + m + 2);
      contract(D, l, m, n, w, 0, acc);
      out[o] = x + acc[0]!; out[o + 1] = y + acc[1]!; out[o + 2] = z + acc[2]!;
    } else {
      out[o] = x; out[o + 1] = y; out[o + 2] = z;
    }
  }
  return out;
}

export interface Ffd {
  /** The positions deformed by the lattice's controlPoints as they are now, into out (as many numbers as the positions). */
  apply(out: Float64Array): Float64Array;
  /** The vertices (indices) that lie outside the lattice and so keep their place: empty when the lattice holds the whole mesh. */
  readonly outside: Uint32Array;
}

/**
 * A free-form deformation bound to `positions` (copied): registered once, and the per-axis
 * Bernstein weights of every vertex inside stored flat (l + m + n + 3 numbers a vertex), as
 * they do not change when control points move. Each apply() then does only the tensor
 * contraction over the control points as they are now: out = p + sum B_i sum B_j sum B_k
 * (P_ijk - P_ijk rest), summing over k, then j, then i; the vertices outside are copied from
 * their rest place. apply() refuses non-finite control points (`lattice.controlPoints`).
 * `outside` lists the vertices the lattice does not hold (a lattice moved or resized before
 * binding that no longer contains the mesh says so there).
 */
export function createFfd(lattice: Lattice, positions: Float64Array): Ffd {
  requireLattice(lattice, 'lattice', false);
  const count = requireFlatPoints(positions, 3, 'positions');
  const rest = positions.slice();
  const [l, m, n] = lattice.divisions;
  const W = l + m + n + 3;
  const stu = registerInto(lattice, rest, new Float64Array(rest.length));
  let insideCount = 0;
  for (let v = 0; v < count; v++) if (isInside(stu[3 * v]!, stu[3 * v + 1]!, stu[3 * v + 2]!)) insideCount++;
  const inside = new Uint32Array(insideCount), outside = new Uint32Array(count - insideCount);
  const weights = new Float64Array(insideCount * W);
  for (let v = 0, a = 0, b = 0; v < count; v++) {
    const s = stu[3 * v]!, t = stu[3 * v + 1]!, u = stu[3 * v + 2]!;
    if (isInside(s, t, u)) {
      bernsteinInto(l, clamp01(s), weights, a * W);
      bernsteinInto(m, clamp01(t), weights, a * W + l + 1);
      bernsteinInto(n, clamp01(u), weights, a * W + l + m + 2);
      inside[a++] = v;
    } else {
      outside[b++] = v;
    }
  }
  const D = new Float64Array(lattice.restPoints.length);
  const cubic = l === 3 && m === 3 && n === 3;
  return {
    outside,
    apply(out) {
      requireOut(out, rest.length);
      requireLattice(lattice);
      displacements(lattice, D);
      const acc = ACC;
      for (let q = 0; q < insideCount; q++) {
        const o = 3 * inside[q]!;
        if (cubic) contract333(D, weights, q * 12, acc); else contract(D, l, m, n, weights, q * W, acc);
        out[o] = rest[o]! + acc[0]!; out[o + 1] = rest[o + 1]! + acc[1]!; out[o + 2] = rest[o + 2]! + acc[2]!;
      }
      for (let q = 0; q < outside.length; q++) {
        const o = 3 * outside[q]!;
        out[o] = rest[o]!; out[o + 1] = rest[o + 1]!; out[o + 2] = rest[o + 2]!;
      }
      return out;
    },
  };
}

/**
 * The Jacobian of the deformation at `point` (world to world), a column-major mat3 (9
 * numbers, columns d/dx, d/dy, d/dz) into out: I + (d sum / d(s, t, u)) R, where R's rows
 * are the registration rows (d(s, t, u)/dP) and d sum / ds = sum B_i'(s) B_j(t) B_k(u) D_ijk
 * and likewise for t, u. The identity outside the lattice (where points keep their place).
 */
export function ffdJacobian(lattice: Lattice, point: ArrayLike<number>, out: Float64Array = new Float64Array(9)): Float64Array {
  requireLattice(lattice);
  const p = requireVec3(point, 'point');
  if (!(out instanceof Float64Array) || out.length < 9) throw new InvalidInputError('out', 'must be a Float64Array of at least 9 numbers');
  const [l, m, n] = lattice.divisions;
  const r = registrationRows(lattice);
  const stu = registerInto(lattice, p, new Float64Array(3));
  out.fill(0);
  out[0] = 1; out[4] = 1; out[8] = 1;
  if (!isInside(stu[0]!, stu[1]!, stu[2]!)) return out;
  const D = displacements(lattice);
  const s = clamp01(stu[0]!), t = clamp01(stu[1]!), u = clamp01(stu[2]!);
  const W = l + m + n + 3;
  const value = new Float64Array(W), slope = new Float64Array(W);
  bernsteinInto(l, s, value, 0); bernsteinInto(m, t, value, l + 1); bernsteinInto(n, u, value, l + m + 2);
  bernsteinDerivativeInto(l, s, slope, 0); bernsteinDerivativeInto(m, t, slope, l + 1); bernsteinDerivativeInto(n, u, slope, l + m + 2);
  const partial = new Float64Array(9);   // columns d/ds, d/dt, d/du of the sum
  const w = new Float64Array(W), acc = new Float64Array(3);
  for (let axis = 0; axis < 3; axis++) {
    w.set(value);
    const [from, to] = axis === 0 ? [0, l + 1] : axis === 1 ? [l + 1, l + m + 2] : [l + m + 2, W];
    for (let q = from; q < to; q++) w[q] = slope[q]!;
    contract(D, l, m, n, w, 0, acc);
    partial.set(acc, 3 * axis);
  }
  // J = I + partial (3x3, columns d/ds d/dt d/du) times R (rows = d s/dP, d t/dP, d u/dP)
  for (let c = 0; c < 3; c++) {
    for (let row = 0; row < 3; row++) {
      out[3 * c + row]! += partial[row]! * r[c]! + partial[3 + row]! * r[3 + c]! + partial[6 + row]! * r[6 + c]!;
    }
  }
  return out;
}
