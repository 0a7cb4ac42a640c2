import { describe, expect, it } from 'vitest';
import { denseTubeScale, MESH_SAMPLES, sampleMesh, type MeshSample } from '../../../src/document/index';
import { vertexNormals } from '../../../src/engine/index';

/** Every undirected edge and how many triangles use it, with the direction each uses it in. */
function edgeUse(indices: Uint32Array): Map<string, { count: number; forward: number }> {
  const edges = new Map<string, { count: number; forward: number }>();
  for (let t = 0; t < indices.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = indices[t + k]!, b = indices[t + ((k + 1) % 3)]!;
      const key = a < b ? `${a}-${b}` : `${b}-${a}`;
      const e = edges.get(key) ?? { count: 0, forward: 0 };
      e.count++;
      if (a < b) e.forward++;
      edges.set(key, e);
    }
  }
  return edges;
}

describe('document/meshes', () => {
  describe('sampleMesh', () => {
    const CLOSED = MESH_SAMPLES.filter((s) => s !== 'terrain');

    it.each(CLOSED.map((s) => [s]))('%s is watertight and consistently wound: every edge in two triangles, once each way', (name) => {
      const mesh = sampleMesh(name as MeshSample, 1);
      for (const [key, e] of edgeUse(mesh.indices)) {
        expect(e.count, key).toBe(2);
        expect(e.forward, key).toBe(1);
      }
    });

    it.each(CLOSED.map((s) => [s]))('%s faces outward: normals point away from its vertical axis (or its centre)', (name) => {
      const mesh = sampleMesh(name as MeshSample, 1);
      const normals = vertexNormals(mesh);
      let outward = 0, total = 0;
      for (let v = 0; v < mesh.positions.length / 3; v++) {
        const x = mesh.positions[3 * v]!, y = mesh.positions[3 * v + 1]!, z = mesh.positions[3 * v + 2]!;
        // from the axis for the turned shapes, from the centre (0, 1, 0) for the box and sphere
        const away = name === 'box' || name === 'sphere' ? [x, y - 1, z] : [x, 0, z];
        const r = Math.hypot(away[0]!, away[1]!, away[2]!);
        if (r < 1e-6) continue;
        total++;
        if (normals[3 * v]! * away[0]! + normals[3 * v + 1]! * away[1]! + normals[3 * v + 2]! * away[2]! > 0) outward++;
      }
      // the turned shapes' caps point up or down (their dot with the radius is ~0): most, not all
      expect(outward / total).toBeGreaterThan(name === 'box' || name === 'sphere' ? 0.999 : 0.8);
    });

    it('the terrain is an open heightfield, consistently wound: inner edges in two triangles once each way, the 4 x 32 d boundary edges in one', () => {
      for (const d of [1, 2]) {
        const mesh = sampleMesh('terrain', d);
        expect(mesh.positions.length / 3).toBe((32 * d + 1) ** 2);
        let boundary = 0;
        for (const [key, e] of edgeUse(mesh.indices)) {
          if (e.count === 1) { boundary++; continue; }
          expect(e.count, key).toBe(2);
          expect(e.forward, key).toBe(1);
        }
        expect(boundary).toBe(4 * 32 * d);
      }
    });

    it('the terrain faces up (its outside), spans about 10 x 10 units and has one hollow, inside it', () => {
      const mesh = sampleMesh('terrain', 1);
      const normals = vertexNormals(mesh);
      for (let v = 0; v < normals.length / 3; v++) expect(normals[3 * v + 1]!).toBeGreaterThan(0.3);
      const p = mesh.positions, n = 33;
      const y = (i: number, j: number) => p[3 * (i * n + j) + 1]!;
      expect(p[0]).toBeCloseTo(-5, 9);
      expect(p[3 * (n * n - 1)]).toBeCloseTo(5, 9);
      // a vertex lower than its eight neighbours (a dropped ball stops there): just one, not on the edge
      const hollows: Array<[number, number]> = [];
      for (let i = 0; i < n; i++) {
        for (let j = 0; j < n; j++) {
          let lowest = true;
          for (let di = -1; di <= 1; di++) for (let dj = -1; dj <= 1; dj++) {
            const a = i + di, b = j + dj;
            if ((di || dj) && a >= 0 && b >= 0 && a < n && b < n && y(a, b) <= y(i, j)) lowest = false;
          }
          if (lowest) hollows.push([i, j]);
        }
      }
      expect(hollows).toHaveLength(1);
      const [[i, j]] = hollows as [[number, number]];
      expect(Math.min(i, j, n - 1 - i, n - 1 - j)).toBeGreaterThan(4);
      expect(y(i, j)).toBe(0);
    });

    it('stands on the ground about the y axis: y from 0, x and z centred', () => {
      for (const name of MESH_SAMPLES) {
        const p = sampleMesh(name, 1).positions;
        let minY = Infinity, sumX = 0, sumZ = 0;
        for (let i = 0; i < p.length; i += 3) { minY = Math.min(minY, p[i + 1]!); sumX += p[i]!; sumZ += p[i + 2]!; }
        expect(minY, name).toBeCloseTo(0, 12);
        expect(Math.abs(sumX / (p.length / 3)), name).toBeLessThan(1e-9);
        expect(Math.abs(sumZ / (p.length / 3)), name).toBeLessThan(1e-9);
      }
    });

    it('the tube has (64 d + 3) rings of 24 d vertices and two poles', () => {
      // rows: the bottom rim's 2, 64 d - 1 along the side, the top rim's 2; detail 6: 387 x 144 + 2 = 55 730
      for (const d of [1, 6]) expect(sampleMesh('tube', d).positions.length / 3).toBe((64 * d + 3) * 24 * d + 2);
    });

    it('the dense tube is the tube at 26 d / 6: over a million vertices at detail 6', () => {
      expect(sampleMesh('dense', 1).positions.length / 3).toBe((64 * 4 + 3) * 24 * 4 + 2);
      // detail 6 itself (1 040 210 vertices) is built by the GPU browser test (e2e/ffd-gpu.spec.ts), not here
      expect(denseTubeScale(6)).toBe(26);
      expect((64 * 26 + 3) * 24 * 26 + 2).toBe(1_040_210);
    });
  });
});
