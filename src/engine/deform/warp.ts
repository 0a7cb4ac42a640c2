/**
 * Warping (the chapter's "Warping"): the user displaces a seed vertex, or a group of them,
 * and the displacement spreads to the vertices around along the surface, attenuated with
 * the distance from the seeds. The distance is the fewest connecting edges; vertices more
 * than n edges away do not move; the scale factor is the chapter's power function S(i) of
 * the distance i, shaped by the integer the user picks, k.
 */
import { InvalidInputError } from '../errors';
import { requireMesh, requireOut, requireFlatPoints, type TriangleMesh } from '../mesh';
import { requireFinite, requireInteger, type Vec3Like } from '../validate';

/** The largest maxEdges / edges accepted (an Int32Array holds the distances). */
const MAX_EDGES = 0x7fffffff;

/**
 * The chapter's power functions for attenuating a warp, i edges from the seed, n the range:
 *   S(i) = 1 - (i / (n + 1))^(k + 1)   for k >= 0  (k = 0 linear; larger k more rigid),
 *   S(i) = (1 - i / (n + 1))^(-k + 1)  for k < 0   (more elastic),
 * and 0 for i > n. S(0) = 1. i and n are whole numbers >= 0; k any finite number.
 */
export function attenuation(i: number, n: number, k: number): number {
  requireInteger(i, 0, Number.MAX_SAFE_INTEGER, 'i');
  requireInteger(n, 0, Number.MAX_SAFE_INTEGER, 'n');
  requireFinite(k, 'k');
  return attenuationUnchecked(i, n, k);
}

function attenuationUnchecked(i: number, n: number, k: number): number {
  if (i > n) return 0;
  const x = i / (n + 1);
  return k >= 0 ? 1 - x ** (k + 1) : (1 - x) ** (1 - k);
}

/**
 * Vertex adjacency in compressed rows: the neighbours of v are
 * neighbours[offsets[v] .. offsets[v + 1]) (an edge shared by two triangles appears twice;
 * the search does not mind).
 */
interface Adjacency {
  readonly vertexCount: number;
  readonly offsets: Int32Array;
  readonly neighbours: Int32Array;
}

/**
 * Adjacency built once per index array: topology is the indices (positions may move
 * freely). An index array is taken as fixed once seen; to change the topology, pass a new
 * Uint32Array.
 */
const adjacencies = new WeakMap<Uint32Array, Adjacency>();

function adjacencyOf(indices: Uint32Array, vertexCount: number): Adjacency {
  const cached = adjacencies.get(indices);
  if (cached && cached.vertexCount === vertexCount) return cached;
  const offsets = new Int32Array(vertexCount + 1);
  for (let t = 0; t < indices.length; t++) offsets[indices[t]! + 1] += 2;   // each corner has 2 triangle edges
  for (let v = 0; v < vertexCount; v++) offsets[v + 1] += offsets[v]!;
  const fill = offsets.slice(0, vertexCount);
  const neighbours = new Int32Array(offsets[vertexCount]!);
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t]!, b = indices[t + 1]!, c = indices[t + 2]!;
    neighbours[fill[a]++] = b; neighbours[fill[a]++] = c;
    neighbours[fill[b]++] = c; neighbours[fill[b]++] = a;
    neighbours[fill[c]++] = a; neighbours[fill[c]++] = b;
  }
  const adjacency = { vertexCount, offsets, neighbours };
  adjacencies.set(indices, adjacency);
  return adjacency;
}

function requireSeeds(seeds: ArrayLike<number>, vertexCount: number): void {
  if (!seeds || typeof seeds.length !== 'number') throw new InvalidInputError('seeds', 'must be an array of vertex indices');
  if (seeds.length === 0) {
    throw new InvalidInputError('seeds', 'needs at least one seed vertex', 'too-few-points', { needed: 1, got: 0 });
  }
  for (let s = 0; s < seeds.length; s++) requireInteger(seeds[s]!, 0, vertexCount - 1, `seeds[${s}]`);
}

/** Breadth-first search from the seeds over the edges, out to maxEdges; -1 beyond. */
function searchDistances(adjacency: Adjacency, seeds: ArrayLike<number>, maxEdges: number): Int32Array {
  const { vertexCount, offsets, neighbours } = adjacency;
  const distance = new Int32Array(vertexCount).fill(-1);
  const queue = new Int32Array(vertexCount);
  let head = 0, tail = 0;
  for (let s = 0; s < seeds.length; s++) {
    const v = seeds[s]!;
    if (distance[v] === -1) {
      distance[v] = 0;
      queue[tail++] = v;
    }
  }
  while (head < tail) {
    const v = queue[head++]!;
    const next = distance[v]! + 1;
    if (next > maxEdges) break;   // the queue is in order of distance: every later vertex is as far
    for (let e = offsets[v]!, end = offsets[v + 1]!; e < end; e++) {
      const w = neighbours[e]!;
      if (distance[w] === -1) {
        distance[w] = next;
        queue[tail++] = w;
      }
    }
  }
  return distance;
}

/**
 * The fewest mesh edges from each vertex to the nearest seed (0 at a seed), by breadth-first
 * search; -1 for vertices farther than maxEdges or not connected to a seed. The adjacency is
 * built once per index array and kept (see `adjacencies`).
 */
export function edgeDistances(mesh: TriangleMesh, seeds: ArrayLike<number>, maxEdges: number): Int32Array {
  const count = requireMesh(mesh);
  requireSeeds(seeds, count);
  requireInteger(maxEdges, 0, MAX_EDGES, 'maxEdges');
  return searchDistances(adjacencyOf(mesh.indices, count), seeds, maxEdges);
}

export interface WarpOptions {
  /** n: vertices within this many edges of a seed move; a whole number >= 0. */
  edges: number;
  /** k of the power function S(i): 0 linear, above 0 more rigid, below 0 more elastic. */
  power: number;
}

/**
 * A warp of one mesh from fixed seeds, ready to be re-evaluated for any displacement while
 * the user drags: the distances and the weights S(i) are computed once, so each evaluation
 * is only p + S(i) d over the vertices it moves.
 */
export interface Warp {
  readonly vertexCount: number;
  /** Edges from the nearest seed, -1 beyond `edges` (as edgeDistances). */
  readonly distances: Int32Array;
  /** S(distance) for every vertex, 0 for those that do not move. */
  readonly weights: Float64Array;
  /** The mesh's positions when the warp was made, plus S(i) d. */
  apply(displacement: Vec3Like, out: Float64Array): Float64Array;
  /** `positions` (any positions of the same mesh, say already deformed) plus S(i) d. */
  applyTo(positions: Float64Array, displacement: Vec3Like, out: Float64Array): Float64Array;
}

function requireWarpOptions(options: WarpOptions): void {
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { edges, power }');
  requireInteger(options.edges, 0, MAX_EDGES, 'options.edges');
  requireFinite(options.power, 'options.power');
}

let dx = 0, dy = 0, dz = 0;

/** Reads the displacement into dx, dy, dz (module scratch: no allocation a call). */
function readDisplacement(d: Vec3Like): void {
  if (!d || d.length !== 3) throw new InvalidInputError('displacement', 'must be 3 numbers [x, y, z]');
  dx = requireFinite(d[0]!, 'displacement');
  dy = requireFinite(d[1]!, 'displacement');
  dz = requireFinite(d[2]!, 'displacement');
}

/**
 * The vertices a warp moves (in vertex order, so the writes walk memory forwards) and their
 * S(i); or, when more than a quarter of the mesh moves, `all`: S for every vertex, summed in
 * one dense pass (cheaper than a copy of the rest and a pass of indexed writes).
 */
interface Moved {
  readonly vertices: Int32Array;
  readonly weights: Float64Array;
  readonly all: Float64Array | null;
}

function prepare(mesh: TriangleMesh, count: number, seeds: ArrayLike<number>, n: number, k: number): { distances: Int32Array; weights: Float64Array; moved: Moved } {
  const distances = searchDistances(adjacencyOf(mesh.indices, count), seeds, n);
  const weights = new Float64Array(count);
  let movedCount = 0;
  for (let v = 0; v < count; v++) {
    const i = distances[v]!;
    if (i >= 0) weights[v] = attenuationUnchecked(i, n, k);
    if (weights[v] !== 0) movedCount++;
  }
  if (4 * movedCount > count) {
    return { distances, weights, moved: { vertices: new Int32Array(0), weights: new Float64Array(0), all: weights.slice() } };
  }
  const vertices = new Int32Array(movedCount);
  const movedWeights = new Float64Array(movedCount);
  for (let v = 0, m = 0; v < count; v++) {
    if (weights[v] !== 0) {
      vertices[m] = v;
      movedWeights[m++] = weights[v]!;
    }
  }
  return { distances, weights, moved: { vertices, weights: movedWeights, all: null } };
}

/** out = base + S d (base and out may be one array); the displacement already read. */
function addWeighted(moved: Moved, base: Float64Array, out: Float64Array): Float64Array {
  const all = moved.all;
  if (all !== null) {
    for (let v = 0, o = 0; v < all.length; v++, o += 3) {
      const s = all[v]!;
      out[o] = base[o]! + s * dx;
      out[o + 1] = base[o + 1]! + s * dy;
      out[o + 2] = base[o + 2]! + s * dz;
    }
    return out;
  }
  if (out !== base) out.set(base);
  const vertices = moved.vertices, weights = moved.weights;
  for (let m = 0; m < vertices.length; m++) {
    const o = vertices[m]! * 3, s = weights[m]!;
    out[o] += s * dx;
    out[o + 1] += s * dy;
    out[o + 2] += s * dz;
  }
  return out;
}

/**
 * Prepares a warp of `mesh` from `seeds` (vertex indices): distances by edgeDistances, and
 * the weights S(i) = attenuation(i, edges, power). The mesh's positions are copied as the
 * rest shape that `apply` starts from, so `out` may be mesh.positions itself.
 */
export function createWarp(mesh: TriangleMesh, seeds: ArrayLike<number>, options: WarpOptions): Warp {
  const count = requireMesh(mesh);
  requireSeeds(seeds, count);
  requireWarpOptions(options);
  const { distances, weights, moved } = prepare(mesh, count, seeds, options.edges, options.power);
  const rest = mesh.positions.slice();
  return {
    vertexCount: count,
    distances,
    weights,
    apply(displacement, out) {
      requireOut(out, rest.length);
      readDisplacement(displacement);
      return addWeighted(moved, rest, out);
    },
    applyTo(positions, displacement, out) {
      if (requireFlatPoints(positions, 3, 'positions') !== count) {
        throw new InvalidInputError('positions', `must have the mesh's ${count} vertices, got ${positions.length / 3}`);
      }
      requireOut(out, positions.length);
      readDisplacement(displacement);
      return addWeighted(moved, positions, out);
    },
  };
}

/** The vertices warpVertices last moved for an index array, kept while seeds and options repeat. */
interface Memo {
  readonly vertexCount: number;
  readonly seeds: Float64Array;
  readonly edges: number;
  readonly power: number;
  readonly moved: Moved;
}
const memos = new WeakMap<Uint32Array, Memo>();

function sameSeeds(a: Float64Array, b: ArrayLike<number>): boolean {
  if (a.length !== b.length) return false;
  for (let s = 0; s < a.length; s++) if (a[s] !== b[s]) return false;
  return true;
}

/**
 * p + S(i) d for every vertex p of the mesh as it is now, i its edge distance from the
 * nearest seed and S the attenuation of the options (`edges` = n, `power` = k); written to
 * `out` (may be mesh.positions). The moved vertices and their weights are kept per index
 * array while the seeds and options stay the same, so calling this again with a new
 * displacement (a drag) costs the check of the positions and the sum only (the indices
 * were checked the first time); createWarp skips the positions check too.
 */
export function warpVertices(mesh: TriangleMesh, seeds: ArrayLike<number>, displacement: Vec3Like,
  options: WarpOptions, out: Float64Array): Float64Array {
  if (!mesh || typeof mesh !== 'object') throw new InvalidInputError('mesh', 'must be a { positions, indices } mesh');
  // an index array warped before, with as many vertices, was checked then (index arrays are
  // taken as fixed once seen, as for the adjacency): only the positions are checked again
  let memo = mesh.indices instanceof Uint32Array ? memos.get(mesh.indices) : undefined;
  const count = memo && mesh.positions instanceof Float64Array && mesh.positions.length === 3 * memo.vertexCount
    ? requireFlatPoints(mesh.positions, 3, 'mesh.positions') : requireMesh(mesh);
  requireSeeds(seeds, count);
  requireWarpOptions(options);
  requireOut(out, mesh.positions.length);
  readDisplacement(displacement);
  const { edges, power } = options;
  if (!memo || memo.vertexCount !== count || memo.edges !== edges || memo.power !== power || !sameSeeds(memo.seeds, seeds)) {
    memo = { vertexCount: count, seeds: Float64Array.from(seeds), edges, power, moved: prepare(mesh, count, seeds, edges, power).moved };
    memos.set(mesh.indices, memo);
  }
  return addWeighted(memo.moved, mesh.positions, out);
}
