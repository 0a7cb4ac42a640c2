/**
 * A spherical parameterization for genus-0 meshes that are not star-shaped (the chapter: "The
 * mapping must be such that the entire object surface maps to the entire sphere with no
 * overlap"), for the sphere merge in place of central projection: unit positions, one a
 * vertex, under which every triangle is counter-clockwise on the sphere and the sphere is
 * covered once.
 *
 * Start: for a mesh star-shaped after all, the central projection from a point of its kernel;
 * else Tutte's barycentric embedding (W. T. Tutte, "How to draw a graph", 1963): one vertex's
 * star cut away, its ring fixed on a convex polygon, every other vertex at the average of its
 * neighbours (a sparse linear system, solved by conjugate gradients); Tutte's theorem makes
 * that a planar embedding with no flipped triangle. The plane goes onto the southern
 * hemisphere by the inverse gnomonic projection (x, y) -> (x, -y, -1) / |.|, which takes
 * straight lines to great circles, so the triangles stay counter-clockwise; the cut vertex goes
 * to the north pole (its star, fanned over the north, is counter-clockwise as well).
 * Relaxation: the same barycentric rule on the sphere, each vertex moved halfway toward the
 * mean of its neighbours and back onto the sphere (Gauss-Seidel), a move taken only where no
 * incident triangle ends up turned over (halved up to three times otherwise); against the
 * collapse of the spherical iteration (all vertices drifting to one point, Gotsman, Gu and
 * Sheffer 2003) a Moebius re-centering after every sweep moves the vertices' mean to the center
 * (Saba et al. 2005), kept only when it turns no triangle over. Refused when the embedding ends with flipped
 * triangles (a start given by the caller may have some; the refusal names how many).
 * The limit: a barycentric (harmonic) map crowds a long part of the mesh, a tube few edges
 * around and many long, exponentially in its length over its girth (the conformal modulus of a
 * cylinder), so the start is cut at the middle of a longest path; a mug 16 around embeds with
 * room to spare, a tube 3 around and 19 rings long ends with triangles too thin to tell.
 */
import { InvalidInputError } from '../errors';
import { requireMesh, type TriangleMesh } from '../mesh';
import { requireInteger, requireProgress, type ProgressCallback } from '../validate';
import { findKernelPoint } from './kernel';
import { centralDirections, flipCount as importedFlipCount, meshAdjacency, NEAR_ZERO as importedNEAR_ZERO, orient as importedOrient, sphereFlips } from './sphere';

// local copies: run by tsx (the bench), an imported binding is read through a getter at every use in the loops
const NEAR_ZERO = importedNEAR_ZERO;
const orient = importedOrient;
const flipCount = importedFlipCount;

export interface SphericalEmbeddingOptions {
  /** Relaxation sweeps after the start, 0 to 100 000; default 100. */
  iterations?: number;
  /** Start from these unit positions (3 numbers a vertex) instead of Tutte's embedding. */
  start?: Float64Array;
  /** How far the relaxation is: sweeps done of `iterations` (all of them at once when it settles early). */
  onProgress?: ProgressCallback;
}

interface Neighbourhoods {
  /** CSR: vertex v's neighbours are next[first[v] .. first[v + 1]), its triangles tris[tFirst[v] .. tFirst[v + 1]). */
  first: Int32Array; next: Int32Array; tFirst: Int32Array; tris: Int32Array;
}

function neighbourhoods(indices: Uint32Array, n: number): Neighbourhoods {
  const count = indices.length / 3;
  // every triangle (a, b, c) gives a its out-neighbour b (each edge appears once each way in a closed oriented mesh)
  const first = new Int32Array(n + 1), tFirst = new Int32Array(n + 1);
  for (let i = 0; i < indices.length; i++) { first[indices[i]! + 1]++; tFirst[indices[i]! + 1]++; }
  for (let v = 0; v < n; v++) { first[v + 1] += first[v]!; tFirst[v + 1] += tFirst[v]!; }
  const next = new Int32Array(indices.length), tris = new Int32Array(indices.length);
  const fill = first.slice(0, n), tFill = tFirst.slice(0, n);
  for (let t = 0; t < count; t++) {
    for (let k = 0; k < 3; k++) {
      const v = indices[3 * t + k]!;
      next[fill[v]!++] = indices[3 * t + ((k + 1) % 3)]!;
      tris[tFill[v]!++] = t;
    }
  }
  return { first, next, tFirst, tris };
}

/** Breadth-first hop counts from `from` into `hops` (and the previous vertex into `via`); the last vertex reached. */
function breadthFirst(from: number, h: Neighbourhoods, hops: Int32Array, via: Int32Array, queue: Int32Array): number {
  hops.fill(-1);
  hops[from] = 0; via[from] = -1; queue[0] = from;
  let head = 0, tail = 1;
  while (head < tail) {
    const v = queue[head++]!;
    for (let e = h.first[v]!; e < h.first[v + 1]!; e++) {
      const w = h.next[e]!;
      if (hops[w]! < 0) { hops[w] = hops[v]! + 1; via[w] = v; queue[tail++] = w; }
    }
  }
  return queue[tail - 1]!;
}

/**
 * The cut vertex: the middle of a longest shortest path, found by two breadth-first sweeps
 * (from any vertex to the farthest u, from u to the farthest w). A barycentric embedding
 * crowds a long part exponentially with its length in hops (the conformal modulus of a
 * tube), so cutting in the middle halves the worst of it.
 */
function centralVertex(n: number, h: Neighbourhoods): number {
  const hops = new Int32Array(n), via = new Int32Array(n), queue = new Int32Array(n);
  const u = breadthFirst(0, h, hops, via, queue);
  let v = breadthFirst(u, h, hops, via, queue);
  for (let k = hops[v]! >> 1; k > 0; k--) v = via[v]!;
  return v;
}

/** Tutte's embedding, mapped onto the sphere (see the module comment), into out. */
function tutteStart(indices: Uint32Array, n: number, h: Neighbourhoods, out: Float64Array): void {
  const cut = centralVertex(n, h);
  // its ring in order: in triangle (cut, a, b) b follows a counter-clockwise about cut
  const following = new Map<number, number>();
  for (let i = h.tFirst[cut]!; i < h.tFirst[cut + 1]!; i++) {
    const t = h.tris[i]!, k = indices[3 * t] === cut ? 0 : indices[3 * t + 1] === cut ? 1 : 2;
    following.set(indices[3 * t + ((k + 1) % 3)]!, indices[3 * t + ((k + 2) % 3)]!);
  }
  const ring: number[] = [h.next[h.first[cut]!]!];
  while (ring.length < following.size) ring.push(following.get(ring[ring.length - 1]!)!);
  // the unknowns: every vertex but the cut one and its ring; the ring on a circle of radius 2, clockwise in (x, y)
  // (so that the rest, on the ring's other side, runs counter-clockwise in (x, -y))
  const unknown = new Int32Array(n).fill(-1), x = new Float64Array(n), y = new Float64Array(n);
  ring.forEach((v, k) => { x[v] = 2 * Math.cos((-2 * Math.PI * k) / ring.length); y[v] = 2 * Math.sin((-2 * Math.PI * k) / ring.length); unknown[v] = -2; });
  unknown[cut] = -2;
  let m = 0;
  const order: number[] = [];
  for (let v = 0; v < n; v++) if (unknown[v] === -1) { unknown[v] = m++; order.push(v); }
  solveTutte(h, unknown, order, x, y);
  for (let v = 0; v < n; v++) {
    if (v === cut) { out[3 * v] = 0; out[3 * v + 1] = 0; out[3 * v + 2] = 1; continue; }
    const l = Math.hypot(x[v]!, y[v]!, 1);
    out[3 * v] = x[v]! / l; out[3 * v + 1] = -y[v]! / l; out[3 * v + 2] = -1 / l;
  }
}

/**
 * deg(v) p_v - sum of its unknown neighbours' p = sum of its fixed neighbours' p, for every
 * unknown v, both coordinates: the graph Laplacian (symmetric positive definite once the ring is
 * fixed) by conjugate gradients preconditioned by the degrees (Jacobi), to 1e-13 of the right
 * side or 20 000 steps.
 */
function solveTutte(h: Neighbourhoods, unknown: Int32Array, order: number[], x: Float64Array, y: Float64Array): void {
  const m = order.length;
  if (m === 0) return;
  const bx = new Float64Array(m), by = new Float64Array(m), degree = new Float64Array(m);
  for (let i = 0; i < m; i++) {
    const v = order[i]!;
    degree[i] = h.first[v + 1]! - h.first[v]!;
    for (let e = h.first[v]!; e < h.first[v + 1]!; e++) {
      const w = h.next[e]!;
      if (unknown[w]! < 0) { bx[i] += x[w]!; by[i] += y[w]!; }
    }
  }
  for (const [b, p] of [[bx, x], [by, y]] as const) {
    const sol = new Float64Array(m), r = b.slice(), z = new Float64Array(m), d = new Float64Array(m), q = new Float64Array(m);
    let norm = 0;
    for (let i = 0; i < m; i++) { z[i] = r[i]! / degree[i]!; d[i] = z[i]!; norm += b[i]! * b[i]!; }
    let rz = 0;
    for (let i = 0; i < m; i++) rz += r[i]! * z[i]!;
    const tolerance = 1e-26 * Math.max(norm, 1e-300);
    for (let step = 0; step < 20000; step++) {
      let rr = 0;
      for (let i = 0; i < m; i++) rr += r[i]! * r[i]!;
      if (rr <= tolerance) break;
      let dq = 0;
      for (let i = 0; i < m; i++) {
        const v = order[i]!;
        let s = degree[i]! * d[i]!;
        for (let e = h.first[v]!; e < h.first[v + 1]!; e++) { const j = unknown[h.next[e]!]!; if (j >= 0) s -= d[j]!; }
        q[i] = s; dq += d[i]! * s;
      }
      const alpha = rz / dq;
      let rzNext = 0;
      for (let i = 0; i < m; i++) { sol[i] += alpha * d[i]!; r[i] -= alpha * q[i]!; z[i] = r[i]! / degree[i]!; rzNext += r[i]! * z[i]!; }
      const beta = rzNext / rz;
      rz = rzNext;
      for (let i = 0; i < m; i++) d[i] = z[i]! + beta * d[i]!;
    }
    for (let i = 0; i < m; i++) p[order[i]!] = sol[i]!;
  }
}

/**
 * The start for a mesh that is star-shaped after all: the central projection from a point of
 * its kernel (findKernelPoint, 200 steps), an embedding already, into out; false (out
 * untouched) when no kernel point is found or the projection does not embed the mesh.
 */
function centralStart(mesh: TriangleMesh, out: Float64Array): boolean {
  const kernel = findKernelPoint(mesh, { iterations: 200 });
  if (!kernel) return false;
  const directions = centralDirections(mesh.positions, kernel, new Float64Array(mesh.positions.length / 3), 'mesh');
  const { flipped, area } = sphereFlips(directions, mesh.indices);
  if (flipped > 0 || Math.abs(area - 4 * Math.PI) > 1e-6) return false;
  out.set(directions);
  return true;
}

/** Triangles at vertex v that are not counter-clockwise (det <= NEAR_ZERO) with v at (px, py, pz). */
function flipsAround(v: number, px: number, py: number, pz: number, s: Float64Array, indices: Uint32Array, h: Neighbourhoods): number {
  const sx = s[3 * v]!, sy = s[3 * v + 1]!, sz = s[3 * v + 2]!;
  s[3 * v] = px; s[3 * v + 1] = py; s[3 * v + 2] = pz;
  let flipped = 0;
  for (let i = h.tFirst[v]!; i < h.tFirst[v + 1]!; i++) {
    const t = 3 * h.tris[i]!;
    if (!(orient(s, indices[t]!, s, indices[t + 1]!, s, indices[t + 2]!) > NEAR_ZERO)) flipped++;
  }
  s[3 * v] = sx; s[3 * v + 1] = sy; s[3 * v + 2] = sz;
  return flipped;
}

/**
 * The Moebius transformation of the ball taking c to 0, T(x) = ((1 - |c|^2)(x - c) - |x - c|^2 c)
 * / (1 - 2 c.x + |c|^2) for |x| = 1 (Ahlfors, Moebius transformations in several dimensions,
 * 1981), onto `out`, renormalized against rounding.
 */
function moebius(s: Float64Array, cx: number, cy: number, cz: number, out: Float64Array): void {
  const cc = cx * cx + cy * cy + cz * cz;
  for (let i = 0; i < s.length; i += 3) {
    const dx = s[i]! - cx, dy = s[i + 1]! - cy, dz = s[i + 2]! - cz, dd = dx * dx + dy * dy + dz * dz;
    const x = (1 - cc) * dx - dd * cx, y = (1 - cc) * dy - dd * cy, z = (1 - cc) * dz - dd * cz;
    const l = Math.hypot(x, y, z);
    out[i] = x / l; out[i + 1] = y / l; out[i + 2] = z / l;
  }
}

/**
 * Re-centering: T_c with c half the vertices' mean, halved until no more triangles are turned
 * over (up to 5 halvings), repeated while the mean is off the center by 1e-3 (up to 4 times).
 */
function recenter(s: Float64Array, indices: Uint32Array, scratch: Float64Array, before: number): void {
  const n = s.length / 3;
  for (let round = 0; round < 4; round++) {
    let mx = 0, my = 0, mz = 0;
    for (let i = 0; i < s.length; i += 3) { mx += s[i]!; my += s[i + 1]!; mz += s[i + 2]!; }
    mx /= 2 * n; my /= 2 * n; mz /= 2 * n;
    if (Math.hypot(mx, my, mz) < 5e-4) return;
    let moved = false;
    for (let k = 0; k < 5 && !moved; k++, mx /= 2, my /= 2, mz /= 2) {
      moebius(s, mx, my, mz, scratch);
      if (flipCount(scratch, indices) <= before) { s.set(scratch); moved = true; }
    }
    if (!moved) return;
  }
}

/**
 * Unit positions for a closed, consistently oriented genus-0 mesh's vertices that embed it on
 * the sphere (see the module comment). Refused (field 'mesh'): a mesh that is not closed and
 * oriented, a vertex in no triangle, genus other than 0 (named, from V - E + F = 2 - 2g); an
 * embedding that ends with flipped triangles, naming how many (field 'mesh'); a bad start
 * (field 'start') or iteration count ('iterations').
 */
export function sphericalEmbedding(mesh: TriangleMesh, options: SphericalEmbeddingOptions = {}): Float64Array {
  const n = requireMesh(mesh);
  const adjacency = meshAdjacency(mesh.indices, 'mesh');
  const used = new Uint8Array(n);
  for (let i = 0; i < mesh.indices.length; i++) used[mesh.indices[i]!] = 1;
  const unused = used.indexOf(0);
  if (unused >= 0) throw new InvalidInputError('mesh', `vertex ${unused} is in no triangle`, 'invalid', { vertex: unused });
  const chi = n - adjacency.edgeCount + mesh.indices.length / 3;
  if (chi !== 2) {
    throw new InvalidInputError('mesh', `is not genus 0 (a sphere's topology): V - E + F = ${chi}, genus ${(2 - chi) / 2} (a handle or hole through it)`, 'invalid', { genus: (2 - chi) / 2 });
  }
  const iterations = options.iterations === undefined ? 100 : requireInteger(options.iterations, 0, 100_000, 'iterations');
  const h = neighbourhoods(mesh.indices, n);
  const s = new Float64Array(3 * n);
  if (options.start !== undefined) {
    const start = options.start;
    if (!(start instanceof Float64Array) || start.length !== 3 * n) throw new InvalidInputError('start', `must be a Float64Array of ${3 * n} numbers (3 a vertex)`);
    for (let v = 0; v < n; v++) {
      const l = Math.hypot(start[3 * v]!, start[3 * v + 1]!, start[3 * v + 2]!);
      if (!(l > 0) || !Number.isFinite(l)) throw new InvalidInputError('start', `vertex ${v} must be a finite, non-zero direction`, 'invalid', { vertex: v });
      for (let d = 0; d < 3; d++) s[3 * v + d] = start[3 * v + d]! / l;
    }
  } else if (!centralStart(mesh, s)) {
    tutteStart(mesh.indices, n, h, s);
  }
  relax(s, mesh.indices, h, iterations, requireProgress(options.onProgress));
  // turned over (det < -NEAR_ZERO) and too thin to tell (|det| <= NEAR_ZERO: what a long thin part crowds into)
  let flipped = 0, thin = 0, first = -1;
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const d = orient(s, mesh.indices[t]!, s, mesh.indices[t + 1]!, s, mesh.indices[t + 2]!);
    if (d > NEAR_ZERO) continue;
    if (d < -NEAR_ZERO) flipped++; else thin++;
    if (first < 0) first = t / 3;
  }
  if (flipped + thin > 0) {
    throw new InvalidInputError('mesh', `the relaxed embedding on the sphere ends with ${flipped} of ${mesh.indices.length / 3} triangles turned over and ${thin} too thin to tell (|det| <= 1e-12, as a long part a few edges around crowds; the first is triangle ${first})`,
      'invalid', { flipped, thin, triangle: first });
  }
  const turns = sphereFlips(s, mesh.indices).area / (4 * Math.PI);
  if (Math.abs(turns - 1) > 1e-6) throw new InvalidInputError('mesh', `the relaxed embedding covers the sphere ${turns.toPrecision(10)} times, not once (its triangles collapsed toward a point)`);
  return s;
}

/**
 * The relaxation sweeps (module comment), each vertex moved halfway to the normalized mean of
 * its neighbours, v <- (v + m) / |v + m| with m their mean (inside the ball: where the
 * neighbours surround v evenly, m is near 0 and v stays, instead of jumping to wherever a
 * tiny m points), halved back up to three times where that would turn a triangle over;
 * re-centered after every sweep; stops early once no vertex moves by 1e-7. While no triangle is
 * turned over (a Tutte start), a move is kept when it turns none over; from a start with some,
 * when it turns no more over at that vertex.
 */
function relax(s: Float64Array, indices: Uint32Array, h: Neighbourhoods, iterations: number, onProgress?: ProgressCallback): void {
  const n = s.length / 3, scratch = new Float64Array(s.length);
  let flipped = flipCount(s, indices);
  if (iterations > 0) recenter(s, indices, scratch, flipped);
  for (let sweep = 0; sweep < iterations; sweep++) {
    let moved = 0;
    for (let v = 0; v < n; v++) {
      const vx = s[3 * v]!, vy = s[3 * v + 1]!, vz = s[3 * v + 2]!, count = h.first[v + 1]! - h.first[v]!;
      let tx = 0, ty = 0, tz = 0;
      for (let e = h.first[v]!; e < h.first[v + 1]!; e++) { const w = 3 * h.next[e]!; tx += s[w]!; ty += s[w + 1]!; tz += s[w + 2]!; }
      tx = vx + tx / count; ty = vy + ty / count; tz = vz + tz / count;
      let l = Math.hypot(tx, ty, tz);
      if (!(l > 0)) continue;
      tx /= l; ty /= l; tz /= l;
      const before = flipped === 0 ? 0 : flipsAround(v, vx, vy, vz, s, indices, h);
      for (let k = 0; k < 4; k++) {
        if (flipsAround(v, tx, ty, tz, s, indices, h) <= before) {
          s[3 * v] = tx; s[3 * v + 1] = ty; s[3 * v + 2] = tz;
          moved = Math.max(moved, Math.hypot(tx - vx, ty - vy, tz - vz));
          break;
        }
        // halfway back toward where it was
        tx += vx; ty += vy; tz += vz;
        l = Math.hypot(tx, ty, tz);
        tx /= l; ty /= l; tz /= l;
      }
    }
    if (flipped > 0) flipped = flipCount(s, indices);
    recenter(s, indices, scratch, flipped);
    onProgress?.(moved < 1e-7 ? iterations : sweep + 1, iterations);
    if (moved < 1e-7) break;
  }
}
