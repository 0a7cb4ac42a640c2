import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createGlobalDeformation, InvalidInputError, type GlobalDeformation } from '../../../src/engine/index';
import { cross, expectVecClose, maxDifference, norm } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { dot, uniform } from './meshes';

type Step = GlobalDeformation;
const taper = (zMin: number, zMax: number, scaleMin: number, scaleMax: number): Step => ({ kind: 'taper', zMin, zMax, scaleMin, scaleMax });
const twist = (zMin: number, zMax: number, angleMin: number, angleMax: number): Step => ({ kind: 'twist', zMin, zMax, angleMin, angleMax });
const bend = (yMin: number, yMax: number, y0: number, rate: number): Step => ({ kind: 'bend', yMin, yMax, y0, rate });

/** The deformation of one point. */
function at(steps: Step[], p: ArrayLike<number>): number[] {
  return Array.from(createGlobalDeformation(steps).apply(Float64Array.from(p), new Float64Array(3)));
}
function normalAt(steps: Step[], p: ArrayLike<number>, n: ArrayLike<number>): number[] {
  return Array.from(createGlobalDeformation(steps).applyToNormals(Float64Array.from(p), Float64Array.from(n), new Float64Array(3)));
}
const unit = (v: number[]): number[] => v.map((c) => c / norm(v));

const num = uniform;
/** A taper whose scale keeps one sign and stays >= 0.2 in size (its Jacobian never singular). */
const taperArb = fc.record({ zMin: num(-2, 0), span: num(0.5, 4), a: num(0.2, 2), b: num(0.2, 2), sign: fc.constantFrom(1, -1) })
  .map(({ zMin, span, a, b, sign }) => taper(zMin, zMin + span, sign * a, sign * b));
const twistArb = fc.record({ zMin: num(-2, 0), span: num(0.5, 4), a: num(-4, 4), b: num(-4, 4) }).map(({ zMin, span, a, b }) => twist(zMin, zMin + span, a, b));
/** A bend of up to a full turn over [yMin, yMax], either way. */
const bendArb = fc.record({ yMin: num(-2, 0), span: num(0.5, 3), at: num(0, 1), turn: num(-1, 1) })
  .map(({ yMin, span, at: t, turn }) => bend(yMin, yMin + span, yMin + t * span, (turn * 2 * Math.PI) / span));
const stepsArb = fc.array(fc.oneof(taperArb, twistArb, bendArb), { minLength: 1, maxLength: 4 });
const pointArb = fc.tuple(num(-2, 2), num(-2, 2), num(-2, 3));
const directionArb = fc.tuple(num(-1, 1), num(-1, 1), num(-1, 1)).filter((v) => norm(v) > 0.2);

describe('deform/global', () => {
  describe('createGlobalDeformation: taper', () => {
    it('scales x and y by r(z), linear between zMin and zMax, constant beyond', () => {
      // r from 1 at z = 0 to 0.5 at z = 2: r(1) = 0.75
      const t = [taper(0, 2, 1, 0.5)];
      expectVecClose(at(t, [2, 4, 1]), [1.5, 3, 1], 1e-15, 'z = 1');
      expectVecClose(at(t, [2, 4, 3]), [1, 2, 3], 0, 'z = 3: r(zMax)');
      expectVecClose(at(t, [2, 4, -1]), [2, 4, -1], 0, 'z = -1: r(zMin)');
    });

    it('turns a cylinder into a cone whose normal leans by the slope: (1, 0, -r\') unit', () => {
      // r(z) = 1 - z/4 on [0, 2]: the cylinder x^2 + y^2 = 1 becomes a cone of slope 1/4; at (1, 0, 1)
      // J^-T (1, 0, 0) = (1/r, 0, -r' x / r), along (1, 0, 0.25)
      expectVecClose(normalAt([taper(0, 2, 1, 0.5)], [1, 0, 1], [1, 0, 0]), unit([1, 0, 0.25]), 1e-15, 'cone normal');
    });
  });

  describe('createGlobalDeformation: twist', () => {
    it('turns right-handed about z by theta(z): pi/2 maps (1, 0, z) to (0, 1, z)', () => {
      const t = [twist(0, 1, 0, Math.PI / 2)];
      expectVecClose(at(t, [1, 0, 1]), [0, 1, 1], 1e-16, 'z = zMax');
      expectVecClose(at(t, [1, 0, 5]), [0, 1, 5], 1e-16, 'beyond zMax');
      expectVecClose(at(t, [1, 0, 0.5]), [Math.SQRT1_2, Math.SQRT1_2, 0.5], 2.3e-16, 'halfway: pi/4');
      expectVecClose(at(t, [2, 3, -1]), [2, 3, -1], 0, 'below zMin: angleMin = 0');
    });

    it('keeps a round cylinder round (radial normals) and bends the normal of a plane by theta\'', () => {
      // theta' = pi/2 per unit of z. On the cylinder, y' n'x - x' n'y = 0: the normal stays radial.
      const t = [twist(0, 1, 0, Math.PI / 2)];
      const c = Math.SQRT1_2;
      expectVecClose(normalAt(t, [1, 0, 0.5], [1, 0, 0]), [c, c, 0], 1e-15, 'radial');
      // the plane x = 1 at (1, 1, 0.5): n' = (cos, sin, theta' ((s + c) c - (c - s) s)) = (c, c, pi/2) made unit
      expectVecClose(normalAt(t, [1, 1, 0.5], [1, 0, 0]), unit([c, c, Math.PI / 2]), 1e-15, 'plane');
    });
  });

  describe('createGlobalDeformation: bend', () => {
    const R = 2, b = [bend(0, Math.PI, 0, 1 / R)];

    it('wraps the y axis onto the circle of radius R = 1/rate about (y0, R), rigid beyond', () => {
      // y = pi: theta = pi/2, y' = -sin(z - R) + y0 = 2, z' = cos (z - R) + R = 2
      expectVecClose(at(b, [0, Math.PI, 0]), [0, 2, 2], 1e-15, 'quarter turn');
      // theta = pi/4: (R sin, R (1 - cos)); x is kept
      expectVecClose(at(b, [5, Math.PI / 2, 0]), [5, Math.SQRT2, 2 - Math.SQRT2], 1e-15, 'eighth turn');
      // beyond yMax it carries on along the tangent at the end of the arc (+z there)
      expectVecClose(at(b, [0, Math.PI + 1, 0]), [0, 2, 3], 1e-15, 'beyond yMax');
      expectVecClose(at(b, [0, -1, 0.5]), [0, -1, 0.5], 0, 'below yMin: theta = 0');
      // rate 0 is the identity, and so is a rate too small for 1/rate (its bend is below rounding)
      expect(at([bend(0, 1, 0.5, 0)], [1, 2, 3])).toEqual([1, 2, 3]);
      expect(at([bend(0, 1, 0.5, -6e-323)], [1, 0.7, 3])).toEqual([1, 0.7, 3]);
      // a small rate loses nothing: y' - y0 = R sin(theta) and z' = R (1 - cos theta) ~ rate y^2 / 2
      const small = at([bend(0, 1, 0, 1e-12)], [0, 1, 0]);
      expect(small[1]).toBe(1);
      expect(Math.abs(small[2]! / 5e-13 - 1)).toBeLessThan(1e-12);
    });

    it('keeps the length of the centre line and scales a line at height z by 1 - rate z (measured)', () => {
      // chords of 20000 steps along y from yMin to yMax; a chord of a circle falls short of its arc by
      // about L h^2 / (24 R^2) in all, ~3e-9 here
      const count = 20000, line = new Float64Array(3 * (count + 1));
      for (const z of [0, 0.5, -1]) {
        for (let k = 0; k <= count; k++) line.set([0.3, (Math.PI * k) / count, z], 3 * k);
        const out = createGlobalDeformation(b).apply(line, new Float64Array(line.length));
        let length = 0;
        for (let k = 0; k < count; k++) length += Math.hypot(out[3 * k + 3]! - out[3 * k]!, out[3 * k + 4]! - out[3 * k + 1]!, out[3 * k + 5]! - out[3 * k + 2]!);
        expect(Math.abs(length / (Math.PI * (1 - z / R)) - 1), `z = ${z}`).toBeLessThan(1e-8);
      }
    });

    it('moves the parts beyond [yMin, yMax] rigidly: distances between their points kept (seeded)', () => {
      fc.assert(fc.property(bendArb, fc.constantFrom('above', 'below'), pointArb, pointArb, (step, side, p, q) => {
        const shift = side === 'above' ? step.kind === 'bend' && step.yMax : step.kind === 'bend' && step.yMin;
        const place = (v: number[]) => [v[0]!, (shift as number) + (side === 'above' ? 1 : -1) * (Math.abs(v[1]!) + 1e-6), v[2]!];
        const a = place(p), c = place(q);
        const da = at([step], a), dc = at([step], c);
        expect(Math.abs(Math.hypot(da[0]! - dc[0]!, da[1]! - dc[1]!, da[2]! - dc[2]!) - Math.hypot(a[0]! - c[0]!, a[1]! - c[1]!, a[2]! - c[2]!)))
          .toBeLessThan(1e-13);
      }), seeded());
    });

    it('bends the other way for a negative rate, towards -z', () => {
      expectVecClose(at([bend(0, Math.PI, 0, -1 / R)], [0, Math.PI, 0]), [0, 2, -2], 1e-15, 'quarter turn down');
    });
  });

  describe('createGlobalDeformation: compound', () => {
    it('applies the steps in the order given: one step, then the next on its result', () => {
      fc.assert(fc.property(stepsArb, pointArb, (steps, p) => {
        let q: Float64Array = Float64Array.from(p);
        for (const s of steps) q = createGlobalDeformation([s]).apply(q, new Float64Array(3));
        expect(Array.from(createGlobalDeformation(steps).apply(Float64Array.from(p), new Float64Array(3)))).toEqual(Array.from(q));
      }), seeded());
      // and the order matters: a twist then a bend is not a bend then a twist
      const tw = twist(0, 1, 0, 1), bd = bend(-1, 1, 0, 1);
      expect(maxDifference(at([tw, bd], [1, 0.5, 0.5]), at([bd, tw], [1, 0.5, 0.5]))).toBeGreaterThan(0.1);
    });

    it('leaves out identity steps and is the identity with none', () => {
      const d = createGlobalDeformation([taper(0, 1, 1, 1), twist(0, 1, 0, 0), bend(0, 1, 0, 0)]);
      const p = Float64Array.of(1, 2, 3, -4, 5, 0.5);
      expect(Array.from(d.apply(p, new Float64Array(6)))).toEqual(Array.from(p));
      expect(d.steps).toHaveLength(3);
      expect(Array.from(createGlobalDeformation([]).apply(p, new Float64Array(6)))).toEqual(Array.from(p));
    });

    it('copies its steps: changing them afterwards changes nothing', () => {
      const steps = [twist(0, 1, 0, Math.PI / 2)];
      const d = createGlobalDeformation(steps);
      (steps[0] as { angleMax: number }).angleMax = 0;
      expectVecClose(d.apply(Float64Array.of(1, 0, 1), new Float64Array(3)), [0, 1, 1], 1e-16, 'still a quarter turn');
      expect(Object.isFrozen(d.steps[0])).toBe(true);
    });
  });

  describe('applyToNormals', () => {
    it('carries a surface normal to one perpendicular to the deformed tangents, on the outside (seeded)', () => {
      // tangents t1, t2 at p, n = t1 x t2; the deformed tangents J t by central differences (h = 1e-5:
      // truncation ~h^2, rounding ~1e-16 / h, both far below 1e-7). J n . J^-T n = n . n > 0: the side.
      const h = 1e-5;
      fc.assert(fc.property(stepsArb, pointArb, directionArb, directionArb, (steps, p, t1, t2) => {
        const n = cross(t1, t2);
        fc.pre(norm(n) > 0.05);
        // keep away from the kinks at zMin, zMax, yMin, yMax, where the difference would straddle two pieces
        let q: Float64Array = Float64Array.from(p);
        for (const s of steps) {
          const [v, lo, hi] = s.kind === 'bend' ? [q[1]!, s.yMin, s.yMax] : [q[2]!, s.zMin, s.zMax];
          fc.pre(Math.abs(v - lo) > 1e-3 && Math.abs(v - hi) > 1e-3);
          q = createGlobalDeformation([s]).apply(q, new Float64Array(3));
        }
        const d = createGlobalDeformation(steps);
        let normal: Float64Array;
        try {
          normal = d.applyToNormals(Float64Array.from(p), Float64Array.from(n), new Float64Array(3));
        } catch (e) {
          // only where J is singular (a bend's axis crossed); the refusal is tested below
          expect(e).toBeInstanceOf(InvalidInputError);
          fc.pre(false);
          return;
        }
        const f = (v: number[]) => d.apply(Float64Array.from(v), new Float64Array(3));
        const image = (t: number[]) => {
          const a = f(p.map((c, k) => c + h * t[k]!)), b2 = f(p.map((c, k) => c - h * t[k]!));
          return [0, 1, 2].map((k) => (a[k]! - b2[k]!) / (2 * h));
        };
        expect(Math.abs(norm(normal) - 1)).toBeLessThan(1e-15);
        for (const t of [t1, t2]) {
          const jt = image(t);
          expect(Math.abs(dot(normal, jt)) / norm(jt)).toBeLessThan(1e-7);
        }
        expect(dot(normal, image(unit(n)))).toBeGreaterThan(0);
      }), seeded(300));
    });

    it('keeps a zero normal zero and may write over its input', () => {
      const d = createGlobalDeformation([taper(0, 1, 1, 2), twist(0, 1, 0, 1), bend(-1, 1, 0, 0.5)]);
      const p = Float64Array.of(0.5, 0.2, 0.3, 1, 1, 1), n = Float64Array.of(0, 0, 0, 0.6, 0, 0.8);
      const separate = d.applyToNormals(p, n, new Float64Array(6));
      expect(Array.from(separate.subarray(0, 3))).toEqual([0, 0, 0]);
      expect(d.applyToNormals(p, n, n)).toBe(n);
      expect(Array.from(n)).toEqual(Array.from(separate));
    });

    it('refuses normals where J is singular: a taper scale of 0, a point on a bend\'s axis z = 1/rate', () => {
      // positions still go (x and y collapse onto the axis), normals are refused with the step's index
      const t = createGlobalDeformation([taper(0, 1, 0, 1)]);
      expect(Array.from(t.apply(Float64Array.of(3, 4, -1), new Float64Array(3)))).toEqual([0, 0, -1]);
      expect(expectInvalidInput(() => t.applyToNormals(Float64Array.of(3, 4, -1), Float64Array.of(1, 0, 0), new Float64Array(3)), 'steps[0]').details.index).toBe(0);
      // the bend is the second step given (the identity taper before it is left out of the loop)
      const bd = createGlobalDeformation([taper(0, 1, 1, 1), bend(-1, 1, 0, 0.5)]);
      const e = expectInvalidInput(() => bd.applyToNormals(Float64Array.of(0, 0, 0, 0, 0.1, 2), Float64Array.of(0, 0, 1, 0, 0, 1), new Float64Array(6)), 'steps[1]');
      expect(e.details.index).toBe(1);
      expect(() => bd.applyToNormals(Float64Array.of(0, 0.1, 1.9), Float64Array.of(0, 0, 1), new Float64Array(3))).not.toThrow();
    });
  });

  describe('applyWithNormals', () => {
    it('gives what apply and applyToNormals give, in one pass (seeded)', () => {
      fc.assert(fc.property(stepsArb, fc.array(pointArb, { minLength: 1, maxLength: 10 }), (steps, ps) => {
        const d = createGlobalDeformation(steps);
        const p = Float64Array.from(ps.flat()), n = Float64Array.from(ps.flat().map((v, k) => v + k));
        let normals: Float64Array;
        try { normals = d.applyToNormals(p, n, new Float64Array(p.length)); } catch { fc.pre(false); return; }
        const outP = new Float64Array(p.length), outN = new Float64Array(p.length);
        d.applyWithNormals(p, n, outP, outN);
        expect(Array.from(outP)).toEqual(Array.from(d.apply(p, new Float64Array(p.length))));
        expect(Array.from(outN)).toEqual(Array.from(normals));
      }), seeded());
    });

    it('refuses one array for both outputs and normals of another length', () => {
      const d = createGlobalDeformation([twist(0, 1, 0, 1)]);
      const p = new Float64Array(6), out = new Float64Array(6);
      expectInvalidInput(() => d.applyWithNormals(p, new Float64Array(6), out, out), 'outNormals');
      expectInvalidInput(() => d.applyWithNormals(p, new Float64Array(3), out, new Float64Array(6)), 'normals');
      expectInvalidInput(() => d.applyWithNormals(p, new Float64Array(6), new Float64Array(3), new Float64Array(6)), 'outPositions');
    });
  });

  describe('refusals', () => {
    it('refuses bad steps, naming the step and its field', () => {
      expectInvalidInput(() => createGlobalDeformation([taper(1, 1, 1, 2)]), 'steps[0].zMax');
      expectInvalidInput(() => createGlobalDeformation([twist(0, 1, 0, 1), twist(2, 1, 0, 1)]), 'steps[1].zMax');
      expectInvalidInput(() => createGlobalDeformation([taper(0, 1, NaN, 2)]), 'steps[0].scaleMin');
      expectInvalidInput(() => createGlobalDeformation([twist(0, 1, 0, Infinity)]), 'steps[0].angleMax');
      expectInvalidInput(() => createGlobalDeformation([bend(0, 0, 0, 1)]), 'steps[0].yMax');
      expectInvalidInput(() => createGlobalDeformation([bend(0, 1, NaN, 1)]), 'steps[0].y0');
      expectInvalidInput(() => createGlobalDeformation([{ kind: 'squash' } as unknown as Step]), 'steps[0].kind');
      expectInvalidInput(() => createGlobalDeformation([null as unknown as Step]), 'steps[0]');
      expectInvalidInput(() => createGlobalDeformation({} as unknown as Step[]), 'steps');
    });

    it('refuses a bend past a full turn over [yMin, yMax]; a full turn exactly is allowed', () => {
      expect(() => createGlobalDeformation([bend(0, 2, 1, Math.PI)])).not.toThrow();        // 2 pi exactly
      expect(() => createGlobalDeformation([bend(0, 2, 1, -Math.PI)])).not.toThrow();
      expectInvalidInput(() => createGlobalDeformation([bend(0, 2, 1, Math.PI * 1.0000001)]), 'steps[0].rate');
      expectInvalidInput(() => createGlobalDeformation([bend(0, 2, 1, -4)]), 'steps[0].rate');
    });

    it('refuses positions that are not finite and an out of another length', () => {
      const d = createGlobalDeformation([twist(0, 1, 0, 1)]);
      expectInvalidInput(() => d.apply(Float64Array.of(0, NaN, 0), new Float64Array(3)), 'positions');
      expectInvalidInput(() => d.apply(Float64Array.of(0, 1), new Float64Array(2)), 'positions');
      expectInvalidInput(() => d.apply(new Float64Array(3), new Float64Array(6)), 'out');
      expectInvalidInput(() => d.applyToNormals(new Float64Array(3), Float64Array.of(0, 0, Infinity), new Float64Array(3)), 'normals');
    });
  });
});
