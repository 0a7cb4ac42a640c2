/**
 * The paths section of npm run bench: smoothing 100 000 digitized points one pass (the
 * engine's flat smoothers into a kept `out`) side by side with the loop a user would write
 * first (an array of { x, y, z } objects in, a new one out), and a path across a 200 000-
 * triangle terrain (a heightfield of sums of sines made here) by surfacePath with the mesh's
 * adjacency and normals built once, side by side with the brute force (every face tested
 * against the plane, the cut chained through a Map of edges: no adjacency). The sides must
 * give the same points first, or the run fails; goals are reported, never asserted. Then what
 * the once-per-mesh work costs, the other smoothers and a downhill path (information).
 */
import {
  createMeshAdjacency, downhillPath, smoothAverage, smoothAverageFlat, smoothCubicFlat, smoothPathByConvolutionFlat,
  surfacePath, vertexNormals, type TriangleMesh,
} from '../src/engine/index';
import { compareMany, met, mulberry32, printGrid, sci, times } from './harness';

const POINTS = 100_000;
const SMOOTH_GOAL_MS = 5;
const GRID = 316;                         // 316 x 316 cells, 2 triangles each: 199 712 triangles
const PATH_GOAL_MS = 20;
const AGREEMENT = 1e-12;
const TIMING = { warmupMs: 150, roundMs: 40, rounds: 9 };

const ms = (x: number) => (x >= 100 ? `${x.toFixed(0)} ms` : x >= 1 ? `${x.toFixed(2)} ms` : `${(x * 1000).toFixed(0)} us`);

/** A hand-drawn stroke: a wandering curve with pointer jitter, seeded. */
function stroke(count: number): Float64Array {
  const random = mulberry32(3), p = new Float64Array(3 * count);
  for (let i = 0; i < count; i++) {
    const t = i / count;
    p[3 * i] = 50 * Math.cos(7 * t) + 20 * t + 0.3 * (random() - 0.5);
    p[3 * i + 1] = 40 * Math.sin(11 * t) + 0.3 * (random() - 0.5);
    p[3 * i + 2] = 5 * Math.sin(3 * t) + 0.3 * (random() - 0.5);
  }
  return p;
}

interface P { x: number; y: number; z: number }

/** What a user writes first: objects in, a new array of new objects out, 1/4 1/2 1/4, the ends kept. */
function naiveAverage(points: readonly P[]): P[] {
  const out: P[] = [{ ...points[0]! }];
  for (let i = 1; i + 1 < points.length; i++) {
    const a = points[i - 1]!, b = points[i]!, c = points[i + 1]!;
    out.push({ x: a.x / 4 + b.x / 2 + c.x / 4, y: a.y / 4 + b.y / 2 + c.y / 4, z: a.z / 4 + b.z / 2 + c.z / 4 });
  }
  out.push({ ...points[points.length - 1]! });
  return out;
}

/** A terrain: heights of sums of sines on a GRID x GRID heightfield over [-50, 50]^2. */
function terrain(): TriangleMesh {
  const n = GRID, positions = new Float64Array((n + 1) * (n + 1) * 3), indices = new Uint32Array(n * n * 6);
  for (let j = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++) {
      const x = -50 + (100 * i) / n, z = -50 + (100 * j) / n, o = 3 * (j * (n + 1) + i);
      positions[o] = x; positions[o + 2] = z;
      positions[o + 1] = 3 * Math.sin(0.11 * x) * Math.cos(0.07 * z) + 1.5 * Math.sin(0.23 * x + 0.31 * z) + 0.5 * Math.cos(0.53 * z - 0.2 * x);
    }
  }
  let k = 0;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      indices[k++] = a; indices[k++] = c; indices[k++] = b;
      indices[k++] = a; indices[k++] = d; indices[k++] = c;
    }
  }
  return { positions, indices };
}

/**
 * The brute force: the same plane and the same rule for the sides of a vertex (so the two give
 * the same points), but every face tested against it, the crossed edges of the cut faces put in
 * a Map from edge to faces, and the cut chained through the Map from `from`; the stretch from
 * `from` to `to` (one chain: the terrain is open, so the cut runs boundary to boundary).
 */
function bruteSurfacePath(mesh: TriangleMesh, normals: Float64Array, from: number, to: number): Float64Array {
  const p = mesh.positions, idx = mesh.indices, V = p.length / 3;
  const a = 3 * from, b = 3 * to;
  const cx = p[b]! - p[a]!, cy = p[b + 1]! - p[a + 1]!, cz = p[b + 2]! - p[a + 2]!;
  const sx = normals[a]! + normals[b]!, sy = normals[a + 1]! + normals[b + 1]!, sz = normals[a + 2]! + normals[b + 2]!;
  let nx = cy * sz - cz * sy, ny = cz * sx - cx * sz, nz = cx * sy - cy * sx;
  const l = Math.hypot(nx, ny, nz);
  nx /= l; ny /= l; nz /= l;
  const eps = 1e-12 * (Math.hypot(cx, cy, cz) + Math.max(Math.hypot(p[a]!, p[a + 1]!, p[a + 2]!), Math.hypot(p[b]!, p[b + 1]!, p[b + 2]!)));
  const side = (v: number) => {
    if (v === from || v === to) return 0;
    const d = nx * (p[3 * v]! - p[a]!) + ny * (p[3 * v + 1]! - p[a + 1]!) + nz * (p[3 * v + 2]! - p[a + 2]!);
    return Math.abs(d) <= eps ? 0 : d;
  };
  const faces = new Map<number, number[]>();   // edge key -> the cut faces that cross it
  const cut = new Map<number, [number, number]>();   // face -> its two crossed edge keys
  for (let f = 0; f < idx.length / 3; f++) {
    const keys: number[] = [];
    for (let e = 0; e < 3; e++) {
      const u = idx[3 * f + e]!, w = idx[3 * f + ((e + 1) % 3)]!;
      if ((side(u) < 0) !== (side(w) < 0)) keys.push(Math.min(u, w) * V + Math.max(u, w));
    }
    if (keys.length !== 2) continue;
    cut.set(f, [keys[0]!, keys[1]!]);
    for (const key of keys) faces.set(key, [...(faces.get(key) ?? []), f]);
  }
  const point = (key: number): number[] => {
    let u = Math.floor(key / V), w = key % V, du = side(u), dw = side(w);
    if (du >= 0) { [u, w] = [w, u]; [du, dw] = [dw, du]; }
    if (dw === 0) return [p[3 * w]!, p[3 * w + 1]!, p[3 * w + 2]!];
    const t = du / (du - dw);
    return [0, 1, 2].map((d) => p[3 * u + d]! + t * (p[3 * w + d]! - p[3 * u + d]!));
  };
  const touches = (key: number, v: number) => Math.floor(key / V) === v || key % V === v;
  // walk the chain from an edge at `from` both ways, to the boundary
  const start = [...faces.keys()].find((key) => touches(key, from))!;
  const chain = [start];
  faces.get(start)!.forEach((first, direction) => {
    const part: number[] = [];
    let face = first, key = start;
    for (;;) {
      const [k0, k1] = cut.get(face)!;
      key = k0 === key ? k1 : k0;
      part.push(key);
      const next = faces.get(key)!.find((g) => g !== face);
      if (next === undefined) break;
      face = next;
    }
    // the first way goes before the start edge (reversed), the second after it
    if (direction === 0) chain.unshift(...part.reverse()); else chain.push(...part);
  });
  const tag = (key: number) => (touches(key, from) ? 1 : touches(key, to) ? 2 : 0);
  // the stretch between the last crossing at from and the first at to (or the other way round)
  let i = 0;
  while (i < chain.length && tag(chain[i]!) === 0) i++;
  const first = tag(chain[i]!);
  let j = i;
  while (j < chain.length && tag(chain[j]!) !== 3 - first) j++;
  let k = j - 1;
  while (tag(chain[k]!) === 0) k--;
  const between = chain.slice(k + 1, j).map(point);
  const out = [[p[a]!, p[a + 1]!, p[a + 2]!], ...(first === 1 ? between : between.reverse()), [p[b]!, p[b + 1]!, p[b + 2]!]];
  const dedup = out.filter((q, m) => m === 0 || q[0] !== out[m - 1]![0] || q[1] !== out[m - 1]![1] || q[2] !== out[m - 1]![2]);
  return Float64Array.from(dedup.flat());
}

function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return Infinity;
  let worst = 0;
  for (let k = 0; k < a.length; k++) worst = Math.max(worst, Math.abs(a[k]! - b[k]!));
  return worst;
}

export function pathsBench(): void {
  console.log('\n--- paths: smoothing 100k digitized points, a path across a 200k-triangle terrain, downhill ---');
  const flat = stroke(POINTS);
  const objects: P[] = [];
  for (let i = 0; i < POINTS; i++) objects.push({ x: flat[3 * i]!, y: flat[3 * i + 1]!, z: flat[3 * i + 2]! });
  const out = new Float64Array(flat.length);
  smoothAverageFlat(flat, {}, out);
  const naive = naiveAverage(objects);
  let smoothAgree = 0;
  for (let i = 0; i < POINTS; i++) {
    smoothAgree = Math.max(smoothAgree, Math.abs(naive[i]!.x - out[3 * i]!), Math.abs(naive[i]!.y - out[3 * i + 1]!), Math.abs(naive[i]!.z - out[3 * i + 2]!));
  }
  const mesh = terrain(), triangles = mesh.indices.length / 3;
  const adjacency = createMeshAdjacency(mesh), normals = vertexNormals(mesh);
  // corner to corner, near the diagonal: the longest kind of walk on this terrain
  const from = 5 * (GRID + 1) + 3, to = (GRID - 4) * (GRID + 1) + (GRID - 7);
  const ours = surfacePath(mesh, from, to, { adjacency, normals });
  const brute = bruteSurfacePath(mesh, normals, from, to);
  const pathAgree = maxDiff(ours, brute);
  const ok = smoothAgree <= AGREEMENT * 100 && pathAgree <= AGREEMENT * 100;
  printGrid('15. Same results (correctness; a NO fails the run)', ['measure', 'value', 'goal', 'met?'], [
    ['smoothAverageFlat vs the object loop: max |difference|', sci(smoothAgree), `<= ${sci(AGREEMENT * 100)}`, met(smoothAgree <= AGREEMENT * 100)],
    [`surfacePath vs the brute force: points ${ours.length / 3} / ${brute.length / 3}, max |difference|`, sci(pathAgree), `<= ${sci(AGREEMENT * 100)}`, met(pathAgree <= AGREEMENT * 100)],
  ], [
    `stroke: ${POINTS} points of a wandering curve (coordinates up to ~70) with +-0.15 seeded jitter.`,
    `terrain: ${GRID} x ${GRID} cells over [-50, 50]^2, ${triangles} triangles, heights sums of three sines; path from vertex ${from} to ${to} (corner to corner).`,
  ]);
  if (!ok) {
    console.error('\nFAIL (section 15): the engine and the plain alternatives do not give the same results, so no comparison would be fair.');
    process.exitCode = 1;
    return;
  }

  const cubicOut = new Float64Array(flat.length);
  const [tAverage, tNaive, tCubic, tList] = compareMany([
    { ops: 1, run: () => smoothAverageFlat(flat, {}, out)[3]! },
    { ops: 1, run: () => naiveAverage(objects)[1]!.x },
    { ops: 1, run: () => smoothCubicFlat(flat, {}, cubicOut)[3]! },
    { ops: 1, run: () => smoothAverage(LIST)[1]![0]! },
  ], TIMING).map((x) => x / 1e6);
  const [tConvolution] = compareMany([
    { ops: 1, run: () => smoothPathByConvolutionFlat(flat, { kernel: 'gaussian', width: 0.01 })[3]! },
  ], { warmupMs: 100, roundMs: 100, rounds: 5 }).map((x) => x / 1e6);
  printGrid(`16. Smoothing ${POINTS / 1000}k points, one pass (ms)`, ['measure', 'inbetween', 'object loop', 'loop/ours', 'goal', 'met?'], [
    ['smoothAverageFlat(positions, {}, out)', ms(tAverage!), ms(tNaive!), times(tNaive! / tAverage!), `<= ${SMOOTH_GOAL_MS} ms`, met(tAverage! <= SMOOTH_GOAL_MS)],
    ['smoothCubicFlat(positions, {}, out) (parabolic ends)', ms(tCubic!), '-', times(tNaive! / tCubic!), `<= ${SMOOTH_GOAL_MS} ms`, met(tCubic! <= SMOOTH_GOAL_MS)],
    ['smoothAverage(list of [x, y, z]) (the contract\'s list in and out)', ms(tList!), '-', times(tNaive! / tList!), 'info', '-'],
    ['smoothPathByConvolutionFlat, gaussian, width ~3 point spacings', ms(tConvolution!), '-', '-', 'info', '-'],
  ], [
    'median of 9 interleaved rounds of process CPU time after warm-up (bench/harness.ts).',
    'object loop: { x, y, z } objects in, a new array of new objects out, 1/4 1/2 1/4 as the chapter writes it (what a user writes first).',
    'the list API copies the points into one Float64Array and hands back a view of 3 numbers a point: the copy and the views are its cost.',
    'convolution: chord lengths, then ~7 cells a point, two erf a cell (exact area weights).',
  ]);

  const [tPath, tBrute] = compareMany([
    { ops: 1, run: () => surfacePath(mesh, from, to, { adjacency, normals }).length },
    { ops: 1, run: () => bruteSurfacePath(mesh, normals, from, to).length },
  ], { warmupMs: 200, roundMs: 100, rounds: 7 }).map((x) => x / 1e6);
  const [tAdjacency, tNormals, tCold] = compareMany([
    { ops: 1, run: () => createMeshAdjacency(mesh).faceCount },
    { ops: 1, run: () => vertexNormals(mesh)[0]! },
    { ops: 1, run: () => surfacePath(mesh, from, to).length },
  ], { warmupMs: 200, roundMs: 100, rounds: 5 }).map((x) => x / 1e6);
  // dropped on the middle of a face of cell (250, 60), the face given or found
  const face = 2 * (60 * GRID + 250) + 1, corners = [0, 1, 2].map((k) => 3 * mesh.indices[3 * face + k]!);
  const drop = [0, 1, 2].map((d) => (mesh.positions[corners[0]! + d]! + mesh.positions[corners[1]! + d]! + mesh.positions[corners[2]! + d]!) / 3);
  const downhill = downhillPath(mesh, drop, { adjacency });
  const [tDownhill, tDownhillFace] = compareMany([
    { ops: 1, run: () => downhillPath(mesh, drop, { adjacency }).length },
    { ops: 1, run: () => downhillPath(mesh, drop, { adjacency, face }).length },
  ], { warmupMs: 100, roundMs: 60, rounds: 5 }).map((x) => x / 1e6);
  const sameDownhill = maxDiff(downhillPath(mesh, drop, { adjacency, face }), downhill) === 0;
  const lastY = downhill[downhill.length - 2]!;
  printGrid(`17. A path across a ${(triangles / 1000).toFixed(0)}k-triangle terrain (ms)`, ['measure', 'inbetween', 'brute force', 'brute/ours', 'goal', 'met?'], [
    [`surfacePath, adjacency and normals built (${ours.length / 3} points)`, ms(tPath!), ms(tBrute!), times(tBrute! / tPath!), `<= ${PATH_GOAL_MS} ms`, met(tPath! <= PATH_GOAL_MS)],
    ['  createMeshAdjacency(mesh), once a mesh', ms(tAdjacency!), '-', '-', 'info', '-'],
    ['  vertexNormals(mesh), once a shape', ms(tNormals!), '-', '-', 'info', '-'],
    ['  surfacePath with neither kept (builds both)', ms(tCold!), '-', '-', 'info', '-'],
    [`downhillPath from (${drop.map((x) => x.toFixed(2)).join(', ')}), adjacency built: ${downhill.length / 3} points, to y = ${lastY.toFixed(2)}`, ms(tDownhill!), '-', '-', 'info', '-'],
    [`  the same with options.face (the walk alone; same path: ${sameDownhill ? 'yes' : 'NO'})`, ms(tDownhillFace!), '-', '-', 'info', '-'],
  ], [
    'brute force: the same plane and sides, but every face tested and the cut chained through a Map of edges (no adjacency).',
    'downhill: the first row finds the start face over all faces; with options.face it is the walk alone.',
  ]);
}

/** The stroke as a list of [x, y, z] arrays, for the list API's row. */
const LIST: number[][] = (() => {
  const p = stroke(POINTS), list: number[][] = [];
  for (let i = 0; i < POINTS; i++) list.push([p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!]);
  return list;
})();

// npx tsx bench/paths.ts runs this section alone
if (process.argv[1]?.endsWith('paths.ts')) pathsBench();
