/**
 * The exo-muscular hinge (the chapter's "Animated FFDs": "a hinge joint with adjacent links
 * ... three FFDs: one for each of the two links and one for the joint. The FFDs associated
 * with the links will deform the skin according to a stylized muscle, and the purpose of
 * the FFD associated with the joint is to prevent interpenetration of the skin surface in
 * highly bent configurations"; skeleton -> changes FFD -> changes skin).
 *
 * The frame: the limb lies along +z, the joint centred at the origin, z in [-w, w]
 * (w = jointLength / 2); the upper link's lattice over z in [-w - upperLength, -w], the lower
 * link's over [w, w + lowerLength]; all three are h (halfWidth) either side of the axis in x
 * and y. Bending by the angle theta turns the lower link about the pivot line parallel to x
 * through (0, -h, 0), so that +z turns towards -y (the inner side):
 *   T_B(q) = C + R_x(theta) (q - C), C = (0, -h, 0),
 * the pivot on the inner face of the lattices (an elbow's crease), not on the axis: about the
 * axis, the inner skin of the lower link would swing into the upper one at any bend past
 * about 90 degrees, whatever the joint did.
 *
 * The joint lattice (degree n >= 4 along z, default 6) places its layers so the skin bends
 * round an arc instead of folding: layers 0 and 1 stay at rest (joined C1 to the upper
 * link), layers n - 1 and n are carried by T_B (C1 to the lower link), and layers 1 .. n-1
 * lie on the circular bend tangent to both links, of half-length w' = w (1 - 2/n) and radius
 *   R' = h + w' cot(theta / 2),
 * centred at (y, z) = (-R', -w'): layer k at angle phi_k = theta (k - 1) / (n - 2) maps a rest
 * point (x, y, z_k) to x, and (y, z) = (-R', -w') + (R' + y) (cos phi_k, sin phi_k). (That circle
 * is tangent to the upper link's axis at z = -w' and to the lower link's, carried by T_B, at
 * w': both tangent lengths from where the two axes cross are w' + h tan(theta / 2).) Every layer
 * is a rigid copy of the rest cross-section and every control point is at radius
 * R' + y >= R' - h = w' cot(theta/2) >= 0 from the centre, so the inner side is squeezed but
 * not turned inside out (the tests sample the Jacobian of the whole hinge up to theta = pi:
 * positive; with the pivot on the axis instead it is negative by 120 degrees). The links' muscles
 * scale their middle layer (of degree 4 along z) about the axis by 1 + muscle theta / pi, a
 * bulge that vanishes with its slope at both ends of the link.
 */
import { InvalidInputError } from '../../errors';
import { requireFlatPoints, requireOut } from '../../mesh';
import { requireFinite, requireInteger } from '../../validate';
import type { Deformer } from '../deformer';
import { displacementAt, prepareLattice, type PreparedLattice } from './ffd';
import { createLattice, requireLattice, type Lattice } from './lattice';

export interface HingeOptions {
  /** The skin's radius (the limb a tube of this radius along z). */
  radius: number;
  upperLength: number;
  lowerLength: number;
  jointLength: number;
  /** The lattices' half-width in x and y; default 1.25 radius, at least radius. */
  halfWidth?: number;
  /** Each link's middle layer scales by 1 + muscle theta / pi; defaults upper 0.3, lower 0.15; each in [0, 1]. */
  muscle?: { upper?: number; lower?: number };
  /** The joint lattice's degree along z: 4 to 16, default 6. */
  jointDivisions?: number;
}

export interface Hinge extends Deformer {
  readonly upper: Lattice;
  readonly joint: Lattice;
  readonly lower: Lattice;
  /** The joint angle, radians, in [0, pi]. */
  readonly angle: number;
  /** Bends the hinge: sets every control point of the three lattices for `radians` in [0, pi]. */
  setAngle(radians: number): void;
  /** T_B, the lower link's rigid motion, as a column-major 4x4 matrix (gl-matrix's mat4 layout). */
  lowerTransform(out?: Float64Array): Float64Array;
  /** The skin deformed: by the first lattice holding a point (upper, joint, lower); beyond them, the upper side stays and the lower side moves by T_B. */
  apply(positions: Float64Array, out: Float64Array): Float64Array;
}

function positive(value: number, field: string): number {
  requireFinite(value, field);
  if (!(value > 0)) throw new InvalidInputError(field, `must be greater than 0, got ${value}`, 'zero-length');
  return value;
}

/** A hinge at angle 0 (straight: every lattice at rest, apply the identity). */
export function createHinge(options: HingeOptions): Hinge {
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { radius, upperLength, lowerLength, jointLength }');
  const radius = positive(options.radius, 'radius');
  const upperLength = positive(options.upperLength, 'upperLength');
  const lowerLength = positive(options.lowerLength, 'lowerLength');
  const w = positive(options.jointLength, 'jointLength') / 2;
  const h = options.halfWidth === undefined ? 1.25 * radius : requireFinite(options.halfWidth, 'halfWidth');
  if (!(h >= radius)) throw new InvalidInputError('halfWidth', `must be at least the radius (${radius}), got ${h}`);
  const muscleUpper = requireMuscle(options.muscle?.upper ?? 0.3, 'muscle.upper');
  const muscleLower = requireMuscle(options.muscle?.lower ?? 0.15, 'muscle.lower');
  const n = requireInteger(options.jointDivisions ?? 6, 4, 16, 'jointDivisions');
  const section: [number[], number[]] = [[2 * h, 0, 0], [0, 2 * h, 0]];
  const upper = createLattice({ origin: [-h, -h, -w - upperLength], axes: [...section, [0, 0, upperLength]], divisions: [2, 2, 4] });
  const joint = createLattice({ origin: [-h, -h, -w], axes: [...section, [0, 0, 2 * w]], divisions: [2, 2, n] });
  const lower = createLattice({ origin: [-h, -h, w], axes: [...section, [0, 0, lowerLength]], divisions: [2, 2, 4] });
  let angle = 0, cos = 1, sin = 0;

  /** T_B of (y, z) into pair: C + R(theta) ((y, z) - C), C = (-h, 0). */
  const turnLower = (y: number, z: number, pair: number[]): void => {
    const dy = y + h;
    pair[0] = -h + cos * dy - sin * z;
    pair[1] = sin * dy + cos * z;
  };
  const pair = [0, 0];
  /** Scales layer `layer` of a link (3 x 3 points a layer along z, index (i 3 + j) 5 + k) about the axis, then (lower) carries it by T_B. */
  const placeLink = (lat: Lattice, muscle: number, carried: boolean): void => {
    const rest = lat.restPoints, c = lat.controlPoints;
    const bulge = 1 + (muscle * angle) / Math.PI;
    for (let q = 0; q < rest.length; q += 3) {
      const k = (q / 3) % 5;
      let x = rest[q]!, y = rest[q + 1]!;
      const z = rest[q + 2]!;
      if (k === 2) { x *= bulge; y *= bulge; }
      c[q] = x;
      if (carried) { turnLower(y, z, pair); c[q + 1] = pair[0]!; c[q + 2] = pair[1]!; } else { c[q + 1] = y; c[q + 2] = z; }
    }
  };
  const placeJoint = (): void => {
    const rest = joint.restPoints, c = joint.controlPoints;
    const wp = w * (1 - 2 / n);
    const half = angle / 2;
    for (let q = 0; q < rest.length; q += 3) {
      const k = (q / 3) % (n + 1);
      const x = rest[q]!, y = rest[q + 1]!, z = rest[q + 2]!;
      c[q] = x;
      if (k === 0) { c[q + 1] = y; c[q + 2] = z; continue; }
      if (k === n) { turnLower(y, z, pair); c[q + 1] = pair[0]!; c[q + 2] = pair[1]!; continue; }
      const tau = (k - 1) / (n - 2), phi = angle * tau;
      const cp = Math.cos(phi), sp = Math.sin(phi);
      // (1 - cos phi) / tan(theta / 2) and sin phi / tan(theta / 2), their limits theta tau^2 and 2 tau at theta -> 0
      const tanHalf = Math.tan(half);
      const a = angle < 1e-7 ? angle * tau * tau : (2 * Math.sin(phi / 2) ** 2) / tanHalf;
      const b = angle < 1e-7 ? 2 * tau : sp / tanHalf;
      // (y, z) = (-R', -w') + (R' + y)(cos phi, sin phi), R' = h + w' cot(theta / 2)
      c[q + 1] = y * cp - h * (1 - cp) - wp * a;
      c[q + 2] = -wp + (h + y) * sp + wp * b;
    }
  };
  const setAngle = (radians: number): void => {
    requireFinite(radians, 'radians');
    if (radians < 0 || radians > Math.PI) {
      throw new InvalidInputError('radians', `must lie in [0, pi], got ${radians}`, 'out-of-range', { min: 0, max: Math.PI, value: radians });
    }
    angle = radians;
    cos = Math.cos(radians); sin = Math.sin(radians);
    if (radians === 0) {
      for (const lat of [upper, joint, lower]) lat.controlPoints.set(lat.restPoints);
      return;
    }
    placeLink(upper, muscleUpper, false);
    placeLink(lower, muscleLower, true);
    placeJoint();
  };

  const lattices = [upper, joint, lower] as const;
  const prepared: PreparedLattice[] = lattices.map((l) => prepareLattice(l));
  const acc = new Float64Array(3);
  return {
    upper, joint, lower,
    get angle() { return angle; },
    setAngle,
    lowerTransform(out = new Float64Array(16)) {
      if (!(out instanceof Float64Array) || out.length < 16) throw new InvalidInputError('out', 'must be a Float64Array of at least 16 numbers');
      // x stays; (y, z) -> C + R (q - C): the translation is C - R C = (0, -h + h cos, h sin)
      out.set([1, 0, 0, 0, 0, cos, sin, 0, 0, -sin, cos, 0, 0, -h + h * cos, h * sin, 1]);
      return out;
    },
    apply(positions, out) {
      requireFlatPoints(positions, 3, 'positions');
      requireOut(out, positions.length);
      lattices.forEach((l, i) => { requireLattice(l, ['upper', 'joint', 'lower'][i]); prepareLattice(l, prepared[i]); });
      const [pu, pj, pl] = prepared as [PreparedLattice, PreparedLattice, PreparedLattice];
      for (let o = 0; o < positions.length; o += 3) {
        const x = positions[o]!, y = positions[o + 1]!, z = positions[o + 2]!;
        if (displacementAt(pu, x, y, z, acc) || displacementAt(pj, x, y, z, acc) || displacementAt(pl, x, y, z, acc)) {
          out[o] = x + acc[0]!; out[o + 1] = y + acc[1]!; out[o + 2] = z + acc[2]!;
        } else if (z > w && angle !== 0) {
          turnLower(y, z, pair);
          out[o] = x; out[o + 1] = pair[0]!; out[o + 2] = pair[1]!;
        } else {
          out[o] = x; out[o + 1] = y; out[o + 2] = z;
        }
      }
      return out;
    },
  };
}

function requireMuscle(value: number, field: string): number {
  requireFinite(value, field);
  if (value < 0 || value > 1) throw new InvalidInputError(field, `must lie in [0, 1], got ${value}`, 'out-of-range', { min: 0, max: 1, value });
  return value;
}
