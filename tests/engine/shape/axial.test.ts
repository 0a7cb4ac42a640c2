import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { axialResample, interpolateVertices } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { bentTube, cPrism, distanceToSurface, lathe, torus } from './meshes';

const at = (m: { positions: Float64Array }, v: number) => [m.positions[3 * v]!, m.positions[3 * v + 1]!, m.positions[3 * v + 2]!];

describe('shape/axial', () => {
  describe('axialResample', () => {
    it("puts a cylinder's slices on their planes at the radius (rays along the cylinder's vertex lines)", () => {
      // radius 0.75, 24 sides from +x: rays 2 pi j / 12 run through every other vertex line
      const cylinder = lathe([0, 1, 2], [0.75, 0.75, 0.75], 24, { caps: true });
      const out = axialResample(cylinder, { axis: [[0, 0, 0.25], [0, 0, 1.75]], orientation: [1, 0, 0.3], slices: 5, rays: 12 });
      expect(out.positions.length).toBe(3 * 5 * 12);
      for (let k = 0; k < 5; k++) for (let j = 0; j < 12; j++) {
        const [x, y, z] = at(out, k * 12 + j);
        // slice k at z = 0.25 + 1.5 k / 4; ray j at (0.75 cos(2 pi j / 12), 0.75 sin(2 pi j / 12)) (orientation made +x)
        expect(Math.abs(z! - (0.25 + (1.5 * k) / 4))).toBeLessThan(1e-12);
        expect(Math.abs(x! - 0.75 * Math.cos((2 * Math.PI * j) / 12))).toBeLessThan(1e-12);
        expect(Math.abs(y! - 0.75 * Math.sin((2 * Math.PI * j) / 12))).toBeLessThan(1e-12);
      }
    });

    it("takes the chapter's default direction when no orientation is given: the coordinate axis least along the axis", () => {
      const cylinder = lathe([0, 2], [1, 1], 16);
      // axis along z: x is least along it (ties x, y: x first), so ray 0 points along +x
      const out = axialResample(cylinder, { axis: [[0, 0, 0.5], [0, 0, 1.5]], slices: 2, rays: 4 });
      expect(Array.from(out.positions.subarray(0, 3)).map((v) => Number(v.toFixed(12)))).toEqual([1, 0, 0.5]);
      // a tilted axis (0.1, 0.2, 1): x's component is the least, and ray 0 is +x made perpendicular to the axis,
      // x - (x . t) t / |t|^2 = (1 - 0.01 / 1.05, -0.02 / 1.05, -0.1 / 1.05): y and z against x are -0.02 / 1.04, -0.1 / 1.04
      const tilted = axialResample(cylinder, { axis: [[0, 0, 0.5], [0.1, 0.2, 1.5]], slices: 2, rays: 4 });
      const [x, y, z] = at(tilted, 0);
      expect(y! / x!).toBeCloseTo(-0.02 / 1.04, 12);
      expect((z! - 0.5) / x!).toBeCloseTo(-0.1 / 1.04, 12);
    });

    it('takes the end slices in the cap planes when the axis runs cap to cap', () => {
      const cylinder = lathe([0, 2], [1, 1], 16, { caps: true });
      const out = axialResample(cylinder, { axis: [[0, 0, 0], [0, 0, 2]], orientation: [1, 0, 0], slices: 3, rays: 8 });
      for (let v = 0; v < 24; v++) {
        const [x, y, z] = at(out, v);
        expect(Math.hypot(x!, y!)).toBeCloseTo(1, 12);
        expect(z).toBeCloseTo(Math.floor(v / 8), 12);   // z = 0, 1, 2
      }
    });

    it("hits a 7-sided prism at the polygon's analytic distance rho cos(pi / n) / cos(a - the facet's middle angle)", () => {
      const rho = 1.25, n = 7;
      const prism = lathe([-1, 3], [rho, rho], n);
      const rays = 10;
      const out = axialResample(prism, { axis: [[0, 0, 0], [0, 0, 2]], orientation: [1, 0, 0], slices: 2, rays });
      for (let j = 0; j < rays; j++) {
        const a = (2 * Math.PI * j) / rays;
        const facet = Math.floor(a / ((2 * Math.PI) / n));
        const r = (rho * Math.cos(Math.PI / n)) / Math.cos(a - (2 * Math.PI * (facet + 0.5)) / n);
        for (const k of [0, 1]) {
          const [x, y, z] = at(out, k * rays + j);
          expect(Math.abs(x! - r * Math.cos(a))).toBeLessThan(1e-12);
          expect(Math.abs(y! - r * Math.sin(a))).toBeLessThan(1e-12);
          expect(z).toBe(2 * k);
        }
      }
    });

    it('gives two objects one tube topology, outward, so a cylinder and a vase interpolate ray by ray', () => {
      const options = { axis: [[0, 0, 0.5], [0, 0, 2.5]], orientation: [0, 1, 0], slices: 6, rays: 9 };
      const cylinder = axialResample(lathe([0, 3], [1, 1], 36), options);
      const vase = axialResample(lathe([0, 1, 2, 3], [2, 3, 2, 3], 36), options);
      expect(Array.from(cylinder.indices)).toEqual(Array.from(vase.indices));
      // 2 (slices - 1) rays triangles, each facing away from the axis: ((b - a) x (c - a)) . (a - axis point) > 0
      expect(cylinder.indices.length / 3).toBe(2 * 5 * 9);
      for (let t = 0; t < cylinder.indices.length; t += 3) {
        const [a, b, c] = [0, 1, 2].map((e) => at(cylinder, cylinder.indices[t + e]!));
        const u = [b![0]! - a![0]!, b![1]! - a![1]!, b![2]! - a![2]!], v = [c![0]! - a![0]!, c![1]! - a![1]!, c![2]! - a![2]!];
        expect((u[1]! * v[2]! - u[2]! * v[1]!) * a![0]! + (u[2]! * v[0]! - u[0]! * v[2]!) * a![1]!).toBeGreaterThan(0);
      }
      const middle = interpolateVertices(cylinder.positions, vase.positions, 0.5, new Float64Array(cylinder.positions.length));
      // at slice 0 (z = 0.5) the vase's radius is 2.5 between its rings at 2 and 3 (along a facet chord, so less at
      // rays between vertex lines): the middle is at most (1 + 2.5) / 2 from the axis, on the same ray
      for (let j = 0; j < 9; j++) expect(Math.hypot(middle[3 * j]!, middle[3 * j + 1]!)).toBeLessThanOrEqual(1.75 + 1e-12);
    });

    it('follows a polyline axis through a bent tube, the orientation carried round the bend', () => {
      const rho = 0.5, rays = 8;
      const tube = bentTube(rho, 16);
      // axis length 8, 9 slices: k = 0..3 at (0, 0, k), k = 4 at the joint, k = 5..8 at (k - 4, 0, 4)
      const out = axialResample(tube, { axis: [[0, 0, 0], [0, 0, 4], [4, 0, 4]], orientation: [1, 0, 0], slices: 9, rays });
      for (let j = 0; j < rays; j++) {
        const a = (2 * Math.PI * j) / rays, c = Math.cos(a), s = Math.sin(a);
        for (let k = 0; k < 4; k++) {
          // first arm: reference +x, n x r = z x x = +y; the rays run through the tube's vertex lines (16 = 2 x 8)
          const [x, y, z] = at(out, k * rays + j);
          expect(Math.abs(x! - rho * c) + Math.abs(y! - rho * s) + Math.abs(z! - k)).toBeLessThan(1e-12);
        }
        for (let k = 5; k < 9; k++) {
          // second arm: +x turned by the two 45-degree least rotations about +y is -z; n x r = x x (-z) = +y
          const [x, y, z] = at(out, k * rays + j);
          expect(Math.abs(x! - (k - 4)) + Math.abs(y! - rho * s) + Math.abs(z! - (4 - rho * c))).toBeLessThan(1e-12);
        }
        // the joint's slice lies in the mitre plane x + z = 4 and on the tube
        const [x, y, z] = at(out, 4 * rays + j);
        expect(Math.abs(x! + z! - 4)).toBeLessThan(1e-12);
        expect(distanceToSurface(tube, x!, y!, z!)).toBeLessThan(1e-12);
      }
    });

    it("refuses a slice that is not star-shaped from its axis point, naming the slice and the ray", () => {
      // from (0, 0, 0.5), ray 0 along -x crosses the C's inner arc at 0.5, then its outer arc at 1 (41 arc points:
      // point 20 at 30 + 300 x 20 / 40 = 180 degrees, so the ray meets both arcs at a vertex)
      const error = expectInvalidInput(() => axialResample(cPrism(1, 41), { axis: [[0, 0, 0.5], [0, 0, 0.75]], orientation: [-1, 0, 0], slices: 2, rays: 6 }), 'axis');
      expect(error.message).toContain('slice 0 (at (0, 0, 0.5)) is not star-shaped from its axis point: ray 0 (angle 0 degrees)');
      expect(error.details).toMatchObject({ slice: 0, ray: 0, crossings: 2 });
      expect(error.message).toMatch(/at distances 0\.5\d*, 1\b/);
      // a torus sliced across its hole: the axis point (-1, 0, 0) is in the hole, outside the solid; ray 0 (+z) meets nothing
      const ring = expectInvalidInput(() => axialResample(torus(2, 0.5, 48, 16), { axis: [[-1, 0, 0], [1, 0, 0]], orientation: [0, 0, 1], slices: 3, rays: 4 }), 'axis');
      expect(ring.details).toMatchObject({ slice: 0, ray: 0, crossings: 0 });
    });

    it('refuses bad options, naming the field', () => {
      const m = lathe([0, 1], [1, 1], 8);
      const ok = { axis: [[0, 0, 0.2], [0, 0, 0.8]], orientation: [1, 0, 0], slices: 3, rays: 4 };
      expectInvalidInput(() => axialResample(m, { ...ok, orientation: [0, 0, 2] }), 'orientation');
      expectInvalidInput(() => axialResample(m, { ...ok, orientation: [0, NaN, 0] }), 'orientation[0]');
      expectInvalidInput(() => axialResample(m, { ...ok, axis: [[0, 0, 0.2], [0, 0, 0.2], [0, 0, 0.8]] }), 'axis');
      expectInvalidInput(() => axialResample(m, { ...ok, axis: [[0, 0, 0.2]] }), 'axis');
      expectInvalidInput(() => axialResample(m, { ...ok, axis: [[0, 0, 0.2], [0, 0, 0.8], [0, 0, 0.2]] }), 'axis');
      expectInvalidInput(() => axialResample(m, { ...ok, slices: 1 }), 'slices');
      expectInvalidInput(() => axialResample(m, { ...ok, rays: 2 }), 'rays');
    });

    it('samples a random vase about a random axis on its slice planes, along its rays, on its surface (seeded)', () => {
      const unit = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
        .filter((v) => Math.hypot(...v) > 0.2).map((v) => v.map((x) => x / Math.hypot(...v)) as [number, number, number]);
      const setup = fc.record({ axis: unit, radii: fc.array(fc.double({ min: 0.3, max: 2, noNaN: true }), { minLength: 5, maxLength: 5 }),
        slices: fc.integer({ min: 2, max: 6 }), rays: fc.integer({ min: 3, max: 10 }) });
      fc.assert(fc.property(setup, ({ axis: t, radii, slices, rays }) => {
        // a reference perpendicular to t: t x (the coordinate axis t is least along), made unit
        const e = Math.abs(t[0]) < 0.5 ? [1, 0, 0] : [0, 1, 0];
        let r = [t[1] * e[2]! - t[2] * e[1]!, t[2] * e[0]! - t[0] * e[2]!, t[0] * e[1]! - t[1] * e[0]!];
        r = r.map((x) => x / Math.hypot(r[0]!, r[1]!, r[2]!));
        const origin: [number, number, number] = [1, -2, 0.5];
        const vase = lathe([0, 1, 2, 3, 4], radii, 20, { origin, axis: t, reference: r as [number, number, number] });
        const start = origin.map((o, d) => o + 0.5 * t[d]!), end = origin.map((o, d) => o + 3.5 * t[d]!);
        // the orientation given off the perpendicular (r + 2 t): made perpendicular it is r again
        const out = axialResample(vase, { axis: [start, end], orientation: r.map((x, d) => x + 2 * t[d]!), slices, rays });
        const s = [t[1] * r[2]! - t[2] * r[1]!, t[2] * r[0]! - t[0] * r[2]!, t[0] * r[1]! - t[1] * r[0]!];
        for (let k = 0; k < slices; k++) for (let j = 0; j < rays; j++) {
          const p = at(out, k * rays + j);
          const axisPoint = start.map((a, d) => a + ((end[d]! - a) * k) / (slices - 1));
          const q = p.map((x, d) => x - axisPoint[d]!);
          // on the slice's plane: q . t = 0; along ray j: q / |q| = cos(a) r + sin(a) (t x r)
          expect(Math.abs(q[0]! * t[0] + q[1]! * t[1] + q[2]! * t[2])).toBeLessThan(1e-9);
          const a = (2 * Math.PI * j) / rays, len = Math.hypot(q[0]!, q[1]!, q[2]!);
          for (let d = 0; d < 3; d++) expect(Math.abs(q[d]! / len - (Math.cos(a) * r[d]! + Math.sin(a) * s[d]!))).toBeLessThan(1e-9);
          expect(distanceToSurface(vase, p[0]!, p[1]!, p[2]!)).toBeLessThan(1e-9);
        }
      }), seeded(60));
    });
  });
});
