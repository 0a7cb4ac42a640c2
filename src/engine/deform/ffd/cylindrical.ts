/**
 * Cylindrical lattices (the chapter's "alternate grid organizations"): the parallelepiped
 * with its opposite boundary planes in one direction merged (the angular direction closes
 * on itself) and all its points along the cylinder's axis merged into one a height. Rest
 * point (i, j, k) lies at radius (i / r) radius, angle 2 pi j / a from `reference` about
 * `axis`, height k / h along `axis`; the axis points first (index k), then ring i >= 1,
 * angle j at (h+1)(1 + (i-1) a + j) + k.
 *
 * The deformation, in displacement form (the identity while no point has moved):
 *   p' = p + sum_i B_i^r(rho) sum_j W_j(phi) sum_k B_k^h(z) (Q_ijk - Q_ijk rest),
 * Bernstein in radius and height; in angle W_j, the periodic uniform cubic B-spline centred
 * on the control angle 2 pi j / a (2/3 there, 1/6 at its neighbours, 0 two steps away), so
 * the deformation is C2 in angle across the seam at `reference` (there is no seam: the basis
 * is periodic). On the axis (rho = 0) every B_i with i >= 1 is 0 and the sum over j of W_j
 * is 1, so only the axis points act there and the map is continuous through the axis at any
 * angle.
 */
import { InvalidInputError } from '../../errors';
import { requireFlatPoints, requireOut } from '../../mesh';
import { requireFinite, requireInteger, type Vec3Like } from '../../validate';
import { bernsteinInto } from './bernstein';
import { clamp01, cross3, dot3, INSIDE_SLACK, MAX_DIVISIONS, requireVec3 } from './lattice';

/** Angular divisions: at least 3 control angles round the axis, at most 64. */
export const MIN_ANGULAR = 3;
export const MAX_ANGULAR = 64;

export interface CylindricalLattice {
  readonly origin: Float64Array;
  /** From the base centre to the top centre: its length is the cylinder's height. */
  readonly axis: Float64Array;
  /** The unit vector angle 0 points along: the given reference made perpendicular to axis. */
  readonly reference: Float64Array;
  readonly radius: number;
  readonly divisions: readonly [radial: number, angular: number, height: number];
  /** The axis first, one point a height: index k; then ring i >= 1, angle j: (h+1)(1 + (i-1) a + j) + k. */
  readonly restPoints: Float64Array;
  readonly controlPoints: Float64Array;
}

export interface CylindricalLatticeOptions {
  origin: Vec3Like;
  axis: Vec3Like;
  reference: Vec3Like;
  radius: number;
  divisions: [number, number, number];
}

/**
 * A cylindrical lattice. Refused, the field named: non-finite coordinates, a zero `axis`, a
 * `reference` parallel to the axis (or zero), a `radius` not above 0, divisions out of
 * range: radial and height 1 to 16, angular 3 to 64.
 */
export function createCylindricalLattice(options: CylindricalLatticeOptions): CylindricalLattice {
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { origin, axis, reference, radius, divisions }');
  const origin = requireVec3(options.origin, 'origin');
  const axis = requireVec3(options.axis, 'axis');
  const height = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
  if (!(height > 0)) throw new InvalidInputError('axis', 'must not be the zero vector', 'zero-length');
  const given = requireVec3(options.reference, 'reference');
  // reference - (reference . a) a, a the unit axis: the part perpendicular to the axis
  const along = dot3(given, axis) / (height * height);
  const e1 = new Float64Array(3);
  for (let d = 0; d < 3; d++) e1[d] = given[d]! - along * axis[d]!;
  const e1Length = Math.hypot(e1[0]!, e1[1]!, e1[2]!);
  if (!(e1Length > 1e-9 * Math.hypot(given[0]!, given[1]!, given[2]!))) {
    throw new InvalidInputError('reference', 'must not be zero or parallel to the axis', 'zero-length');
  }
  for (let d = 0; d < 3; d++) e1[d]! /= e1Length;
  const radius = requireFinite(options.radius, 'radius');
  if (!(radius > 0)) throw new InvalidInputError('radius', `must be greater than 0, got ${radius}`, 'zero-length');
  if (!Array.isArray(options.divisions) || options.divisions.length !== 3) {
    throw new InvalidInputError('divisions', 'must be 3 whole numbers [radial, angular, height]');
  }
  const r = requireInteger(options.divisions[0], 1, MAX_DIVISIONS, 'divisions[0]');
  const a = requireInteger(options.divisions[1], MIN_ANGULAR, MAX_ANGULAR, 'divisions[1]');
  const h = requireInteger(options.divisions[2], 1, MAX_DIVISIONS, 'divisions[2]');
  const e2 = frameSecond(axis, height, e1);
  const restPoints = new Float64Array((h + 1) * (1 + r * a) * 3);
  for (let k = 0; k <= h; k++) {
    for (let d = 0; d < 3; d++) restPoints[3 * k + d] = origin[d]! + (k / h) * axis[d]!;
  }
  for (let i = 1; i <= r; i++) {
    for (let j = 0; j < a; j++) {
      const angle = (2 * Math.PI * j) / a, c = Math.cos(angle) * (i / r) * radius, s = Math.sin(angle) * (i / r) * radius;
      for (let k = 0; k <= h; k++) {
        const o = 3 * ((h + 1) * (1 + (i - 1) * a + j) + k);
        for (let d = 0; d < 3; d++) restPoints[o + d] = origin[d]! + c * e1[d]! + s * e2[d]! + (k / h) * axis[d]!;
      }
    }
  }
  return { origin, axis, reference: e1, radius, divisions: [r, a, h], restPoints, controlPoints: restPoints.slice() };
}

/** (axis / |axis|) x e1: angle pi / 2, so angles turn right-handed about the axis. */
function frameSecond(axis: Float64Array, height: number, e1: Float64Array): Float64Array {
  const c = cross3(axis, e1);
  return Float64Array.of(c[0] / height, c[1] / height, c[2] / height);
}

export function requireCylindricalLattice(lattice: CylindricalLattice, field = 'lattice', points = true): void {
  if (!lattice || typeof lattice !== 'object' || !Array.isArray(lattice.divisions) || !(lattice.restPoints instanceof Float64Array)
    || !(lattice.axis instanceof Float64Array) || !(lattice.reference instanceof Float64Array) || !(lattice.radius > 0)) {
    throw new InvalidInputError(field, 'must be a cylindrical lattice made by createCylindricalLattice');
  }
  const [r, a, h] = lattice.divisions;
  const count = (h + 1) * (1 + r * a);
  if (lattice.restPoints.length !== 3 * count) throw new InvalidInputError(field, 'must be a cylindrical lattice made by createCylindricalLattice');
  if (!points) return;
  const got = requireFlatPoints(lattice.controlPoints, 3, `${field}.controlPoints`);
  if (got !== count) {
    throw new InvalidInputError(`${field}.controlPoints`, `must hold the lattice's ${count} points, got ${got}`, 'invalid', { needed: count, got });
  }
}

/** The cylinder's frame for weighing points: origin, e1, e2, the unit axis, 1 / radius, 1 / height. */
interface Frame { ox: number; oy: number; oz: number; e1: Float64Array; e2: Float64Array; unit: Float64Array; invRadius: number; invHeight: number }

function frameOf(lattice: CylindricalLattice): Frame {
  const height = Math.hypot(lattice.axis[0]!, lattice.axis[1]!, lattice.axis[2]!);
  const unit = lattice.axis.map((x) => x / height);
  return {
    ox: lattice.origin[0]!, oy: lattice.origin[1]!, oz: lattice.origin[2]!, e1: lattice.reference,
    e2: frameSecond(lattice.axis, height, lattice.reference), unit, invRadius: 1 / lattice.radius, invHeight: 1 / height,
  };
}

/**
 * The weights of one point: B^r(rho) at w[base ..], B^h(z) at w[base + r + 1 ..], the four
 * angular weights at w[base + r + h + 2 ..] for the control angles j0, j0 + 1, j0 + 2, j0 + 3
 * (mod a); returns j0, or -1 when the point lies outside (rho > 1 or z outside [0, 1]).
 */
function weigh(f: Frame, r: number, a: number, h: number, x: number, y: number, z: number, w: Float64Array, base: number): number {
  const dx = x - f.ox, dy = y - f.oy, dz = z - f.oz;
  const along = dx * f.unit[0]! + dy * f.unit[1]! + dz * f.unit[2]!;
  const c = dx * f.e1[0]! + dy * f.e1[1]! + dz * f.e1[2]!, s = dx * f.e2[0]! + dy * f.e2[1]! + dz * f.e2[2]!;
  const rho = Math.sqrt(c * c + s * s) * f.invRadius, height = along * f.invHeight;
  if (!(rho <= 1 + INSIDE_SLACK && height >= -INSIDE_SLACK && height <= 1 + INSIDE_SLACK)) return -1;
  bernsteinInto(r, clamp01(rho), w, base);
  bernsteinInto(h, clamp01(height), w, base + r + 1);
  let phi = Math.atan2(s, c);
  if (phi < 0) phi += 2 * Math.PI;
  // the angle in control steps, x in [0, a): between control angles jj and jj + 1 at fraction g
  const steps = (phi * a) / (2 * Math.PI);
  let jj = Math.floor(steps);
  const g = steps - jj;
  if (jj >= a) jj -= a;
  // uniform cubic B-spline on the control angles jj - 1, jj, jj + 1, jj + 2
  const g2 = g * g, g3 = g2 * g, q = 1 - g, o = base + r + h + 2;
  w[o] = (q * q * q) / 6;
  w[o + 1] = (3 * g3 - 6 * g2 + 4) / 6;
  w[o + 2] = (-3 * g3 + 3 * g2 + 3 * g + 1) / 6;
  w[o + 3] = g3 / 6;
  return jj === 0 ? a - 1 : jj - 1;
}

/** sum_i B_i sum_j W_j sum_k B_k D_ijk of one weighed point into acc. */
function contract(D: Float64Array, r: number, a: number, h: number, w: Float64Array, base: number, j0: number, acc: Float64Array): void {
  const bh = base + r + 1, ba = bh + h + 1, h1 = h + 1;
  // the axis: B_0(rho) sum_k B_k D_0k
  let x = 0, y = 0, z = 0;
  for (let k = 0; k <= h; k++) {
    const wk = w[bh + k]!;
    x += wk * D[3 * k]!; y += wk * D[3 * k + 1]!; z += wk * D[3 * k + 2]!;
  }
  const w0 = w[base]!;
  x *= w0; y *= w0; z *= w0;
  for (let i = 1; i <= r; i++) {
    let xi = 0, yi = 0, zi = 0;
    for (let q = 0; q < 4; q++) {
      let j = j0 + q;
      if (j >= a) j -= a;
      let p = 3 * h1 * (1 + (i - 1) * a + j);
      let xj = 0, yj = 0, zj = 0;
      for (let k = 0; k <= h; k++, p += 3) {
        const wk = w[bh + k]!;
        xj += wk * D[p]!; yj += wk * D[p + 1]!; zj += wk * D[p + 2]!;
      }
      const wq = w[ba + q]!;
      xi += wq * xj; yi += wq * yj; zi += wq * zj;
    }
    const wi = w[base + i]!;
    x += wi * xi; y += wi * yi; z += wi * zi;
  }
  acc[0] = x; acc[1] = y; acc[2] = z;
}

function displacements(lattice: CylindricalLattice, into: Float64Array): Float64Array {
  const c = lattice.controlPoints, rest = lattice.restPoints;
  for (let k = 0; k < rest.length; k++) into[k] = c[k]! - rest[k]!;
  return into;
}

const ACC = new Float64Array(3);
const SCRATCH = new Float64Array(2 * (MAX_DIVISIONS + 1) + 4);

/** Weighs and deforms in one pass (for the Deformer adapter); out may be positions. Unchecked. */
export function deformCylindricalInto(lattice: CylindricalLattice, positions: Float64Array, out: Float64Array): Float64Array {
  const [r, a, h] = lattice.divisions;
  const f = frameOf(lattice), D = displacements(lattice, new Float64Array(lattice.restPoints.length));
  for (let o = 0; o < positions.length; o += 3) {
    const x = positions[o]!, y = positions[o + 1]!, z = positions[o + 2]!;
    const j0 = weigh(f, r, a, h, x, y, z, SCRATCH, 0);
    if (j0 >= 0) {
      contract(D, r, a, h, SCRATCH, 0, j0, ACC);
      out[o] = x + ACC[0]!; out[o + 1] = y + ACC[1]!; out[o + 2] = z + ACC[2]!;
    } else {
      out[o] = x; out[o + 1] = y; out[o + 2] = z;
    }
  }
  return out;
}

/**
 * A cylindrical FFD bound to `positions` (copied): rho = the distance from the axis /
 * radius, z = the height along `axis` / its length, the angle right-handed about `axis` from
 * `reference`; the weights stored once (r + h + 6 numbers and the first control angle a
 * vertex). apply() reads controlPoints as they are now (refusing non-finite ones) and
 * writes p' above; points with rho > 1 or z outside [0, 1] keep their place. `outside`
 * lists them.
 */
export function createCylindricalFfd(lattice: CylindricalLattice, positions: Float64Array): {
  apply(out: Float64Array): Float64Array; readonly outside: Uint32Array;
} {
  requireCylindricalLattice(lattice, 'lattice', false);
  const count = requireFlatPoints(positions, 3, 'positions');
  const rest = positions.slice();
  const [r, a, h] = lattice.divisions;
  const W = r + h + 6, f = frameOf(lattice);
  const weights = new Float64Array(count * W), first = new Int32Array(count);
  const outsideList: number[] = [];
  for (let v = 0; v < count; v++) {
    first[v] = weigh(f, r, a, h, rest[3 * v]!, rest[3 * v + 1]!, rest[3 * v + 2]!, weights, v * W);
    if (first[v]! < 0) outsideList.push(v);
  }
  const D = new Float64Array(lattice.restPoints.length);
  return {
    outside: Uint32Array.from(outsideList),
    apply(out) {
      requireOut(out, rest.length);
      requireCylindricalLattice(lattice);
      displacements(lattice, D);
      for (let v = 0, o = 0; v < count; v++, o += 3) {
        const j0 = first[v]!;
        if (j0 >= 0) {
          contract(D, r, a, h, weights, v * W, j0, ACC);
          out[o] = rest[o]! + ACC[0]!; out[o + 1] = rest[o + 1]! + ACC[1]!; out[o + 2] = rest[o + 2]! + ACC[2]!;
        } else {
          out[o] = rest[o]!; out[o + 1] = rest[o + 1]!; out[o + 2] = rest[o + 2]!;
        }
      }
      return out;
    },
  };
}
