/**
 * Face adjacency of a triangle mesh, built once per mesh so that walking across it (a path
 * along a plane, a path downhill) costs only the faces crossed: for every face edge the face
 * and edge on its other side, and for every vertex the faces around it.
 */
import { InvalidInputError } from '../errors';
import { requireMesh, type TriangleMesh } from '../mesh';

/**
 * Edge e of face f joins corners e and (e + 1) % 3: indices[3f + e] and indices[3f + (e + 1) % 3].
 * `across[3f + e]` is 3g + e' for the face g and its edge e' on the other side of that edge,
 * or -1 where the edge is on the boundary or shared by more than two faces (a walk stops there).
 * The faces around vertex v are `vertexFaces[vertexOffsets[v] .. vertexOffsets[v + 1])`.
 */
export interface MeshAdjacency {
  readonly vertexCount: number;
  readonly faceCount: number;
  readonly across: Int32Array;
  readonly vertexOffsets: Int32Array;
  readonly vertexFaces: Int32Array;
  /** The index array it was built from (a walk checks it is given the same). */
  readonly indices: Uint32Array;
}

/**
 * Builds the adjacency of `mesh` (checked as requireMesh checks it) in time linear in its
 * size: the faces around each vertex in compressed rows, then each edge (a, b) matched with
 * the one other face around a that has the edge b -> a or a -> b.
 */
export function createMeshAdjacency(mesh: TriangleMesh): MeshAdjacency {
  const vertexCount = requireMesh(mesh);
  const idx = mesh.indices, faceCount = idx.length / 3;
  const vertexOffsets = new Int32Array(vertexCount + 1);
  for (let k = 0; k < idx.length; k++) vertexOffsets[idx[k]! + 1]++;
  for (let v = 0; v < vertexCount; v++) vertexOffsets[v + 1] += vertexOffsets[v]!;
  const fill = vertexOffsets.slice(0, vertexCount);
  const vertexFaces = new Int32Array(idx.length);
  for (let k = 0; k < idx.length; k++) vertexFaces[fill[idx[k]!]!++] = (k / 3) | 0;
  const across = new Int32Array(idx.length).fill(-1);
  const unmatched = -2;
  for (let f = 0; f < faceCount; f++) {
    for (let e = 0; e < 3; e++) {
      const here = 3 * f + e;
      if (across[here] !== -1) continue;
      const a = idx[here]!, b = idx[3 * f + ((e + 1) % 3)]!;
      if (a === b) continue;
      let found = -1, count = 0;
      for (let k = vertexOffsets[a]!; k < vertexOffsets[a + 1]!; k++) {
        const g = vertexFaces[k]!;
        if (g === f) continue;
        const edge = edgeOf(idx, g, a, b);
        if (edge >= 0) { found = 3 * g + edge; count++; }
      }
      if (count === 1 && across[found] === -1) {
        across[here] = found;
        across[found] = here;
      } else if (count > 1) {
        across[here] = unmatched;
      }
    }
  }
  // edges of more than two faces were marked while matching: they are boundaries to a walk
  for (let k = 0; k < across.length; k++) if (across[k] === unmatched) across[k] = -1;
  return { vertexCount, faceCount, across, vertexOffsets, vertexFaces, indices: idx };
}

/** The local edge of face g joining a and b (either way round), or -1. */
function edgeOf(idx: Uint32Array, g: number, a: number, b: number): number {
  const o = 3 * g;
  for (let e = 0; e < 3; e++) {
    const p = idx[o + e]!, q = idx[o + ((e + 1) % 3)]!;
    if ((p === a && q === b) || (p === b && q === a)) return e;
  }
  return -1;
}

/**
 * The adjacency a walk uses: `given` when it was built from this mesh's index array (refused,
 * field 'adjacency', when it was built from another), else a new one.
 */
export function adjacencyFor(mesh: TriangleMesh, given: MeshAdjacency | undefined): MeshAdjacency {
  if (given === undefined) return createMeshAdjacency(mesh);
  if (!given || given.indices !== mesh.indices || given.vertexCount !== mesh.positions.length / 3) {
    throw new InvalidInputError('adjacency', 'was built from another mesh (createMeshAdjacency(mesh) of this one)');
  }
  return given;
}
