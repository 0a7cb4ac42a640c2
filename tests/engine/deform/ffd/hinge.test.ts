import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createHinge, ffdDeformer, type Deformer, type Hinge, type HingeOptions, type TriangleMesh } from '../../../../src/engine/index';
import { expectInvalidInput } from '../../../helpers/invalid';
import { expectVecClose, maxDifference, oneSidedFirst } from '../../../helpers/numeric';
import { seeded } from '../../../helpers/seeded';
import { tube, uniform } from '../meshes';

const OPTIONS: HingeOptions = { radius: 1, upperLength: 3, lowerLength: 3, jointLength: 2 };
const deg = Math.PI / 180;
/** The skin: a tube of radius 1 from z = -3.9 to 3.9 (inside the three lattices, z -4 .. 4), 80 rings of 24. */
const skin: TriangleMesh = (() => {
  const t = tube(80, 24, 1, 7.8);
  for (let o = 2; o < t.positions.length; o += 3) t.positions[o]! -= 3.9;
  return t;
})();
const one = (d: Deformer, x: number, y: number, z: number) => d.apply(Float64Array.of(x, y, z), new Float64Array(3));

/** det of the deformation's Jacobian at (x, y, z) by central differences (h = 1e-6). */
function jacobianDet(d: Deformer, p: number[]): number {
  const h = 1e-6;
  const c = [0, 1, 2].map((axis) => {
    const a = [...p], b = [...p];
    a[axis]! += h; b[axis]! -= h;
    const fa = one(d, a[0]!, a[1]!, a[2]!), fb = one(d, b[0]!, b[1]!, b[2]!);
    return [0, 1, 2].map((k) => (fa[k]! - fb[k]!) / (2 * h));
  });
  const [u, v, w] = c as [number[], number[], number[]];
  return u[0]! * (v[1]! * w[2]! - v[2]! * w[1]!) - v[0]! * (u[1]! * w[2]! - u[2]! * w[1]!) + w[0]! * (u[1]! * v[2]! - u[2]! * v[1]!);
}

/**
 * The faces of the deformed tube that face inwards: a face's normal (b - a) x (c - a) (outward at rest) must point away
 * from where its axis point went (the image of (0, 0, z) at the face's centroid's rest height).
 */
function inwardFaces(d: Deformer, mesh: TriangleMesh): number {
  const p = d.apply(mesh.positions, new Float64Array(mesh.positions.length)), r = mesh.positions, idx = mesh.indices;
  let bad = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const [a, b, c] = [idx[t]! * 3, idx[t + 1]! * 3, idx[t + 2]! * 3];
    const u = [0, 1, 2].map((k) => p[b + k]! - p[a + k]!), v = [0, 1, 2].map((k) => p[c + k]! - p[a + k]!);
    const n = [u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!];
    const axis = one(d, 0, 0, (r[a + 2]! + r[b + 2]! + r[c + 2]!) / 3);
    const out = [0, 1, 2].map((k) => (p[a + k]! + p[b + k]! + p[c + k]!) / 3 - axis[k]!);
    if (n[0]! * out[0]! + n[1]! * out[1]! + n[2]! * out[2]! <= 0) bad++;
  }
  return bad;
}

/** The lower link's skin (rest z >= 1) reaching into the upper link (z < -1, distance from its axis under `reach`). */
function lowerInsideUpper(d: Deformer, reach: number): number {
  let inside = 0;
  for (let k = 0; k <= 40; k++) {
    for (let a = 0; a < 32; a++) {
      const q = one(d, Math.cos((a * Math.PI) / 16), Math.sin((a * Math.PI) / 16), 1 + (2.9 * k) / 40);
      if (q[2]! < -1 && Math.hypot(q[0]!, q[1]!) < reach) inside++;
    }
  }
  return inside;
}

/**
 * The hinge done naively, for the checks to be shown to fail: the same three lattices, but the lower link turned about
 * the limb's axis (the pivot through the origin) and the joint's layers k turned by theta k / n about it too.
 */
function naiveHinge(angle: number): Deformer {
  const h = createHinge(OPTIONS);
  const turn = (y: number, z: number, a: number) => [y * Math.cos(a) - z * Math.sin(a), y * Math.sin(a) + z * Math.cos(a)];
  const n = h.joint.divisions[2];
  for (const [lat, per] of [[h.joint, (k: number) => (angle * k) / n], [h.lower, () => angle]] as const) {
    const layers = lat.divisions[2] + 1;
    for (let q = 0; q < lat.restPoints.length; q += 3) {
      const [y, z] = turn(lat.restPoints[q + 1]!, lat.restPoints[q + 2]!, per((q / 3) % layers));
      lat.controlPoints[q + 1] = y!; lat.controlPoints[q + 2] = z!;
    }
  }
  const parts = [ffdDeformer(h.upper), ffdDeformer(h.joint), ffdDeformer(h.lower)];
  return {
    apply(positions, out) {
      for (let o = 0; o < positions.length; o += 3) {
        const p = positions.slice(o, o + 3);
        const z = p[2]!, part = z <= -1 ? 0 : z <= 1 ? 1 : 2;
        out.set(parts[part]!.apply(p, new Float64Array(3)), o);
      }
      return out;
    },
  };
}

describe('deform/ffd/hinge', () => {
  describe('createHinge', () => {
    it('is the identity straight, and carries the lower link rigidly by T_B (its muscle off)', () => {
      const hinge = createHinge({ ...OPTIONS, muscle: { upper: 0.3, lower: 0 } });
      expect(Array.from(hinge.apply(skin.positions, new Float64Array(skin.positions.length)))).toEqual(Array.from(skin.positions));
      hinge.setAngle(90 * deg);
      // T_B at 90 degrees about the pivot (0, -1.25, 0): (x, y, z) -> (x, -1.25 - z, y + 1.25); (0.5, 0.2, 2.5) -> (0.5, -3.75, 1.45)
      expectVecClose(one(hinge, 0.5, 0.2, 2.5), [0.5, -3.75, 1.45], 1e-12, 'in the lower lattice');
      expectVecClose(one(hinge, 0.5, 0.2, 6), [0.5, -7.25, 1.45], 1e-12, 'beyond it');
      const m = hinge.lowerTransform();
      expectVecClose([m[0]! * 0.5 + m[4]! * 0.2 + m[8]! * 6 + m[12]!, m[1]! * 0.5 + m[5]! * 0.2 + m[9]! * 6 + m[13]!, m[2]! * 0.5 + m[6]! * 0.2 + m[10]! * 6 + m[14]!],
        [0.5, -7.25, 1.45], 1e-12, 'lowerTransform');
      // the upper side beyond its lattice stays
      expect(Array.from(one(hinge, 0.5, 0.2, -6))).toEqual([0.5, 0.2, -6]);
    });

    it('bulges the links\' muscles: the skin at a link\'s middle scales by 1 + (3/8) muscle theta / pi', () => {
      // B_2^4(1/2) = 6/16 = 3/8; at 90 degrees the upper muscle 0.3 scales its middle layer by 1.15: the skin by 1 + 0.15 (3/8)
      const hinge = createHinge(OPTIONS);
      hinge.setAngle(90 * deg);
      expectVecClose(one(hinge, 1, 0, -2.5), [1.05625, 0, -2.5], 1e-12, 'upper middle');
      expectVecClose(one(hinge, 0, -1, -2.5), [0, -1.05625, -2.5], 1e-12, 'upper middle, inner side');
    });

    it('joins the links and the joint C1: one-sided derivatives across z = -w and z = w agree (seeded)', () => {
      const hinge = createHinge(OPTIONS);
      fc.assert(fc.property(uniform(1, 179), uniform(-1, 1), uniform(-1, 1), (degrees, x, y) => {
        hinge.setAngle(degrees * deg);
        for (const z of [-1, 1]) {
          const f = (s: number) => one(hinge, x, y, z + s);
          const below = oneSidedFirst(f, 0, -1e-4), above = oneSidedFirst(f, 0, 1e-4);
          expectVecClose(below, above, 1e-6, `d/dz at z = ${z}`);
          expect(maxDifference(f(-1e-12), f(1e-12))).toBeLessThan(1e-10);
        }
      }), seeded(100));
    });

    it('keeps the skin from folding far past 120 degrees: Jacobian positive, no face turned inwards, no skin inside the other link', () => {
      const hinge = createHinge(OPTIONS);
      for (const degrees of [120, 135, 150, 165, 180]) {
        hinge.setAngle(degrees * deg);
        let worst = Infinity;
        for (let k = 0; k <= 60; k++) {
          for (const r of [0, 0.5, 1]) {
            for (let a = 0; a < 12; a++) worst = Math.min(worst, jacobianDet(hinge, [r * Math.cos((a * Math.PI) / 6), r * Math.sin((a * Math.PI) / 6), -3.9 + (7.8 * k) / 60]));
          }
        }
        expect(worst, `${degrees} degrees: smallest det J`).toBeGreaterThan(0.1);
        expect(inwardFaces(hinge, skin), `${degrees} degrees: faces turned inwards`).toBe(0);
        // the upper link's skin reaches 1 + 0.3 (3/8) = 1.1125 at most
        expect(lowerInsideUpper(hinge, 1.1125), `${degrees} degrees: lower skin inside the upper link`).toBe(0);
      }
    });

    it('the same checks catch the naive hinge (pivot on the axis, joint layers turned about it) folding at 150 degrees', () => {
      const naive = naiveHinge(150 * deg);
      expect(inwardFaces(naive, skin)).toBeGreaterThan(0);
      expect(lowerInsideUpper(naive, 1)).toBeGreaterThan(0);
    });

    it('refuses bad sizes, a half-width under the radius, muscles outside [0, 1], joint divisions under 4, angles outside [0, pi]', () => {
      expectInvalidInput(() => createHinge({ ...OPTIONS, radius: 0 }), 'radius');
      expectInvalidInput(() => createHinge({ ...OPTIONS, jointLength: NaN }), 'jointLength');
      expectInvalidInput(() => createHinge({ ...OPTIONS, upperLength: -1 }), 'upperLength');
      expectInvalidInput(() => createHinge({ ...OPTIONS, halfWidth: 0.9 }), 'halfWidth');
      expectInvalidInput(() => createHinge({ ...OPTIONS, muscle: { upper: 1.5 } }), 'muscle.upper');
      expectInvalidInput(() => createHinge({ ...OPTIONS, jointDivisions: 3 }), 'jointDivisions');
      const hinge: Hinge = createHinge(OPTIONS);
      expectInvalidInput(() => hinge.setAngle(-0.1), 'radians');
      expectInvalidInput(() => hinge.setAngle(4), 'radians');
      expectInvalidInput(() => hinge.setAngle(NaN), 'radians');
      hinge.setAngle(Math.PI);
      expect(hinge.angle).toBe(Math.PI);
    });
  });
});
