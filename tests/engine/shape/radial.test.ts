import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  findKernelPoint, interpolateVertices, kernelMargin, radialResample, InvalidInputError,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { cube, distanceToSurface, isClosedOriented, radialMesh, signedVolume6, torus } from './meshes';

/** The contract's ray directions, written out independently: pole, rings at pi k / (L + 1), azimuth 2 pi j / M, pole. */
function directions(L: number, M: number): number[][] {
  const out = [[0, 0, 1]];
  for (let k = 1; k <= L; k++) for (let j = 0; j < M; j++) {
    const th = (Math.PI * k) / (L + 1), ph = (2 * Math.PI * j) / M;
    out.push([Math.sin(th) * Math.cos(ph), Math.sin(th) * Math.sin(ph), Math.cos(th)]);
  }
  out.push([0, 0, -1]);
  return out;
}

const sphere = (r: number, L: number, M: number, c: [number, number, number] = [0, 0, 0]) => radialMesh(() => r, L, M, c);

describe('shape/radial', () => {
  describe('radialResample', () => {
    it("samples a sphere at its radius along the exact ray directions (the sphere's vertices on the rays)", () => {
      const c: [number, number, number] = [0.5, -1, 2];
      // a UV sphere of radius 1.5 with the same rings and segments: each ray leaves through a vertex, at distance 1.5
      const out = radialResample(sphere(1.5, 7, 12, c), c, { latitudes: 7, longitudes: 12 });
      const dirs = directions(7, 12);
      expect(out.positions.length).toBe(3 * (2 + 7 * 12));
      dirs.forEach((d, i) => {
        for (let a = 0; a < 3; a++) expect(Math.abs(out.positions[3 * i + a]! - (c[a]! + 1.5 * d[a]!))).toBeLessThan(1e-12);
      });
    });

    it("hits a finer sphere's facets between r cos(half the facet angle) and r, along the ray", () => {
      const out = radialResample(sphere(2, 40, 80), [0, 0, 0], { latitudes: 9, longitudes: 16 });
      const dirs = directions(9, 16);
      dirs.forEach((d, i) => {
        const p = [out.positions[3 * i]!, out.positions[3 * i + 1]!, out.positions[3 * i + 2]!];
        const r = Math.hypot(p[0]!, p[1]!, p[2]!);
        // facets span at most pi / 41 in latitude and 2 pi / 80 in longitude: a chord's sagitta is r (1 - cos(angle / 2))
        expect(r).toBeLessThanOrEqual(2 + 1e-12);
        expect(r).toBeGreaterThan(2 * Math.cos(Math.PI / 40));
        // along its ray: p / |p| = d
        for (let a = 0; a < 3; a++) expect(Math.abs(p[a]! / r - d[a]!)).toBeLessThan(1e-12);
      });
    });

    it("hits a cube's faces at the analytic distance min_i (sign(d_i) h - c_i) / d_i", () => {
      const c = [0.3, -0.2, 0.1];
      const out = radialResample(cube(1), c, { latitudes: 11, longitudes: 24 });
      directions(11, 24).forEach((d, i) => {
        let t = Infinity;
        for (let a = 0; a < 3; a++) if (Math.abs(d[a]!) > 1e-15) t = Math.min(t, (Math.sign(d[a]!) - c[a]!) / d[a]!);
        for (let a = 0; a < 3; a++) expect(Math.abs(out.positions[3 * i + a]! - (c[a]! + t * d[a]!))).toBeLessThan(1e-12);
      });
    });

    it('gives every mesh resampled the same way one closed, outward topology, so concentric spheres interpolate to the middle radius', () => {
      const inner = radialResample(sphere(1, 6, 10), [0, 0, 0], { latitudes: 6, longitudes: 10 });
      const outer = radialResample(sphere(3, 6, 10), [0, 0, 0], { latitudes: 6, longitudes: 10 });
      expect(Array.from(inner.indices)).toEqual(Array.from(outer.indices));
      expect(isClosedOriented(inner.indices)).toBe(true);
      // V - E + F = 2: V = 2 + L M = 62, F = 2 M L = 120, E = 3 F / 2 = 180
      expect(inner.indices.length / 3).toBe(120);
      expect(signedVolume6(inner)).toBeGreaterThan(0);
      const middle = interpolateVertices(inner.positions, outer.positions, 0.5, new Float64Array(inner.positions.length));
      // (1 + 3) / 2 = 2 on every ray
      for (let i = 0; i < middle.length; i += 3) expect(Math.hypot(middle[i]!, middle[i + 1]!, middle[i + 2]!)).toBeCloseTo(2, 12);
    });

    it('refuses a torus from inside its tube, naming a ray that crosses it more than once', () => {
      const ring = torus(2, 0.6, 48, 24);
      const error = expectInvalidInput(() => radialResample(ring, [2, 0, 0], { latitudes: 5, longitudes: 8 }), 'center');
      expect(error.message).toMatch(/not star-shaped from \(2, 0, 0\): ray \d+ \(latitude \d, longitude \d\)/);
      expect(error.details.crossings).toBeGreaterThanOrEqual(2);
      // the rays before it (the +z pole, then ring 1 ...) leave the tube once; the named ray points back over the hole:
      // from (2, 0, 0) a direction with x < 0 and a small z reaches the far side of the ring
      const ray = error.details.ray as number;
      const d = directions(5, 8)[ray]!;
      expect(d[0]!).toBeLessThan(0);
      // and the crossing count is the analytic torus's: sign changes of (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2) along the ray
      let changes = 0, previous = 0;
      for (let s = 1e-3; s < 10; s += 1e-3) {
        const x = 2 + s * d[0]!, y = s * d[1]!, z = s * d[2]!;
        const f = Math.sign((x * x + y * y + z * z + 4 - 0.36) ** 2 - 16 * (x * x + y * y));
        if (previous !== 0 && f !== previous) changes++;
        previous = f;
      }
      expect(error.details.crossings).toBe(changes);
    });

    it('refuses a center outside the object (rays that miss, or cross twice) and bad options, naming the field', () => {
      const e = expectInvalidInput(() => radialResample(cube(1), [3, 0, 0], { latitudes: 3, longitudes: 4 }), 'center');
      // the +z pole from (3, 0, 0) misses the cube entirely
      expect(e.message).toContain('ray 0 (the +z pole)');
      expect(e.message).toContain('does not reach the surface');
      expectInvalidInput(() => radialResample(cube(1), [0, 0, NaN], { latitudes: 3, longitudes: 4 }), 'center');
      expectInvalidInput(() => radialResample(cube(1), [0, 0, 0], { latitudes: 0, longitudes: 4 }), 'latitudes');
      expectInvalidInput(() => radialResample(cube(1), [0, 0, 0], { latitudes: 3, longitudes: 2.5 }), 'longitudes');
      expectInvalidInput(() => radialResample({ positions: new Float64Array(3), indices: new Uint32Array([0, 0, 1]) }, [0, 0, 0],
        { latitudes: 3, longitudes: 4 }), 'mesh.indices');
    });

    it('puts each sample of a random star-shaped blob on its ray and on the surface (seeded)', () => {
      const blob = fc.record({
        c: fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })),
        a: fc.array(fc.double({ min: -0.3, max: 0.3, noNaN: true }), { minLength: 3, maxLength: 3 }),
        L: fc.integer({ min: 1, max: 6 }), M: fc.integer({ min: 3, max: 9 }),
      });
      fc.assert(fc.property(blob, ({ c, a, L, M }) => {
        // r = 1 + a0 x y + a1 sin(3 z) + a2 cos(2 x): between 0.1 and 1.9, so star-shaped from c
        const mesh = radialMesh((x, y, z) => 1 + a[0]! * x * y + a[1]! * Math.sin(3 * z) + a[2]! * Math.cos(2 * x), 10, 16, c);
        const out = radialResample(mesh, c, { latitudes: L, longitudes: M });
        directions(L, M).forEach((d, i) => {
          const p = [out.positions[3 * i]! - c[0], out.positions[3 * i + 1]! - c[1], out.positions[3 * i + 2]! - c[2]];
          const r = Math.hypot(p[0]!, p[1]!, p[2]!);
          for (let k = 0; k < 3; k++) expect(Math.abs(p[k]! / r - d[k]!)).toBeLessThan(1e-9);
          expect(distanceToSurface(mesh, out.positions[3 * i]!, out.positions[3 * i + 1]!, out.positions[3 * i + 2]!)).toBeLessThan(1e-9);
        });
      }), seeded(60));
    });
  });

  describe('kernelMargin', () => {
    it("is the largest signed distance to the faces' planes: -1 at a unit cube's center, 0.5 outside by a half", () => {
      expect(kernelMargin(cube(1), [0, 0, 0])).toBeCloseTo(-1, 15);
      // (1.5, 0, 0) is 0.5 past the plane x = 1
      expect(kernelMargin(cube(1), [1.5, 0, 0])).toBeCloseTo(0.5, 15);
      // the same for the mesh wound inward: the outside comes from the volume's sign
      const inward = cube(1);
      for (let t = 0; t < inward.indices.length; t += 3) [inward.indices[t + 1], inward.indices[t + 2]] = [inward.indices[t + 2]!, inward.indices[t + 1]!];
      expect(kernelMargin(inward, [1.5, 0, 0])).toBeCloseTo(0.5, 15);
    });

    it('refuses a point that is not three finite numbers, naming it', () => {
      expectInvalidInput(() => kernelMargin(cube(1), [0, NaN, 0]), 'point');
      expectInvalidInput(() => kernelMargin(cube(1), [0, 0]), 'point');
    });
  });

  describe('findKernelPoint', () => {
    it('returns the centroid of a convex mesh and null for a torus (whose kernel is empty)', () => {
      const p = findKernelPoint(cube(2, [1, 2, 3]))!;
      // the cube's volume centroid is its center
      expect(Array.from(p).map((v) => Number(v.toFixed(12)))).toEqual([1, 2, 3]);
      expect(findKernelPoint(torus(2, 0.6, 24, 12))).toBeNull();
      expectInvalidInput(() => findKernelPoint(cube(1), { iterations: -1 }), 'iterations');
      // no steps: the centroid or nothing; an empty mesh has no kernel
      expect(findKernelPoint(cube(1), { iterations: 0 })).not.toBeNull();
      expect(findKernelPoint({ positions: new Float64Array(0), indices: new Uint32Array(0) })).toBeNull();
    });

    it("finds a kernel point of a star-shaped mesh whose centroid is outside its kernel, and radialResample works from it", () => {
      // a sphere with a long horn towards +x: r = 1 + 6 max(0, x)^12; the horn pulls the volume centroid out of the kernel
      // (measured: to about (3.1, 0, 0), 0.59 past the nearest face plane)
      const horn = radialMesh((x) => 1 + 6 * Math.max(0, x) ** 12, 24, 48);
      const p = findKernelPoint(horn, { iterations: 5000 });
      expect(p).not.toBeNull();
      expect(kernelMargin(horn, p!)).toBeLessThan(-1e-9);
      expect(() => radialResample(horn, p!, { latitudes: 8, longitudes: 16 })).not.toThrow();
    });

    it('returns only points in the kernel: every ray from them crosses a random blob once (seeded)', () => {
      let found = 0;
      fc.assert(fc.property(fc.array(fc.double({ min: -0.4, max: 0.4, noNaN: true }), { minLength: 2, maxLength: 2 }), (a) => {
        const mesh = radialMesh((x, y, z) => 1 + a[0]! * Math.sin(2 * x + y) + a[1]! * z * z, 8, 12, [1, 1, 1]);
        const p = findKernelPoint(mesh);
        if (p === null) return;
        found++;
        expect(kernelMargin(mesh, p)).toBeLessThan(-1e-9);
        try {
          radialResample(mesh, p, { latitudes: 5, longitudes: 7 });
        } catch (e) {
          expect.fail(`refused from a kernel point: ${(e as InvalidInputError).message}`);
        }
      }), seeded(50));
      // not vacuous: these blobs are star-shaped from (1, 1, 1), and the search finds a kernel point for most of them
      expect(found).toBeGreaterThan(25);
    });
  });
});
