/**
 * One shared invariant check, run against every curve kind (and every variant that changes
 * the construction: parameterization, closed) on a fixed sample and on seeded random input.
 * What each formulation computes is in its own file; this is what every Curve promises.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CURVE_KINDS, createCurve, InvalidInputError, type Curve, type CurveKind, type CurveSpec, type LagrangeSpec } from '../../../src/engine/index';
import { hasPolynomialSegments } from '../../../src/engine/curves/curve';
import {
  centralFirst, centralSecond, expectVecClose, grid, maxAbs, maxDifference, norm, oneSidedFirst, scaleOf, sub,
} from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { parameter, pointSet, seeded, walk, type Point3 } from '../../helpers/seeded';

interface Case {
  name: string;
  kind: CurveKind;
  interpolating: boolean;
  closed?: boolean;
  /** Fewest points the kind accepts. */
  minPoints: number;
  segments(pointCount: number): number;
  /** For interpolating kinds: the u at which the curve passes through each point. */
  throughAt?(spec: CurveSpec): number[];
  sample: CurveSpec;
  random: fc.Arbitrary<CurveSpec>;
}

const sampleOpen: Point3[] = [[0, 0, 0], [1, 2, 0.5], [3, 1, -1], [4, -1, 0], [6, 0, 2], [7, 3, 1], [9, 2, 0]];

const evenly = (spec: CurveSpec): number[] => spec.points.map((_, i) => i / (spec.points.length - 1));
const aroundLoop = (spec: CurveSpec): number[] => spec.points.map((_, i) => i / spec.points.length);

/** 3n + 1 random points, n = 1..4 (Bezier and four-point form). */
const threeNPlusOne = fc.integer({ min: 1, max: 4 }).chain((n) => pointSet({ minLength: 3 * n + 1, maxLength: 3 * n + 1 }));

/** Lagrange knots from 0 to 1 whose gaps differ by at most 3x, so the polynomial stays well conditioned. */
function knotsArb(count: number): fc.Arbitrary<number[]> {
  return fc.array(fc.double({ min: 1, max: 3, noNaN: true }), { minLength: count - 1, maxLength: count - 1 }).map((gaps) => {
    const total = gaps.reduce((a, b) => a + b, 0);
    const knots = [0];
    for (let i = 0; i < gaps.length - 1; i++) knots.push(knots[i]! + gaps[i]! / total);
    knots.push(1);
    return knots;
  });
}

const tcb = fc.oneof(fc.double({ min: -1, max: 1, noNaN: true }), fc.constant(0));

function catmullRomCase(parameterization: 'uniform' | 'centripetal' | 'chordal', closed: boolean): Case {
  return {
    name: `catmull-rom (${parameterization}${closed ? ', closed' : ''})`,
    kind: 'catmull-rom',
    interpolating: true,
    closed,
    minPoints: closed ? 3 : 2,
    segments: (count) => (closed ? count : count - 1),
    throughAt: closed ? aroundLoop : evenly,
    sample: { kind: 'catmull-rom', points: sampleOpen, parameterization, closed },
    // repeated points are allowed: the 1e-4 guard on knot gaps must keep the curve finite
    random: pointSet({ minLength: closed ? 3 : 2, maxLength: 8 }).map((points) => ({ kind: 'catmull-rom', points, parameterization, closed })),
  };
}

function kochanekBartelsCase(closed: boolean): Case {
  return {
    name: `kochanek-bartels${closed ? ' (closed)' : ''}`,
    kind: 'kochanek-bartels',
    interpolating: true,
    closed,
    minPoints: closed ? 3 : 2,
    segments: (count) => (closed ? count : count - 1),
    throughAt: closed ? aroundLoop : evenly,
    sample: { kind: 'kochanek-bartels', points: sampleOpen, tension: 0.3, continuity: [0, 0.5, -0.5, 1, -1, 0.2, 0], bias: -0.4, closed },
    random: pointSet({ minLength: closed ? 3 : 2, maxLength: 8 }).chain((points) => {
      const perKey = fc.oneof(tcb, fc.array(tcb, { minLength: points.length, maxLength: points.length }));
      return fc.record({ tension: perKey, continuity: perKey, bias: perKey })
        .map(({ tension, continuity, bias }): CurveSpec => ({ kind: 'kochanek-bartels', points, tension, continuity, bias, closed }));
    }),
  };
}

const CASES: Case[] = [
  {
    name: 'polyline', kind: 'polyline', interpolating: true, minPoints: 2,
    segments: (count) => count - 1, throughAt: evenly,
    sample: { kind: 'polyline', points: sampleOpen },
    random: pointSet({ minLength: 2, maxLength: 8 }).map((points) => ({ kind: 'polyline', points })),
  },
  {
    name: 'lagrange', kind: 'lagrange', interpolating: true, minPoints: 2,
    segments: () => 1, throughAt: evenly,
    sample: { kind: 'lagrange', points: sampleOpen.slice(0, 5) },
    // at most 5 points (degree 4) so the five-point difference stencils below are exact
    random: pointSet({ minLength: 2, maxLength: 5 }).map((points) => ({ kind: 'lagrange', points })),
  },
  {
    name: 'lagrange (knots)', kind: 'lagrange', interpolating: true, minPoints: 2,
    segments: () => 1, throughAt: (spec) => [...(spec as LagrangeSpec).knots!],
    sample: { kind: 'lagrange', points: sampleOpen.slice(0, 5), knots: [0, 0.1, 0.45, 0.7, 1] },
    random: pointSet({ minLength: 2, maxLength: 5 }).chain((points) =>
      knotsArb(points.length).map((knots): CurveSpec => ({ kind: 'lagrange', points, knots }))),
  },
  {
    name: 'hermite', kind: 'hermite', interpolating: true, minPoints: 2,
    segments: (count) => count - 1, throughAt: evenly,
    sample: { kind: 'hermite', points: sampleOpen, tangents: sampleOpen.map((_, i) => [1, -i, 0.5 * i]) },
    random: fc.integer({ min: 2, max: 8 }).chain((count) =>
      fc.tuple(pointSet({ minLength: count, maxLength: count }), pointSet({ minLength: count, maxLength: count }))
        .map(([points, tangents]): CurveSpec => ({ kind: 'hermite', points, tangents }))),
  },
  catmullRomCase('uniform', false),
  catmullRomCase('centripetal', false),
  catmullRomCase('chordal', false),
  catmullRomCase('uniform', true),
  catmullRomCase('centripetal', true),
  catmullRomCase('chordal', true),
  {
    name: 'blended-parabolas (uniform)', kind: 'blended-parabolas', interpolating: true, minPoints: 3,
    segments: (count) => count - 1, throughAt: evenly,
    sample: { kind: 'blended-parabolas', points: sampleOpen },
    random: pointSet({ minLength: 3, maxLength: 8 }).map((points) => ({ kind: 'blended-parabolas', points })),
  },
  {
    name: 'blended-parabolas (chordal)', kind: 'blended-parabolas', interpolating: true, minPoints: 3,
    segments: (count) => count - 1, throughAt: evenly,
    sample: { kind: 'blended-parabolas', points: sampleOpen, parameterization: 'chordal' },
    // chordal knots need distinct consecutive points; a walk keeps them 0.5..4 apart
    random: walk({ minLength: 3, maxLength: 8 }).map((points) => ({ kind: 'blended-parabolas', points, parameterization: 'chordal' })),
  },
  {
    name: 'bezier', kind: 'bezier', interpolating: false, minPoints: 4,
    segments: (count) => (count - 1) / 3,
    sample: { kind: 'bezier', points: sampleOpen },
    random: threeNPlusOne.map((points) => ({ kind: 'bezier', points })),
  },
  {
    name: 'b-spline', kind: 'b-spline', interpolating: false, minPoints: 4,
    segments: (count) => count - 3,
    sample: { kind: 'b-spline', points: sampleOpen },
    random: pointSet({ minLength: 4, maxLength: 9 }).map((points) => ({ kind: 'b-spline', points })),
  },
  kochanekBartelsCase(false),
  kochanekBartelsCase(true),
  {
    name: 'four-point', kind: 'four-point', interpolating: true, minPoints: 4,
    segments: (count) => (count - 1) / 3,
    // segment i passes through points 3i .. 3i+3 at v = 0, 1/3, 2/3, 1, i.e. point k at u = k / (3n)
    throughAt: evenly,
    sample: { kind: 'four-point', points: sampleOpen },
    random: threeNPlusOne.map((points) => ({ kind: 'four-point', points })),
  },
];

/** Every u at which the check evaluates: a grid through every join, the ends, and points in between. */
function sampleParameters(n: number): number[] {
  return [...grid(4 * n), 1e-9, 0.123456789, 0.5 + 1e-12, 1 - 1e-9, 1 - Number.EPSILON / 2];
}

function translate(spec: CurveSpec, offset: Point3): CurveSpec {
  const points = spec.points.map((p) => [p[0]! + offset[0], p[1]! + offset[1], p[2]! + offset[2]]);
  return { ...spec, points } as CurveSpec;
}

/** Same spec, every point and array copied, so the original can be mutated safely. */
function deepCopy(spec: CurveSpec): CurveSpec {
  return JSON.parse(JSON.stringify(spec)) as CurveSpec;
}

/** The monomial form of the arc-length code, evaluated directly: sum_k c_k v^k on segment i. */
function evaluateCoefficients(curve: Curve & { degree: number; coefficients: Float64Array }, u: number): { value: number[]; size: number } {
  const n = curve.segmentCount;
  const i = u >= 1 ? n - 1 : Math.floor(u * n);
  const v = u * n - i;
  const stride = (curve.degree + 1) * 3;
  const value = [0, 0, 0];
  let size = 0;
  for (let d = 0; d < 3; d++) {
    let sum = 0, abs = 0;
    for (let k = 0; k <= curve.degree; k++) {
      const c = curve.coefficients[i * stride + k * 3 + d]!;
      sum += c * v ** k;
      abs += Math.abs(c);
    }
    value[d] = sum;
    size = Math.max(size, abs);
  }
  return { value, size };
}

/**
 * THE shared invariant check. Everything here holds for every Curve, whatever its kind.
 * `sample` adds checks that only make sense for the hand-picked input (points in general
 * position, so an approximating curve visibly misses some of them).
 */
function checkCurveInvariants(c: Case, spec: CurveSpec, sample = false): void {
  const curve = createCurve(spec);
  const points = spec.points;
  const S = scaleOf(points);

  // identity: kind, segment count, and whether it claims to interpolate
  expect(curve.kind).toBe(c.kind);
  expect(curve.interpolating).toBe(c.interpolating);
  expect(curve.segmentCount).toBe(c.segments(points.length));
  const n = curve.segmentCount;

  // finite everywhere; the `out` argument is written and returned; without it a fresh vector
  const us = sampleParameters(n);
  const batch = curve.pointsInto(us, new Float64Array(us.length * 3));
  const out = new Float64Array(3);
  us.forEach((u, k) => {
    const p = curve.point(u);
    // plain checks rather than expect() in this inner loop: it runs ~10^5 times per file
    if (!(p instanceof Float64Array) || p.length !== 3) expect.fail(`point(${u}) is not a Float64Array(3)`);
    if (curve.point(u, out) !== out || maxDifference(out, p) !== 0) expect.fail(`point(${u}, out) must fill and return out`);
    if (curve.derivative(u, out) !== out) expect.fail(`derivative(${u}, out) must return out`);
    if (curve.secondDerivative(u, out) !== out) expect.fail(`secondDerivative(${u}, out) must return out`);
    for (const v of [...p, ...curve.derivative(u), ...curve.secondDerivative(u)]) {
      if (!Number.isFinite(v)) expect.fail(`non-finite value at u=${u}`);
    }
    // pointsInto is the batch form of point: same values (1e-14 S leaves room for a
    // reordered evaluation only; a wrong segment or v is off by ~S)
    expectVecClose(batch.subarray(3 * k, 3 * k + 3), p, 1e-14 * S, `pointsInto vs point at u=${u}`);
  });
  expect(curve.point(0.5)).not.toBe(curve.point(0.5));

  // derivatives are analytic and with respect to global u: compare with five-point
  // differences inside each segment (h = 0.02/n keeps u +- 2h inside the segment). The
  // stencils are exact for the polynomials here (degree <= 4 for the first, <= 5 for the
  // second), so only rounding remains: about 2e-14 S n for P' and 3e-12 S n^2 for P''.
  const h = 0.02 / n;
  const inside: number[] = [];
  for (let j = 0; j < n; j++) for (const v of [0.1, 0.37, 0.5, 0.63, 0.9]) inside.push((j + v) / n);
  const point = (u: number): Float64Array => curve.point(u);
  const derivative = (u: number): Float64Array => curve.derivative(u);
  const d1 = inside.map((u) => curve.derivative(u));
  const d2 = inside.map((u) => curve.secondDerivative(u));
  const D1 = Math.max(...d1.map(maxAbs));
  const D2 = Math.max(...d2.map(maxAbs));
  const tol1 = 1e-9 * (D1 + S * n);
  const tol2 = 1e-7 * (D2 + S * n * n);
  inside.forEach((u, k) => {
    expectVecClose(d1[k]!, centralFirst(point, u, h), tol1, `derivative at u=${u}`);
    expectVecClose(d2[k]!, centralSecond(point, u, h), tol2, `secondDerivative at u=${u}`);
    expectVecClose(d2[k]!, centralFirst(derivative, u, h), tol2, `secondDerivative vs derivative at u=${u}`);
  });
  // at the two ends of the domain, against one-sided stencils from inside the end segments
  expectVecClose(curve.derivative(0), oneSidedFirst(point, 0, h / 2), tol1, 'derivative at u=0');
  expectVecClose(curve.derivative(1), oneSidedFirst(point, 1, -h / 2), tol1, 'derivative at u=1');
  // the tolerance is tight enough to see a dP/dv returned for dP/du (a missing factor n):
  // that error, (1 - 1/n) max|P'|, is far above tol1 whenever the curve moves at all
  if (n > 1 && D1 > 1e-5 * S * n) expect((1 - 1 / n) * D1).toBeGreaterThan(100 * tol1);
  if (n > 1 && D2 > 1e-4 * S * n * n) expect((1 - 1 / n) * D2).toBeGreaterThan(100 * tol2);

  // interpolating curves pass through every point at its parameter
  if (c.interpolating) {
    const at = c.throughAt!(spec);
    expect(at.length).toBe(points.length);
    // 1e-11 S: rounding of the polynomial evaluation (Lagrange's Newton form included)
    at.forEach((u, i) => expectVecClose(curve.point(u), points[i]!, 1e-11 * S, `passes through points[${i}] at u=${u}`));
  }
  if (c.closed) expectVecClose(curve.point(1), curve.point(0), 1e-11 * S, 'closed curve ends where it starts');

  // moving the points moves the curve: P[points + t](u) = P[points](u) + t (knot spacing,
  // chord lengths and tangents depend on differences only). 1e-10 (S + |t|) covers the
  // rounding of divided differences of the shifted values.
  const offset: Point3 = [3.25, -7.5, 1.125];
  const moved = createCurve(translate(spec, offset));
  for (const u of us) {
    expectVecClose(moved.point(u), curve.point(u).map((x, d) => x + offset[d]!), 1e-10 * (S + 8), `translated at u=${u}`);
  }

  // the curve keeps its own copy of the input and shares no state with other curves
  const copy = deepCopy(spec);
  const own = createCurve(copy);
  const before = us.map((u) => Array.from(own.point(u)));
  for (const p of copy.points as number[][]) p.fill(1e6);
  createCurve(spec);
  createCurve(translate(spec, [100, 200, 300]));
  us.forEach((u, k) => {
    if (maxDifference(own.point(u), before[k]!) !== 0) expect.fail(`a curve changed after its input was mutated (u=${u})`);
  });

  // the polynomial segments the arc-length code integrates are the curve that point() evaluates
  if (hasPolynomialSegments(curve)) {
    expect(curve.coefficients.length).toBe(n * (curve.degree + 1) * 3);
    for (const u of us) {
      const { value, size } = evaluateCoefficients(curve, u);
      // 1e-12 of the coefficients' size: the rounding scale of a monomial evaluation
      expectVecClose(value, curve.point(u), 1e-12 * Math.max(size, S), `coefficients at u=${u}`);
    }
  }

  // an approximating curve misses some of its points: the nearest sample of a dense
  // sampling, less the most the curve can move between samples, is still far away
  if (sample && !c.interpolating) {
    const m = 400 * n;
    const dense = Array.from({ length: m + 1 }, (_, k) => curve.point(k / m));
    const speed = Math.max(...grid(m).map((u) => norm(curve.derivative(u))));
    const slack = (2 * speed) / m; // twice the largest step between samples, for safety
    const missed = points.filter((p) => Math.min(...dense.map((q) => norm(sub(q, p)))) - slack > 1e-3 * S);
    expect(missed.length).toBeGreaterThan(0);
  }
}

describe('curves', () => {
  describe('Curve invariants', () => {
    it('covers every curve kind', () => {
      expect(new Set(CASES.map((c) => c.kind))).toEqual(new Set(CURVE_KINDS));
      expect([...CURVE_KINDS].sort()).toEqual([
        'b-spline', 'bezier', 'blended-parabolas', 'catmull-rom', 'four-point',
        'hermite', 'kochanek-bartels', 'lagrange', 'polyline',
      ]);
    });

    it('only Bezier and B-spline are approximating', () => {
      for (const c of CASES) expect(createCurve(c.sample).interpolating, c.name).toBe(c.kind !== 'bezier' && c.kind !== 'b-spline');
    });

    describe.each(CASES)('$name', (c) => {
      it('holds on the sample points', () => {
        checkCurveInvariants(c, c.sample, true);
      });

      it('holds on seeded random input', () => {
        fc.assert(fc.property(c.random, (spec) => checkCurveInvariants(c, spec)), seeded());
      });
    });
  });

  describe('bad input, for every kind', () => {
    describe.each(CASES)('$name', (c) => {
      const withPoints = (points: unknown): CurveSpec => {
        const spec = { ...c.sample, points } as CurveSpec & { tangents?: unknown; knots?: unknown; tension?: unknown; continuity?: unknown };
        // keep the companion arrays the same length so only `points` is wrong
        const count = Array.isArray(points) ? points.length : 0;
        if (spec.kind === 'hermite') spec.tangents = Array.from({ length: count }, () => [1, 0, 0]);
        if (spec.kind === 'lagrange' && spec.knots) spec.knots = count > 1 ? grid(count - 1) : [0];
        if (spec.kind === 'kochanek-bartels') spec.continuity = 0;
        return spec;
      };
      const good = c.sample.points.map((p) => Array.from(p));

      it.each([
        ['NaN', NaN], ['Infinity', Infinity], ['-Infinity', -Infinity],
      ])('refuses a %s coordinate, naming the point', (_, bad) => {
        for (const [index, axis] of [[0, 0], [1, 2], [good.length - 1, 1]] as const) {
          const points = good.map((p) => [...p]);
          points[index]![axis] = bad;
          expectInvalidInput(() => createCurve(withPoints(points)), `points[${index}]`);
        }
      });

      it('refuses a point without exactly 3 coordinates', () => {
        expectInvalidInput(() => createCurve(withPoints(good.map((p, i) => (i === 2 ? p.slice(0, 2) : p)))), 'points[2]');
        expectInvalidInput(() => createCurve(withPoints(good.map((p, i) => (i === 1 ? [...p, 0] : p)))), 'points[1]');
        expectInvalidInput(() => createCurve(withPoints(good.map((p, i) => (i === 1 ? [0, '1', 2] : p)))), 'points[1]');
      });

      it(`refuses fewer than ${c.minPoints} points and a missing point list`, () => {
        expectInvalidInput(() => createCurve(withPoints(good.slice(0, c.minPoints - 1))), 'points');
        expectInvalidInput(() => createCurve(withPoints([])), 'points');
        expectInvalidInput(() => createCurve(withPoints(undefined)), 'points');
        expect(() => createCurve(withPoints(good.slice(0, c.minPoints === 2 ? 2 : 4)))).not.toThrow();
      });

      it('refuses u outside [0, 1] or not a number, in point, derivative and secondDerivative', () => {
        const curve = createCurve(c.sample);
        for (const u of [-Number.EPSILON, -1, 1 + Number.EPSILON, 2, NaN, Infinity, -Infinity]) {
          expectInvalidInput(() => curve.point(u), 'u');
          expectInvalidInput(() => curve.derivative(u), 'u');
          expectInvalidInput(() => curve.secondDerivative(u), 'u');
        }
        expectInvalidInput(() => curve.point(undefined as unknown as number), 'u');
      });

      it('puts every join and u = 1 in the segment point() does, to the bit, in any order', () => {
        const curve = createCurve(c.sample);
        const n = curve.segmentCount;
        // each join i/n, a hair either side of it, and the ends, in an order that is not sorted
        const us = Array.from({ length: n + 1 }, (_, i) => i / n).flatMap((u) => [u, Math.max(0, u - 1e-15), Math.min(1, u + 1e-15)]).reverse();
        const batch = curve.pointsInto(Float64Array.from(us), new Float64Array(us.length * 3));
        us.forEach((u, k) => expect(Array.from(batch.subarray(3 * k, 3 * k + 3)), `u = ${u}`).toEqual(Array.from(curve.point(u))));
      });

      it('refuses a bad u in pointsInto, naming its index', () => {
        const curve = createCurve(c.sample);
        const out = new Float64Array(9);
        expectInvalidInput(() => curve.pointsInto([0, 0.5, NaN], out), 'us[2]');
        expectInvalidInput(() => curve.pointsInto([1.5, 0.5, 1], out), 'us[0]');
        expectInvalidInput(() => curve.pointsInto(Float64Array.of(0, -0.25, 1), out), 'us[1]');
      });

      it('refuses an out array that is too short or not a Float64Array', () => {
        const curve = createCurve(c.sample);
        for (const method of ['point', 'derivative', 'secondDerivative'] as const) {
          expectInvalidInput(() => curve[method](0.5, new Float64Array(2)), 'out');
          expectInvalidInput(() => curve[method](0.5, [0, 0, 0] as unknown as Float64Array), 'out');
        }
        expectInvalidInput(() => curve.pointsInto([0, 0.5, 1], new Float64Array(8)), 'out');
        expectInvalidInput(() => curve.pointsInto([0, 0.5], [0, 0, 0, 0, 0, 0] as unknown as Float64Array), 'out');
        // exactly long enough (and longer) is fine, and an empty batch writes nothing
        expect(curve.point(0.5, new Float64Array(4)).length).toBe(4);
        expect(curve.pointsInto([0, 1], new Float64Array(6)).length).toBe(6);
        expect(Array.from(curve.pointsInto([], new Float64Array(2).fill(7)))).toEqual([7, 7]);
      });
    });
  });

  describe('createCurve', () => {
    it('refuses an unknown kind, naming the field kind', () => {
      expectInvalidInput(() => createCurve({ kind: 'nurbs', points: sampleOpen } as unknown as CurveSpec), 'kind');
      expectInvalidInput(() => createCurve({ kind: 'Catmull-Rom', points: sampleOpen } as unknown as CurveSpec), 'kind');
      expectInvalidInput(() => createCurve({ points: sampleOpen } as unknown as CurveSpec), 'kind');
      expectInvalidInput(() => createCurve(undefined as unknown as CurveSpec), 'kind');
      expectInvalidInput(() => createCurve(null as unknown as CurveSpec), 'kind');
    });

    it('throws an Error subclass with its name and field, so callers can catch it by type', () => {
      const error = expectInvalidInput(() => createCurve({ kind: 'polyline', points: [[0, 0, 0]] }), 'points');
      expect(error).toBeInstanceOf(Error);
      expect(error.name).toBe('InvalidInputError');
      expect(error).toBeInstanceOf(InvalidInputError);
    });

    it('builds equal curves from equal specs', () => {
      fc.assert(fc.property(fc.constantFrom(...CASES), parameter, (c, u) => {
        expect(maxDifference(createCurve(c.sample).point(u), createCurve(deepCopy(c.sample)).point(u))).toBe(0);
      }), seeded(50));
    });
  });
});

describe('curves (overflow)', () => {
  describe('createCurve', () => {
    it('refuses finite points whose curve overflows, rather than returning Infinity later', () => {
      // P1 - P0 = 2e308 overflows: every formulation's coefficients would be infinite
      for (const kind of ['polyline', 'catmull-rom', 'b-spline', 'lagrange'] as const) {
        const points = [[-1e308, 0, 0], [1e308, 0, 0], [-1e308, 1, 0], [1e308, 1, 0]];
        expectInvalidInput(() => createCurve({ kind, points } as CurveSpec), 'points');
      }
    });
  });
});
