/**
 * One shared invariant check, run against every Deformer (each technique behind the one
 * interface, and a stack of them): the identity at rest, out === in giving what a separate
 * out gives, finite output for any valid input, the input left alone, and bad input refused
 * with the field named. What each technique computes is in its own file.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  applyStack, createCylindricalLattice, createGlobalDeformation, createGrid2D, createLattice, createWarp, cylindricalFfdDeformer,
  createFfdHierarchy, createHinge, ffdDeformer, grid2DDeformer, joinLattices, polylineDeformer, warpDeformer, type Deformer, type GlobalDeformation,
} from '../../../src/engine/index';
import { maxAbs, maxDifference } from '../../helpers/numeric';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { gridMesh, uniform } from './meshes';

interface Case {
  name: string;
  /** The deformer with its parameters at rest: it must give its input back. */
  atRest(): Deformer;
  /** The deformer with random valid parameters. */
  moved: fc.Arbitrary<Deformer>;
  /** Positions it accepts (3 numbers a vertex). */
  positions: fc.Arbitrary<Float64Array>;
}

const coordinates = (count: fc.Arbitrary<number>, bound: number) => count.chain((n) =>
  fc.array(uniform(-bound, bound), { minLength: 3 * n, maxLength: 3 * n }).map((xs) => Float64Array.from(xs)));
const anyPositions = coordinates(fc.integer({ min: 1, max: 40 }), 4);
const jitter = (values: Float64Array, size: number) =>
  fc.array(uniform(-size, size), { minLength: values.length, maxLength: values.length }).map((js) => values.map((v, k) => v + js[k]!));

const warpMesh = gridMesh(6, 6);
const warp = createWarp(warpMesh, [24, 3], { edges: 3, power: 1 });
const grid = createGrid2D({ origin: [-3, -3], size: [6, 6], divisions: [3, 3] });
const restPolyline = Float64Array.of(-3, 0, 0, 0, 3, 1);

// FFD lattices over part of the positions' range [-4, 4]^3 (so some points are inside, some out)
const skewLattice = (divisions: [number, number, number]) =>
  createLattice({ origin: [-3, -2.5, -3], axes: [[5, 0.5, 0], [1, 5, 0], [0.5, 0.5, 6]], divisions });
const cylinder = () => createCylindricalLattice({ origin: [0.5, 0, -3], axis: [0, 0.5, 6], reference: [1, 0, 0], radius: 3, divisions: [2, 6, 3] });
/** Two lattices side by side along x, sharing the face x = 0; b's step across it (3 / 2) 1.5 times a's (3 / 3). */
const joinedPair = () => [
  createLattice({ origin: [-3, -3, -3], axes: [[3, 0, 0], [0, 6, 0], [0, 1, 6]], divisions: [3, 2, 2] }),
  createLattice({ origin: [0, -3, -3], axes: [[3, 0, 0], [0, 6, 0], [0, 1, 6]], divisions: [2, 2, 2] }),
] as const;
/** A box inside the skew lattice, half (size 2) or a quarter (size 1) of it, degrees 4, 3, 2. */
const innerLattice = (size: number) => createLattice({ origin: [-size, -size, -size], axes: [[size * 1.5, 0, 0], [0, size * 1.5, 0], [0, 0, size * 1.5]], divisions: [4, 3, 2] });
/** A deformer on a fresh lattice whose control points are the jittered rest points. */
function movedLattice<L extends { restPoints: Float64Array; controlPoints: Float64Array }>(make: () => L, size: number, deformer: (l: L) => Deformer) {
  const template = make();
  return jitter(template.restPoints, size).map((points) => {
    const lattice = make();
    lattice.controlPoints.set(points);
    return deformer(lattice);
  });
}

const globalAtRest = (kinds: Array<'taper' | 'twist' | 'bend'>): GlobalDeformation[] => kinds.map((kind) =>
  kind === 'taper' ? { kind, zMin: -1, zMax: 2, scaleMin: 1, scaleMax: 1 }
    : kind === 'twist' ? { kind, zMin: -1, zMax: 2, angleMin: 0, angleMax: 0 }
      : { kind, yMin: -2, yMax: 2, y0: 0, rate: 0 });
/** Random steps of the given kinds: a bend of at most 1.2 x 5 < 2 pi over its range, a taper from a positive scale through 0 to a negative one. */
const globalMoved = (kinds: Array<'taper' | 'twist' | 'bend'>): fc.Arbitrary<GlobalDeformation[]> => fc.tuple(...kinds.map((kind) =>
  kind === 'taper' ? fc.record({ kind: fc.constant(kind), zMin: uniform(-2, 0), zMax: uniform(0.5, 3), scaleMin: uniform(0.2, 2), scaleMax: uniform(-2, -0.2) })
    : kind === 'twist' ? fc.record({ kind: fc.constant(kind), zMin: uniform(-2, 0), zMax: uniform(0.5, 3), angleMin: uniform(-7, 7), angleMax: uniform(-7, 7) })
      : fc.record({ kind: fc.constant(kind), yMin: uniform(-3, -1), yMax: uniform(0, 2), y0: uniform(-1, 0), rate: uniform(-1.2, 1.2) }),
) as fc.Arbitrary<GlobalDeformation>[]);

function globalCase(kinds: Array<'taper' | 'twist' | 'bend'>): Case {
  return {
    name: `global (${kinds.join(' + ')})`,
    atRest: () => createGlobalDeformation(globalAtRest(kinds)),
    moved: globalMoved(kinds).map((steps) => createGlobalDeformation(steps)),
    positions: anyPositions,
  };
}

const CASES: Case[] = [
  {
    name: 'warp',
    atRest: () => warpDeformer(warp, [0, 0, 0]),
    moved: fc.tuple(uniform(-3, 3), uniform(-3, 3), uniform(-3, 3)).map((d) => warpDeformer(warp, d)),
    positions: jitter(warpMesh.positions, 0.4),
  },
  {
    name: 'grid2D (x, y; z kept)',
    atRest: () => grid2DDeformer(grid, grid.restPoints.slice()),
    moved: jitter(grid.restPoints, 0.9).map((points) => grid2DDeformer(grid, points)),
    positions: anyPositions,
  },
  {
    name: 'polyline (x, y; z kept)',
    atRest: () => polylineDeformer(restPolyline, restPolyline.slice()),
    moved: jitter(restPolyline, 0.8).map((moved) => polylineDeformer(restPolyline, moved)),
    positions: anyPositions,
  },
  globalCase(['taper']),
  globalCase(['twist']),
  globalCase(['bend']),
  globalCase(['taper', 'twist', 'bend']),
  globalCase(['bend', 'twist', 'taper', 'bend']),
  {
    name: 'ffd (4 x 4 x 4 points, skew axes)',
    atRest: () => ffdDeformer(skewLattice([3, 3, 3])),
    moved: movedLattice(() => skewLattice([3, 3, 3]), 1, ffdDeformer),
    positions: anyPositions,
  },
  {
    name: 'ffd (degrees 1, 4, 2)',
    atRest: () => ffdDeformer(skewLattice([1, 4, 2])),
    moved: movedLattice(() => skewLattice([1, 4, 2]), 1, ffdDeformer),
    positions: anyPositions,
  },
  {
    name: 'cylindrical ffd',
    atRest: () => cylindricalFfdDeformer(cylinder()),
    moved: movedLattice(cylinder, 1, cylindricalFfdDeformer),
    positions: anyPositions,
  },
  {
    name: 'joined lattices (C1)',
    atRest: () => { const [a, b] = joinedPair(); return joinLattices(a, b, { faceA: 's1', faceB: 's0', continuity: 'C1' }); },
    moved: jitter(joinedPair()[0].restPoints, 1).map((points) => {
      const [a, b] = joinedPair();
      const join = joinLattices(a, b, { faceA: 's1', faceB: 's0', continuity: 'C1' });
      a.controlPoints.set(points);
      join.enforce('a');
      return join;
    }),
    positions: anyPositions,
  },
  {
    name: 'hierarchy (parent, child, grandchild)',
    atRest: () => createFfdHierarchy({ lattice: skewLattice([2, 2, 3]), children: [{ lattice: innerLattice(2), children: [{ lattice: innerLattice(1) }] }] }),
    moved: fc.tuple(jitter(skewLattice([2, 2, 3]).restPoints, 1), jitter(innerLattice(2).restPoints, 0.5), jitter(innerLattice(1).restPoints, 0.3))
      .map(([p, c, g]) => {
        const lattices = [skewLattice([2, 2, 3]), innerLattice(2), innerLattice(1)];
        lattices[0]!.controlPoints.set(p); lattices[1]!.controlPoints.set(c); lattices[2]!.controlPoints.set(g);
        return createFfdHierarchy({ lattice: lattices[0]!, children: [{ lattice: lattices[1]!, children: [{ lattice: lattices[2]! }] }] });
      }),
    positions: anyPositions,
  },
  {
    name: 'exo-muscular hinge',
    atRest: () => createHinge({ radius: 1, upperLength: 2, lowerLength: 2, jointLength: 2 }),
    moved: uniform(0, Math.PI).map((angle) => {
      const hinge = createHinge({ radius: 1, upperLength: 2, lowerLength: 2, jointLength: 2 });
      hinge.setAngle(angle);
      return hinge;
    }),
    positions: anyPositions,
  },
  {
    name: 'stack (ffd, cylindrical ffd, global bend)',
    atRest: () => {
      const stack = [ffdDeformer(skewLattice([2, 3, 2])), cylindricalFfdDeformer(cylinder()), createGlobalDeformation(globalAtRest(['bend']))];
      return { apply: (p, out) => applyStack(stack, p, out) };
    },
    moved: fc.tuple(movedLattice(() => skewLattice([2, 3, 2]), 1, ffdDeformer), movedLattice(cylinder, 1, cylindricalFfdDeformer), globalMoved(['bend']))
      .map(([a, b, steps]) => {
        const stack = [a, b, createGlobalDeformation(steps)];
        return { apply: (p: Float64Array, out: Float64Array) => applyStack(stack, p, out) };
      }),
    positions: anyPositions,
  },
  {
    name: 'stack (grid2D, global, polyline)',
    atRest: () => {
      const stack = [grid2DDeformer(grid, grid.restPoints.slice()), createGlobalDeformation(globalAtRest(['taper', 'bend'])),
        polylineDeformer(restPolyline, restPolyline.slice())];
      return { apply: (p, out) => applyStack(stack, p, out) };
    },
    moved: fc.tuple(jitter(grid.restPoints, 0.9), globalMoved(['taper', 'bend']), jitter(restPolyline, 0.8)).map(([g, steps, moved]) => {
      const stack = [grid2DDeformer(grid, g), createGlobalDeformation(steps), polylineDeformer(restPolyline, moved)];
      return { apply: (p: Float64Array, out: Float64Array) => applyStack(stack, p, out) };
    }),
    positions: anyPositions,
  },
];

describe('deform (one invariant check over every Deformer)', () => {
  for (const c of CASES) {
    describe(c.name, () => {
      it('is the identity with its parameters at rest (seeded)', () => {
        const d = c.atRest();
        fc.assert(fc.property(c.positions, (p) => {
          const out = d.apply(p, new Float64Array(p.length));
          expect(maxDifference(out, p)).toBeLessThanOrEqual(1e-14 * Math.max(1, maxAbs(p)) * 8);
        }), seeded(100));
      });

      it('gives the same with out === positions as with a separate out, and leaves its input alone (seeded)', () => {
        fc.assert(fc.property(c.moved, c.positions, (d, p) => {
          const input = p.slice();
          const separate = d.apply(p, new Float64Array(p.length));
          expect(Array.from(p)).toEqual(Array.from(input));
          expect(Array.from(d.apply(p, new Float64Array(p.length)))).toEqual(Array.from(separate));
          expect(d.apply(p, p)).toBe(p);
          expect(Array.from(p)).toEqual(Array.from(separate));
        }), seeded(100));
      });

      it('gives finite positions for any valid input (seeded)', () => {
        fc.assert(fc.property(c.moved, c.positions, (d, p) => {
          const out = d.apply(p, new Float64Array(p.length));
          for (let k = 0; k < out.length; k++) expect(Number.isFinite(out[k]!)).toBe(true);
        }), seeded(100));
      });

      it('refuses positions that are not finite or not 3 a vertex, and an out of another length', () => {
        const d = fc.sample(c.moved, { seed: 1, numRuns: 1 })[0]!;
        const p = fc.sample(c.positions, { seed: 1, numRuns: 1 })[0]!;
        const withNaN = p.slice();
        withNaN[1] = NaN;
        expectInvalidInput(() => d.apply(withNaN, new Float64Array(p.length)), 'positions');
        const withInfinity = p.slice();
        withInfinity[p.length - 1] = -Infinity;
        expectInvalidInput(() => d.apply(withInfinity, new Float64Array(p.length)), 'positions');
        expectInvalidInput(() => d.apply(p.subarray(0, p.length - 1), new Float64Array(p.length - 1)), 'positions');
        expectInvalidInput(() => d.apply(Array.from(p) as unknown as Float64Array, new Float64Array(p.length)), 'positions');
        expectInvalidInput(() => d.apply(p, new Float64Array(p.length + 3)), 'out');
      });
    });
  }
});
