import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { requireMesh, vertexNormals } from '../../src/engine/index';
import { expectVecClose } from '../helpers/numeric';
import { expectInvalidInput } from '../helpers/invalid';
import { seeded } from '../helpers/seeded';
import { dot, gridMesh, mesh, randomMesh, tetrahedron, tube } from './deform/meshes';

describe('mesh', () => {
  describe('requireMesh', () => {
    it('returns the vertex count of a well-formed mesh', () => {
      expect(requireMesh(tetrahedron())).toBe(4);
      expect(requireMesh(mesh([], []))).toBe(0);
    });

    it('refuses positions that are not 3 finite numbers a vertex, naming mesh.positions', () => {
      expectInvalidInput(() => requireMesh({ positions: [0, 0, 0] as unknown as Float64Array, indices: new Uint32Array(0) }), 'mesh.positions');
      expectInvalidInput(() => requireMesh(mesh([0, 0, 0, 1], [])), 'mesh.positions');
      const e = expectInvalidInput(() => requireMesh(mesh([0, 0, 0, 1, NaN, 0], [])), 'mesh.positions');
      // the NaN is y of vertex 1
      expect(e.code).toBe('not-finite');
      expect(e.details.index).toBe(1);
      expect(e.message).toContain('coordinate y');
      expectInvalidInput(() => requireMesh(mesh([0, 0, Infinity], [])), 'mesh.positions');
      expectInvalidInput(() => requireMesh(mesh([0, 0, -Infinity], [])), 'mesh.positions');
    });

    it('refuses indices that are not a Uint32Array of whole triangles naming existing vertices', () => {
      const positions = Float64Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0);
      expectInvalidInput(() => requireMesh({ positions, indices: [0, 1, 2] as unknown as Uint32Array }), 'mesh.indices');
      expectInvalidInput(() => requireMesh({ positions, indices: Uint32Array.of(0, 1) }), 'mesh.indices');
      const e = expectInvalidInput(() => requireMesh({ positions, indices: Uint32Array.of(0, 1, 3) }), 'mesh.indices');
      expect(e.code).toBe('out-of-range');
      expect(e.details.index).toBe(2);
    });
  });

  describe('vertexNormals', () => {
    it('gives +z at every vertex of a flat grid wound counter-clockwise seen from +z', () => {
      const n = vertexNormals(gridMesh(3, 2));
      for (let v = 0; v < n.length / 3; v++) expectVecClose(n.subarray(3 * v, 3 * v + 3), [0, 0, 1], 0, `vertex ${v}`);
    });

    it('weights each face by its area', () => {
      // vertex 0 is shared by A = (0,0,0), (2,0,0), (0,2,0): (2,0,0) x (0,2,0) = (0,0,4), area 2,
      // and B = (0,0,0), (0,1,0), (0,0,1): (0,1,0) x (0,0,1) = (1,0,0), area 1/2.
      // Sum (1, 0, 4), unit (1, 0, 4) / sqrt(17); an unweighted average would give (1, 0, 1) / sqrt(2).
      const m = mesh([0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 1, 0, 0, 0, 1], [0, 1, 2, 0, 3, 4]);
      const n = vertexNormals(m);
      const r = Math.sqrt(17);
      expectVecClose(n.subarray(0, 3), [1 / r, 0, 4 / r], 1e-15, 'vertex 0');
      expectVecClose(n.subarray(3, 6), [0, 0, 1], 0, 'vertex 1 (A only)');
      expectVecClose(n.subarray(9, 12), [1, 0, 0], 0, 'vertex 3 (B only)');
    });

    it('gives (0, 0, 0) at a vertex of no face and at one of degenerate faces only', () => {
      // vertex 3 is in no triangle; vertices 4, 5, 6 are collinear
      const m = mesh([0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5, 0, 0, 3, 1, 0, 3, 2, 0, 3], [0, 1, 2, 4, 5, 6]);
      const n = vertexNormals(m);
      for (const v of [3, 4, 5, 6]) expectVecClose(n.subarray(3 * v, 3 * v + 3), [0, 0, 0], 0, `vertex ${v}`);
      expectVecClose(n.subarray(0, 3), [0, 0, 1], 0, 'vertex 0');
    });

    it('points outwards on closed counter-clockwise meshes (a tetrahedron, a tube)', () => {
      const t = tetrahedron();
      const n = vertexNormals(t);
      // the corner at the origin: the three faces' (area-weighted) normals -x/2, -y/2, -z/2 sum to -(1,1,1)/2
      expectVecClose(n.subarray(0, 3), [-1 / Math.sqrt(3), -1 / Math.sqrt(3), -1 / Math.sqrt(3)], 1e-15, 'corner at the origin');
      const centroid = [0.25, 0.25, 0.25];
      for (let v = 0; v < 4; v++) {
        const p = t.positions.subarray(3 * v, 3 * v + 3);
        expect(dot(n.subarray(3 * v, 3 * v + 3), [p[0]! - centroid[0]!, p[1]! - centroid[1]!, p[2]! - centroid[2]!])).toBeGreaterThan(0);
      }
      // a tube's faces all contain the z direction; a vertex of an inner ring has three triangles
      // (half a quad each) of each of its two quads, whose normals are at angles a -+ pi/12: the
      // sum is radial, (cos a, sin a, 0) at angle a. (An end ring has two of one quad and one of
      // the other, so leans towards the first.)
      const tb = tube(3, 12), nt = vertexNormals(tb);
      for (let v = 12; v < 24; v++) {
        const a = (2 * Math.PI * (v % 12)) / 12;
        expectVecClose(nt.subarray(3 * v, 3 * v + 3), [Math.cos(a), Math.sin(a), 0], 1e-15, `tube vertex ${v}`);
      }
    });

    it('is unit or zero at every vertex of random meshes, and refuses a bad mesh (seeded)', () => {
      fc.assert(fc.property(randomMesh(), (m) => {
        const n = vertexNormals(m);
        expect(n.length).toBe(m.positions.length);
        for (let v = 0; v < n.length; v += 3) {
          const length = Math.hypot(n[v]!, n[v + 1]!, n[v + 2]!);
          if (length !== 0) expect(Math.abs(length - 1)).toBeLessThan(4e-16);
        }
      }), seeded());
      expectInvalidInput(() => vertexNormals(mesh([0, 0, 0], [0, 0, 1])), 'mesh.indices');
    });
  });
});
