import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createMeshAdjacency, type TriangleMesh } from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { mesh, randomMesh, strip, tetrahedron } from '../deform/meshes';
import { heightfield, octaSphere } from './meshes';

const ends = (m: TriangleMesh, half: number): number[] => {
  const f = half - (half % 3);
  return [m.indices[half]!, m.indices[f + ((half % 3) + 1) % 3]!].sort((a, b) => a - b);
};

/** The neighbour across each half-edge by brute force over all pairs of faces: the one other face with the same edge, else -1. */
function bruteAcross(m: TriangleMesh): number[] {
  const n = m.indices.length;
  return Array.from({ length: n }, (_, h) => {
    const [a, b] = ends(m, h);
    if (a === b) return -1;
    const others: number[] = [];
    for (let k = 0; k < n; k++) {
      if (Math.floor(k / 3) === Math.floor(h / 3)) continue;
      const [c, d] = ends(m, k);
      if (c === a && d === b) others.push(k);
    }
    return others.length === 1 ? others[0]! : -1;
  });
}

describe('paths/adjacency', () => {
  describe('createMeshAdjacency', () => {
    it('pairs every edge of a closed mesh with the face across (a tetrahedron, a sphere)', () => {
      for (const m of [tetrahedron(), octaSphere(4)]) {
        const { across, faceCount } = createMeshAdjacency(m);
        expect(faceCount).toBe(m.indices.length / 3);
        for (let h = 0; h < across.length; h++) {
          expect(across[h]).toBeGreaterThanOrEqual(0);
          expect(across[across[h]!]).toBe(h);
          expect(ends(m, across[h]!)).toEqual(ends(m, h));
        }
      }
    });

    it('leaves the boundary of an open mesh at -1: a strip of 6 has 2 inner edges, an n x n grid 4n outer ones', () => {
      const s = createMeshAdjacency(strip(6));
      // triangles (j, j+1, j+2), j = 0..3: the edges (j+1, j+2) of j and j+1 are shared, 3 of them
      expect(Array.from(s.across).filter((x) => x >= 0).length).toBe(6);
      const g = createMeshAdjacency(heightfield(5, 1, () => 0));
      expect(Array.from(g.across).filter((x) => x < 0).length).toBe(20);
    });

    it('lists the faces around each vertex', () => {
      const m = tetrahedron(), { vertexOffsets, vertexFaces } = createMeshAdjacency(m);
      for (let v = 0; v < 4; v++) {
        const around = Array.from(vertexFaces.subarray(vertexOffsets[v]!, vertexOffsets[v + 1]!)).sort();
        const expected = [0, 1, 2, 3].filter((f) => Array.from(m.indices.subarray(3 * f, 3 * f + 3)).includes(v));
        expect(around).toEqual(expected);
      }
    });

    it('takes an edge of three faces for a boundary (a walk cannot tell which way on)', () => {
      const fan = mesh(new Array(15).fill(0).map((_, i) => i), [0, 1, 2, 1, 0, 3, 0, 1, 4]);
      const { across } = createMeshAdjacency(fan);
      expect([across[0], across[3], across[6]]).toEqual([-1, -1, -1]);
    });

    it('matches the brute force over all pairs of faces on random meshes (seeded)', () => {
      fc.assert(fc.property(randomMesh(12), (m) => {
        expect(Array.from(createMeshAdjacency(m).across)).toEqual(bruteAcross(m));
      }), seeded());
    });

    it('refuses a mesh that is not one', () => {
      expectInvalidInput(() => createMeshAdjacency(mesh([0, 0, 0, 1, 0, 0, 0, 1, 0], [0, 1, 3])), 'mesh.indices');
      expectInvalidInput(() => createMeshAdjacency(mesh([0, 0, NaN, 1, 0, 0, 0, 1, 0], [0, 1, 2])), 'mesh.positions');
    });
  });
});
