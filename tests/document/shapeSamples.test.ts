import { describe, expect, it } from 'vitest';
import { SHAPE_SAMPLES, shapeSample } from '../../src/document/index';
import {
  axialResample, blendShapes, InvalidInputError, kernelMargin, radialResample, sphericalCorrespondence, sphericalEmbedding, type TriangleMesh,
} from '../../src/engine/index';

/** Every directed edge once and its reverse once (closed, manifold, one orientation), and V - E + F. */
function topology(mesh: TriangleMesh): { closed: boolean; euler: number } {
  const directed = new Set<string>(), vertices = new Set<number>();
  let closed = true;
  for (let t = 0; t < mesh.indices.length; t += 3) for (let k = 0; k < 3; k++) {
    const u = mesh.indices[t + k]!, w = mesh.indices[t + ((k + 1) % 3)]!, key = `${u}>${w}`;
    if (directed.has(key) || u === w) closed = false;
    directed.add(key); vertices.add(u);
  }
  for (const key of directed) { const [u, w] = key.split('>'); if (!directed.has(`${w}>${u}`)) closed = false; }
  return { closed, euler: vertices.size - directed.size / 2 + mesh.indices.length / 3 };
}

/** 6 x the signed volume, sum a . (b x c): positive when counter-clockwise outside. */
function volume6(mesh: TriangleMesh): number {
  const p = mesh.positions, idx = mesh.indices;
  let v = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = 3 * idx[t]!, b = 3 * idx[t + 1]!, c = 3 * idx[t + 2]!;
    v += p[a]! * (p[b + 1]! * p[c + 2]! - p[b + 2]! * p[c + 1]!) + p[a + 1]! * (p[b + 2]! * p[c]! - p[b]! * p[c + 2]!) + p[a + 2]! * (p[b]! * p[c + 1]! - p[b + 1]! * p[c]!);
  }
  return v;
}

describe('document/meshes/shapeSamples', () => {
  describe('shapeSample', () => {
    it.each(SHAPE_SAMPLES)('%s is one closed, outward, genus-0 surface on the ground, finer with detail', (name) => {
      const one = shapeSample(name, 1), two = shapeSample(name, 2);
      for (const { mesh } of [one, two]) {
        expect(topology(mesh)).toEqual({ closed: true, euler: 2 });
        expect(volume6(mesh)).toBeGreaterThan(0);
        let minY = Infinity;
        for (let i = 1; i < mesh.positions.length; i += 3) minY = Math.min(minY, mesh.positions[i]!);
        expect(Math.abs(minY)).toBeLessThan(1e-9);
      }
      expect(two.mesh.positions.length).toBeGreaterThan(2 * one.mesh.positions.length);
      // made the same way every time (the OBJ files in public/samples are compared to it)
      expect(Array.from(shapeSample(name, 1).mesh.positions)).toEqual(Array.from(one.mesh.positions));
    });

    it('gives the star-shaped ones a center in their kernel, and radial resampling works from it', () => {
      for (const name of SHAPE_SAMPLES) {
        const { mesh, center } = shapeSample(name, 1);
        if (!center) continue;
        expect(kernelMargin(mesh, center), name).toBeLessThan(0);
        expect(radialResample(mesh, center, { latitudes: 8, longitudes: 16 }).positions.every(Number.isFinite)).toBe(true);
      }
      expect(SHAPE_SAMPLES.filter((name) => shapeSample(name, 1).center)).toEqual(['sphere', 'cube', 'blob', 'face']);
    });

    it('gives the vase and the bent tube an axis that slices them star-shaped (axial resampling works along it)', () => {
      for (const name of ['vase', 'bent-tube'] as const) {
        const { mesh, axis } = shapeSample(name, 1);
        expect(axis!.length).toBeGreaterThanOrEqual(2);
        expect(axialResample(mesh, { axis: axis!, slices: 12, rays: 16 }).positions.every(Number.isFinite)).toBe(true);
      }
    });

    it('makes a mug that is not star-shaped (central projection refused from inside its wall) but embeds on the sphere by relaxation', () => {
      const { mesh, center } = shapeSample('mug', 1);
      expect(center).toBeUndefined();
      const ball = shapeSample('sphere', 1);
      expect(() => sphericalCorrespondence(mesh, ball.mesh, { centerA: [0.73, 0.8, 0], centerB: ball.center! })).toThrow(InvalidInputError);
      const [a, b] = sphericalCorrespondence(mesh, ball.mesh, { sphereA: sphericalEmbedding(mesh), centerB: ball.center! });
      expect(b.indices).toBe(a.indices);
    });

    it('gives the face three blend-shape targets of its vertices that move only parts of it, and they blend', () => {
      const { mesh, targets } = shapeSample('face', 1);
      expect(targets!.map((t) => t.name)).toEqual(['smile', 'brows-up', 'jaw-open']);
      for (const { positions } of targets!) {
        expect(positions.length).toBe(mesh.positions.length);
        let moved = 0, most = 0;
        for (let v = 0; v < positions.length / 3; v++) {
          const d = Math.hypot(positions[3 * v]! - mesh.positions[3 * v]!, positions[3 * v + 1]! - mesh.positions[3 * v + 1]!, positions[3 * v + 2]! - mesh.positions[3 * v + 2]!);
          if (d > 1e-3) moved++;
          most = Math.max(most, d);
        }
        // a local change: some vertices move visibly, most stay
        expect(most).toBeGreaterThan(0.03);
        expect(moved).toBeGreaterThan(3);
        expect(moved).toBeLessThan(positions.length / 3 / 3);
        expect(topology({ positions, indices: mesh.indices })).toEqual({ closed: true, euler: 2 });
      }
      const out = blendShapes(mesh.positions, targets!.map((t) => t.positions), [0.5, 1, 0.25], new Float64Array(mesh.positions.length));
      expect(out.every(Number.isFinite)).toBe(true);
    });
  });
});
