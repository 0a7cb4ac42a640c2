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
 * The same for l = m = n = 3 (the cubic lattice of 4 x 4 x 4 points): the u weights held in
 * locals, the sum over k written out, one row (i, j) added into the running sums at a time
 * (holding the four rows of an i at once, 12 sums, spills registers and costs half again as
 * much). For one point at a time (displacementAt); whole meshes go through contractAll333.
 */
function contract333(D: Float64Array, w: Float64Array, base: number, acc: Float64Array): void {
  const u0 = w[base + 8]!, u1 = w[base + 9]!, u2 = w[base + 10]!, u3 = w[base + 11]!;
  let x = 0, y = 0, z = 0;
  for (let i = 0, q = 0; i < 4; i++) {
    let xi = 0, yi = 0, zi = 0;
    for (let j = 0; j < 4; j++, q += 12) {
      // row (i, j): its 4 points at q, q + 3, q + 6, q + 9
      const tj = w[base + 4 + j]!;
      xi += tj * (u0 * D[q]! + u1 * D[q + 3]! + u2 * D[q + 6]! + u3 * D[q + 9]!);
      yi += tj * (u0 * D[q + 1]! + u1 * D[q + 4]! + u2 * D[q + 7]! + u3 * D[q + 10]!);
      zi += tj * (u0 * D[q + 2]! + u1 * D[q + 5]! + u2 * D[q + 8]! + u3 * D[q + 11]!);
    }
    const wi = w[base + i]!;
    x += wi * xi; y += wi * yi; z += wi * zi;
  }
  acc[0] = x; acc[1] = y; acc[2] = z;
}

const ACC = new Float64Array(3);
const MAX_WEIGHTS = 3 * 17;
const SCRATCH = new Float64Array(MAX_WEIGHTS);

/**
 * A lattice made ready for deforming points one pass at a time: its divisions, origin and
 * registration rows as plain numbers, and the displacements D = controlPoints - restPoints
 * as they are now (in a buffer kept between calls).
 */
export interface PreparedLattice {
  l: number; m: number; n: number; cubic: boolean;
  ox: number; oy: number; oz: number;
  r0: number; r1: number; r2: number; r3: number; r4: number; r5: number; r6: number; r7: number; r8: number;
  D: Float64Array;
}

/** prepare: the lattice read now (control points as they are; unchecked), into `into` when given. */
export function prepareLattice(lattice: Lattice, into?: PreparedLattice): PreparedLattice {
  const r = registrationRows(lattice), d = lattice.divisions;
  const p = into ?? {
    l: 0, m: 0, n: 0, cubic: false, ox: 0, oy: 0, oz: 0, r0: 0, r1: 0, r2: 0, r3: 0, r4: 0, r5: 0, r6: 0, r7: 0, r8: 0,
    D: new Float64Array(lattice.restPoints.length),
  };
  p.l = d[0]; p.m = d[1]; p.n = d[2]; p.cubic = d[0] === 3 && d[1] === 3 && d[2] === 3;
  p.ox = lattice.origin[0]!; p.oy = lattice.origin[1]!; p.oz = lattice.origin[2]!;
  p.r0 = r[0]!; p.r1 = r[1]!; p.r2 = r[2]!; p.r3 = r[3]!; p.r4 = r[4]!; p.r5 = r[5]!; p.r6 = r[6]!; p.r7 = r[7]!; p.r8 = r[8]!;
  p.D = displacements(lattice, p.D);
  return p;
}

/**
 * The move of one point (x, y, z) by a prepared lattice into acc: sum B_i sum B_j sum B_k
 * D_ijk. Returns false (acc untouched) when the point lies outside the lattice. Unchecked;
 * what every one-pass deformer here is made of.
 */
export function displacementAt(p: PreparedLattice, x: number, y: number, z: number, acc: Float64Array): boolean {
  if (!weighInto(p, x, y, z, SCRATCH, 0)) return false;
  if (p.cubic) contract333(p.D, SCRATCH, 0, acc); else contract(p.D, p.l, p.m, p.n, SCRATCH, 0, acc);
  return true;
}

/** Registers (x, y, z) and writes its l + m + n + 3 weights into w from `base`; false when it lies outside. */
function weighInto(p: PreparedLattice, x: number, y: number, z: number, w: Float64Array, base: number): boolean {
  const dx = x - p.ox, dy = y - p.oy, dz = z - p.oz;
  const s = p.r0 * dx + p.r1 * dy + p.r2 * dz, t = p.r3 * dx + p.r4 * dy + p.r5 * dz, u = p.r6 * dx + p.r7 * dy + p.r8 * dz;
  if (!isInside(s, t, u)) return false;
  const l = p.l, m = p.m;
  bernsteinInto(l, clamp01(s), w, base);
  bernsteinInto(m, clamp01(t), w, base + l + 1);
  bernsteinInto(p.n, clamp01(u), w, base + l + m + 2);
  return true;
}

/**
 * Registers, weighs and deforms in one pass (no stored weights): out = the positions
 * deformed by the prepared lattice. Reads each point before writing it, so out may be
 * positions. Unchecked. (The cubic and the general contraction in loops of their own: one
 * loop holding both is slower by half.)
 */
export function deformInto(p: PreparedLattice, positions: Float64Array, out: Float64Array): Float64Array {
  const D = p.D, l = p.l, m = p.m, n = p.n, W = l + m + n + 3;
  const weights = BLOCK_WEIGHTS, at = BLOCK_INDEX;
  // in blocks: first the weights of a block's inside points, then their contraction (as createFfd's apply does)
  for (let start = 0; start < positions.length; start += 3 * BLOCK) {
    const end = Math.min(positions.length, start + 3 * BLOCK);
    let count = 0;
    for (let o = start; o < end; o += 3) {
      const x = positions[o]!, y = positions[o + 1]!, z = positions[o + 2]!;
      if (weighInto(p, x, y, z, weights, count * W)) at[count++] = o / 3;
      else { out[o] = x; out[o + 1] = y; out[o + 2] = z; }
    }
    if (p.cubic) contractAll333(D, weights, at, count, positions, out);
    else contractAll(D, l, m, n, weights, at, count, positions, out);
  }
  return out;
}
const BLOCK = 512;
const BLOCK_WEIGHTS = new Float64Array(BLOCK * MAX_WEIGHTS);
const BLOCK_INDEX = new Uint32Array(BLOCK);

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
  // one pass: register (the chapter's cross products, as rows), keep the inside vertices' weights
  const r = registrationRows(lattice), ox = lattice.origin[0]!, oy = lattice.origin[1]!, oz = lattice.origin[2]!;
  const weights = new Float64Array(count * W), insideAll = new Uint32Array(count), outsideAll = new Uint32Array(count);
  let insideCount = 0, outsideCount = 0;
  for (let v = 0, o = 0; v < count; v++, o += 3) {
    const x = rest[o]! - ox, y = rest[o + 1]! - oy, z = rest[o + 2]! - oz;
    const s = r[0]! * x + r[1]! * y + r[2]! * z, t = r[3]! * x + r[4]! * y + r[5]! * z, u = r[6]! * x + r[7]! * y + r[8]! * z;
    if (isInside(s, t, u)) {
      const base = insideCount * W;
      bernsteinInto(l, clamp01(s), weights, base);
      bernsteinInto(m, clamp01(t), weights, base + l + 1);
      bernsteinInto(n, clamp01(u), weights, base + l + m + 2);
      insideAll[insideCount++] = v;
    } else {
      outsideAll[outsideCount++] = v;
    }
  }
  const inside = insideAll.subarray(0, insideCount), outside = outsideAll.slice(0, outsideCount);
  const D = new Float64Array(lattice.restPoints.length);
  const cubic = l === 3 && m === 3 && n === 3;
  return {
    outside,
    apply(out) {
      requireOut(out, rest.length);
      requireLattice(lattice);
      displacements(lattice, D);
      if (cubic) contractAll333(D, weights, inside, insideCount, rest, out);
      else contractAll(D, l, m, n, weights, inside, insideCount, rest, out);
      for (let q = 0; q < outside.length; q++) {
        const o = 3 * outside[q]!;
        out[o] = rest[o]!; out[o + 1] = rest[o + 1]!; out[o + 2] = rest[o + 2]!;
      }
      return out;
    },
  };
}

/**
 * out = rest + the contraction for the first `count` vertices of `inside`, their weights
 * stored W = l + m + n + 3 a vertex: the sums over k, then j, then i, two vertices at a time
 * (each displacement read once for both: a third faster), an odd last vertex alone.
 */
function contractAll(D: Float64Array, l: number, m: number, n: number, w: Float64Array, inside: Uint32Array, count: number,
  rest: Float64Array, out: Float64Array): void {
  const W = l + m + n + 3;
  let q = 0;
  for (; q + 1 < count; q += 2) {
    const b = q * W, c = b + W, bt = b + l + 1, ct = c + l + 1, bu = bt + m + 1, cu = ct + m + 1;
    let x = 0, y = 0, z = 0, X = 0, Y = 0, Z = 0, p = 0;
    for (let i = 0; i <= l; i++) {
      let xi = 0, yi = 0, zi = 0, Xi = 0, Yi = 0, Zi = 0;
      for (let j = 0; j <= m; j++) {
        let xj = 0, yj = 0, zj = 0, Xj = 0, Yj = 0, Zj = 0;
        for (let k = 0; k <= n; k++, p += 3) {
          const wk = w[bu + k]!, Wk = w[cu + k]!, d0 = D[p]!, d1 = D[p + 1]!, d2 = D[p + 2]!;
          xj += wk * d0; yj += wk * d1; zj += wk * d2; Xj += Wk * d0; Yj += Wk * d1; Zj += Wk * d2;
        }
        const wj = w[bt + j]!, Wj = w[ct + j]!;
        xi += wj * xj; yi += wj * yj; zi += wj * zj; Xi += Wj * Xj; Yi += Wj * Yj; Zi += Wj * Zj;
      }
      const wi = w[b + i]!, Wi = w[c + i]!;
      x += wi * xi; y += wi * yi; z += wi * zi; X += Wi * Xi; Y += Wi * Yi; Z += Wi * Zi;
    }
    const o = 3 * inside[q]!, O = 3 * inside[q + 1]!;
    out[o] = rest[o]! + x; out[o + 1] = rest[o + 1]! + y; out[o + 2] = rest[o + 2]! + z;
    out[O] = rest[O]! + X; out[O + 1] = rest[O + 1]! + Y; out[O + 2] = rest[O + 2]! + Z;
  }
  if (q < count) {
    const o = 3 * inside[q]!;
    contract(D, l, m, n, w, q * W, ACC);
    out[o] = rest[o]! + ACC[0]!; out[o + 1] = rest[o + 1]! + ACC[1]!; out[o + 2] = rest[o + 2]! + ACC[2]!;
  }
}

/**
 * The same for the 4 x 4 x 4 lattice, in a loop of its own (sharing one with the general
 * case costs half again as much), two vertices at a time: each displacement is read once
 * for both (a quarter faster than one at a time), an odd last vertex alone.
 */
function contractAll333(D: Float64Array, w: Float64Array, inside: Uint32Array, count: number, rest: Float64Array, out: Float64Array): void {
  let q = 0;
  for (; q + 1 < count; q += 2) {
    const b = 12 * q, c = b + 12;
    const u0 = w[b + 8]!, u1 = w[b + 9]!, u2 = w[b + 10]!, u3 = w[b + 11]!;
    const v0 = w[c + 8]!, v1 = w[c + 9]!, v2 = w[c + 10]!, v3 = w[c + 11]!;
    let x = 0, y = 0, z = 0, X = 0, Y = 0, Z = 0;
    for (let i = 0, p = 0; i < 4; i++) {
      let xi = 0, yi = 0, zi = 0, Xi = 0, Yi = 0, Zi = 0;
      for (let j = 0; j < 4; j++, p += 12) {
        const tj = w[b + 4 + j]!, Tj = w[c + 4 + j]!;
        let a0 = D[p]!, a1 = D[p + 3]!, a2 = D[p + 6]!, a3 = D[p + 9]!;
        xi += tj * (u0 * a0 + u1 * a1 + u2 * a2 + u3 * a3); Xi += Tj * (v0 * a0 + v1 * a1 + v2 * a2 + v3 * a3);
        a0 = D[p + 1]!; a1 = D[p + 4]!; a2 = D[p + 7]!; a3 = D[p + 10]!;
        yi += tj * (u0 * a0 + u1 * a1 + u2 * a2 + u3 * a3); Yi += Tj * (v0 * a0 + v1 * a1 + v2 * a2 + v3 * a3);
        a0 = D[p + 2]!; a1 = D[p + 5]!; a2 = D[p + 8]!; a3 = D[p + 11]!;
        zi += tj * (u0 * a0 + u1 * a1 + u2 * a2 + u3 * a3); Zi += Tj * (v0 * a0 + v1 * a1 + v2 * a2 + v3 * a3);
      }
      const si = w[b + i]!, Si = w[c + i]!;
      x += si * xi; y += si * yi; z += si * zi; X += Si * Xi; Y += Si * Yi; Z += Si * Zi;
    }
    const o = 3 * inside[q]!, O = 3 * inside[q + 1]!;
    out[o] = rest[o]! + x; out[o + 1] = rest[o + 1]! + y; out[o + 2] = rest[o + 2]! + z;
    out[O] = rest[O]! + X; out[O + 1] = rest[O + 1]! + Y; out[O + 2] = rest[O + 2]! + Z;
  }
  if (q < count) {
    const o = 3 * inside[q]!;
    contract333(D, w, 12 * q, ACC);
    out[o] = rest[o]! + ACC[0]!; out[o + 1] = rest[o + 1]! + ACC[1]!; out[o + 2] = rest[o + 2]! + ACC[2]!;
  }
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
