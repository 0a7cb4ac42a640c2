/**
 * The shape section of npm run bench: radial resampling at 64 x 128 rays of a 100k-triangle
 * star-shaped blob and axial resampling at 64 slices x 128 rays of a 100k-triangle vase, each
 * through the engine's uniform grid (the default) side by side with the brute force
 * (spatialIndex: false, every ray against every triangle: what one writes first), then
 * blendShapes over 100k vertices. The two ways must give the same resampled meshes, or the
 * run fails; the goal (radial under 200 ms) is reported, never asserted. The brute
 * force takes half a minute at these counts, so it is checked and timed once at 16 x 32 rays and
 * scaled by the ray count; the grid is timed by interleaved rounds.
 */
import {
  axialResample, blendShapes, mergeBySheets, mergeOnSphere, radialResample, sphericalEmbedding, type SheetsMerge, type SphericalMerge, type TriangleMesh,
} from '../src/engine/index';
import { shapeSample } from '../src/document/index';
import { compareMany, cpuNow, met, mulberry32, printGrid, times } from './harness';

const RADIAL_GOAL_MS = 200;
const AGREEMENT = 1e-8;            // max |grid - brute| / the mesh's size (merged hits may differ by 1e-9 of it)
const RAYS = { latitudes: 64, longitudes: 128 };
const AXIAL = { axis: [[0, 0, 0.05], [0, 0, 3.95]], orientation: [1, 0, 0], slices: 64, rays: 128 };
// the brute force tests every ray against every triangle (34 s a call at the full counts here): it is checked and timed at
// 16 x 32 rays (16 slices x 32 rays), and its time scaled by the ray count (its cost is rays x triangles, exactly)
const BRUTE_RAYS = { latitudes: 16, longitudes: 32 };
const BRUTE_AXIAL = { ...AXIAL, slices: 16, rays: 32 };

type Radius = (x: number, y: number, z: number) => number;
const BLOB: Radius = (x, y, z) => 1 + 0.25 * Math.sin(3 * x + 1) * Math.cos(2 * y) + 0.15 * z * z;

/** A closed latitude-longitude surface r(direction) direction, 2 segments x rings triangles. */
function blob(rings: number, segments: number, r: Radius = BLOB): TriangleMesh {
  const positions = new Float64Array(3 * (2 + rings * segments));
  positions.set([0, 0, r(0, 0, 1)], 0);
  for (let k = 1; k <= rings; k++) for (let j = 0; j < segments; j++) {
    const th = (Math.PI * k) / (rings + 1), ph = (2 * Math.PI * j) / segments;
    const x = Math.sin(th) * Math.cos(ph), y = Math.sin(th) * Math.sin(ph), z = Math.cos(th), s = r(x, y, z);
    positions.set([s * x, s * y, s * z], 3 * (1 + (k - 1) * segments + j));
  }
  positions.set([0, 0, -r(0, 0, -1)], positions.length - 3);
  const tris: number[] = [];
  const at = (k: number, j: number) => 1 + (k - 1) * segments + (j % segments), south = 1 + rings * segments;
  for (let j = 0; j < segments; j++) tris.push(0, at(1, j), at(1, j + 1), at(rings, j), south, at(rings, j + 1));
  for (let k = 1; k < rings; k++) for (let j = 0; j < segments; j++) {
    tris.push(at(k, j), at(k + 1, j), at(k + 1, j + 1), at(k, j), at(k + 1, j + 1), at(k, j + 1));
  }
  return { positions, indices: Uint32Array.from(tris) };
}

/** An open vase about z from 0 to 4: radius 1 + 0.3 sin(2 z), rings x around quads. */
function vase(rings: number, around: number): TriangleMesh {
  const positions = new Float64Array(3 * rings * around);
  for (let i = 0; i < rings; i++) for (let j = 0; j < around; j++) {
    const z = (4 * i) / (rings - 1), a = (2 * Math.PI * j) / around, r = 1 + 0.3 * Math.sin(2 * z);
    positions.set([r * Math.cos(a), r * Math.sin(a), z], 3 * (i * around + j));
  }
  const tris: number[] = [];
  for (let i = 0; i + 1 < rings; i++) for (let j = 0; j < around; j++) {
    const a = i * around + j, b = i * around + ((j + 1) % around);
    tris.push(a, b, b + around, a, b + around, a + around);
  }
  return { positions, indices: Uint32Array.from(tris) };
}

function maxDiff(a: Float64Array, b: Float64Array): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
}

function once(f: () => unknown): number {
  const start = cpuNow();
  f();
  return cpuNow() - start;
}

const ms = (x: number) => `${x.toFixed(x < 10 ? 2 : 0)} ms`;

export function shapeBench(): void {
  console.log('\n--- shape: radial and axial resampling of 100k-triangle meshes, grid vs brute force; blend shapes ---');
  const star = blob(224, 224);         // 2 x 224 x 224 = 100 352 triangles
  const pot = vase(197, 256);          // 2 x 196 x 256 = 100 352 triangles
  const starTriangles = star.indices.length / 3, potTriangles = pot.indices.length / 3;
  const center = [0.05, -0.02, 0.01];
  const radialGrid = radialResample(star, center, BRUTE_RAYS);
  let radialBrute!: TriangleMesh, axialBrute!: TriangleMesh;
  const radialScale = (2 + RAYS.latitudes * RAYS.longitudes) / (2 + BRUTE_RAYS.latitudes * BRUTE_RAYS.longitudes);
  const axialScale = (AXIAL.slices * AXIAL.rays) / (BRUTE_AXIAL.slices * BRUTE_AXIAL.rays);
  const tRadialBrute = radialScale * once(() => { radialBrute = radialResample(star, center, { ...BRUTE_RAYS, spatialIndex: false }); });
  const axialGrid = axialResample(pot, BRUTE_AXIAL);
  const tAxialBrute = axialScale * once(() => { axialBrute = axialResample(pot, { ...BRUTE_AXIAL, spatialIndex: false }); });
  const radialAgree = maxDiff(radialGrid.positions, radialBrute.positions) / 2;   // the blob is about 2 across
  const axialAgree = maxDiff(axialGrid.positions, axialBrute.positions) / 4;
  const ok = radialAgree <= AGREEMENT && axialAgree <= AGREEMENT;
  printGrid('18. Same results (correctness; a NO fails the run)', ['measure', 'value', 'goal', 'met?'], [
    [`radialResample grid vs brute force, ${BRUTE_RAYS.latitudes} x ${BRUTE_RAYS.longitudes} rays: max |difference| / size`, radialAgree.toExponential(1), `<= ${AGREEMENT}`, met(radialAgree <= AGREEMENT)],
    [`axialResample grid vs brute force, ${BRUTE_AXIAL.slices} x ${BRUTE_AXIAL.rays} rays: max |difference| / size`, axialAgree.toExponential(1), `<= ${AGREEMENT}`, met(axialAgree <= AGREEMENT)],
  ], [
    `blob: ${starTriangles} triangles, r = 1 + 0.25 sin(3x + 1) cos(2y) + 0.15 z^2 on a 224 x 224 latitude-longitude grid; center ${center.join(', ')}.`,
    `vase: ${potTriangles} triangles, open, radius 1 + 0.3 sin(2z), z in [0, 4]; axis (0, 0, 0.05) to (0, 0, 3.95).`,
  ]);
  if (!ok) {
    console.error('\nFAIL (section 18): the grid and the brute force do not give the same resampling, so no comparison would be fair.');
    process.exitCode = 1;
    return;
  }
  const TIMING = { warmupMs: 300, roundMs: 150, rounds: 5 };
  const [tRadial, tAxial] = compareMany([
    { ops: 1, run: () => radialResample(star, center, RAYS).positions[3]! },
    { ops: 1, run: () => axialResample(pot, AXIAL).positions[3]! },
  ], TIMING).map((x) => x / 1e6);
  // blend shapes: 100k vertices, 8 targets at once, into one out
  const random = mulberry32(12);
  const base = new Float64Array(300_000).map(() => random());
  const targets = Array.from({ length: 8 }, () => base.map((x) => x + 0.1 * (random() - 0.5)));
  const weights = [0.5, 0.25, 0, 0.1, 0.3, 0.05, 0.2, 0.7];
  const out = new Float64Array(base.length);
  const [tBlend] = compareMany([{ ops: 1, run: () => blendShapes(base, targets, weights, out)[0]! }], TIMING).map((x) => x / 1e6);
  printGrid('19. Resampling a 100k-triangle mesh (ms, CPU time)', ['measure', 'grid', 'brute force', 'brute/grid', 'goal', 'met?'], [
    [`radialResample, ${RAYS.latitudes} x ${RAYS.longitudes} rays (grid built each call)`, ms(tRadial!), ms(tRadialBrute), times(tRadialBrute / tRadial!), `<= ${RADIAL_GOAL_MS} ms`, met(tRadial! <= RADIAL_GOAL_MS)],
    [`axialResample, ${AXIAL.slices} slices x ${AXIAL.rays} rays (grid built each call)`, ms(tAxial!), ms(tAxialBrute), times(tAxialBrute / tAxial!), 'info', '-'],
    ['blendShapes, 100k vertices, 8 targets', ms(tBlend!), '-', '-', 'info', '-'],
  ], [
    'grid: median of 5 interleaved rounds of process CPU time after warm-up (bench/harness.ts); brute force: one call at',
    `16 x 32 rays, times ${radialScale.toFixed(1)} (radial) and ${axialScale.toFixed(1)} (axial), the ratio of ray counts.`,
  ]);
  shapeMergeBench();
}

const MERGE_GOAL_MS = 2000;   // the goal: two 5 000-triangle genus-0 meshes under 2 s

/** `mesh` turned by `angle` about the axis (0.36, 0.48, 0.8) through the origin (no direction shared with an unturned blob). */
function turned(mesh: TriangleMesh, angle: number): TriangleMesh {
  const k = [0.36, 0.48, 0.8], c = Math.cos(angle), s = Math.sin(angle), p = new Float64Array(mesh.positions.length);
  for (let i = 0; i < p.length; i += 3) {
    const x = mesh.positions[i]!, y = mesh.positions[i + 1]!, z = mesh.positions[i + 2]!;
    const kv = (k[0]! * x + k[1]! * y + k[2]! * z) * (1 - c);
    p[i] = x * c + (k[1]! * z - k[2]! * y) * s + k[0]! * kv;
    p[i + 1] = y * c + (k[2]! * x - k[0]! * z) * s + k[1]! * kv;
    p[i + 2] = z * c + (k[0]! * y - k[1]! * x) * s + k[2]! * kv;
  }
  return { positions: p, indices: mesh.indices };
}

/**
 * The brute force the chapter's candidate lists avoid: every arc of A against every arc of B
 * on the unit sphere (directions from the origin), counting crossings (the planes of two
 * great circles meet along n_a x n_b; +-that is a crossing when within both arcs).
 */
function allPairsCrossings(a: TriangleMesh, b: TriangleMesh): number {
  const arcs = (m: TriangleMesh): Float64Array => {
    const seen = new Set<number>(), out: number[] = [], p = m.positions, n = p.length / 3;
    const unit = (v: number) => { const l = Math.hypot(p[3 * v]!, p[3 * v + 1]!, p[3 * v + 2]!); return [p[3 * v]! / l, p[3 * v + 1]! / l, p[3 * v + 2]! / l]; };
    for (let t = 0; t < m.indices.length; t += 3) for (let e = 0; e < 3; e++) {
      const u = m.indices[t + e]!, w = m.indices[t + ((e + 1) % 3)]!, key = Math.min(u, w) * n + Math.max(u, w);
      if (seen.has(key)) continue;
      seen.add(key);
      const [px, py, pz] = unit(u), [qx, qy, qz] = unit(w);
      out.push(px!, py!, pz!, qx!, qy!, qz!, py! * qz! - pz! * qy!, pz! * qx! - px! * qz!, px! * qy! - py! * qx!);   // p, q, p x q
    }
    return Float64Array.from(out);
  };
  const A = arcs(a), B = arcs(b);
  let count = 0;
  for (let i = 0; i < A.length; i += 9) {
    const px = A[i]!, py = A[i + 1]!, pz = A[i + 2]!, qx = A[i + 3]!, qy = A[i + 4]!, qz = A[i + 5]!;
    const nx = A[i + 6]!, ny = A[i + 7]!, nz = A[i + 8]!;
    for (let j = 0; j < B.length; j += 9) {
      const rx = B[j]!, ry = B[j + 1]!, rz = B[j + 2]!, sx = B[j + 3]!, sy = B[j + 4]!, sz = B[j + 5]!;
      // B's ends on one side of A's great circle: no crossing (most pairs stop here)
      if ((rx * nx + ry * ny + rz * nz) * (sx * nx + sy * ny + sz * nz) >= 0) continue;
      const mx = B[j + 6]!, my = B[j + 7]!, mz = B[j + 8]!;
      let x = ny * mz - nz * my, y = nz * mx - nx * mz, z = nx * my - ny * mx;
      if (x * (px + qx) + y * (py + qy) + z * (pz + qz) < 0) { x = -x; y = -y; z = -z; }
      // x within arc p q: (p x x) . n >= 0 and (x x q) . n >= 0; then within arc r s likewise
      if ((py * z - pz * y) * nx + (pz * x - px * z) * ny + (px * y - py * x) * nz < 0) continue;
      if ((y * qz - z * qy) * nx + (z * qx - x * qz) * ny + (x * qy - y * qx) * nz < 0) continue;
      if ((ry * z - rz * y) * mx + (rz * x - rx * z) * my + (rx * y - ry * x) * mz < 0) continue;
      if ((y * sz - z * sy) * mx + (z * sx - x * sz) * my + (x * sy - y * sx) * mz < 0) continue;
      count++;
    }
  }
  return count;
}

const LUMP: Radius = (x, y, z) => 1.3 + 0.2 * Math.cos(2 * x - y) - 0.1 * z;

/**
 * The sphere merge (mergeOnSphere) of two blobs in general position: 5 000 triangles each
 * (the goal, with the all-pairs brute force beside it: the same crossings, or the run
 * fails) and 10 000 each; what each method makes, vertices and triangles.
 */
export function shapeMergeBench(): void {
  const a5 = blob(50, 50), b5 = turned(blob(49, 51, LUMP), 0.7);
  const a10 = blob(70, 72), b10 = turned(blob(69, 73, LUMP), 0.7);
  const centers = { centerA: [0, 0, 0], centerB: [0, 0, 0] };
  const m5 = mergeOnSphere(a5, b5, centers), m10 = mergeOnSphere(a10, b10, centers);
  let brute = 0;
  const tBrute = once(() => { brute = allPairsCrossings(a5, b5); });
  const same = brute === m5.crossings && m5.perturbations === 0;
  printGrid('19b. Same crossings (correctness; a NO fails the run)', ['measure', 'merge', 'all pairs', 'met?'], [
    [`crossings of ${a5.indices.length / 3} and ${b5.indices.length / 3}-triangle blobs`, String(m5.crossings), String(brute), met(same)],
  ]);
  if (!same) {
    console.error('\nFAIL (section 19b): the merge and the all-pairs brute force do not find the same crossings.');
    process.exitCode = 1;
    return;
  }
  const TIMING = { warmupMs: 400, roundMs: 400, rounds: 5 };
  const [t5, t10] = compareMany([
    { ops: 1, run: () => mergeOnSphere(a5, b5, centers).crossings },
    { ops: 1, run: () => mergeOnSphere(a10, b10, centers).crossings },
  ], TIMING).map((x) => x / 1e6);
  const tri = (m: TriangleMesh) => String(m.indices.length / 3), ver = (m: TriangleMesh) => String(m.positions.length / 3);
  printGrid('19c. Sphere merge (ms, CPU time; counts)', ['meshes', 'A verts / tris', 'B verts / tris', 'merged verts / tris', 'new verts', 'merge', 'all-pairs crossings', 'goal', 'met?'], [
    ['5k + 5k blobs', `${ver(a5)} / ${tri(a5)}`, `${ver(b5)} / ${tri(b5)}`, `${ver(m5.a)} / ${tri(m5.a)}`, String(m5.crossings), ms(t5!), ms(tBrute), `<= ${MERGE_GOAL_MS} ms`, met(t5! <= MERGE_GOAL_MS)],
    ['10k + 10k blobs', `${ver(a10)} / ${tri(a10)}`, `${ver(b10)} / ${tri(b10)}`, `${ver(m10.a)} / ${tri(m10.a)}`, String(m10.crossings), ms(t10!), '-', 'info', '-'],
  ], [
    'merge: projection and checks of both meshes, the union, the map back; median of 5 interleaved rounds. all pairs: one call,',
    'counting crossings only (no union, no map back). new verts: the crossings (every vertex of A and of B is kept as it is).',
  ]);
  methodsBench(a5, b5, a10, b10);
}

/**
 * What each correspondence method makes of the same pairs, vertices and triangles (the issue's
 * counter), and its CPU time for one call: radial resampling (a UV sphere of rays, the same for
 * any pair), the sphere merge (every vertex of both kept, one more a crossing of their arcs),
 * recursive sheets (vertices paired along matched paths, new ones only where the counts or the
 * edges differ); for the mug, which is not star-shaped, the sphere merge of its relaxed
 * embedding.
 */
function methodsBench(a5: TriangleMesh, b5: TriangleMesh, a10: TriangleMesh, b10: TriangleMesh): void {
  const centers = { centerA: [0, 0, 0], centerB: [0, 0, 0] };
  const rows: string[][] = [];
  const row = (pair: string, method: string, a: TriangleMesh, b: TriangleMesh, out: TriangleMesh, created: number, t: number) => {
    const n = out.positions.length / 3;
    rows.push([pair, method, `${n} / ${out.indices.length / 3}`, `${n - a.positions.length / 3} / ${n - b.positions.length / 3}`, String(created), ms(t)]);
  };
  let radial!: TriangleMesh;
  const tRadial = once(() => { radial = radialResample(a5, [0, 0, 0], RAYS); radialResample(b5, [0, 0, 0], RAYS); });
  rows.push(['5k + 5k blobs', `radialResample, ${RAYS.latitudes} x ${RAYS.longitudes} rays (both)`, `${radial.positions.length / 3} / ${radial.indices.length / 3}`, 'all resampled', String(radial.positions.length / 3), ms(tRadial)]);
  for (const [pair, a, b] of [['5k + 5k blobs', a5, b5], ['10k + 10k blobs', a10, b10]] as const) {
    let sphere!: SphericalMerge, sheets!: SheetsMerge;
    const tSphere = once(() => { sphere = mergeOnSphere(a, b, centers); });
    row(pair, 'mergeOnSphere', a, b, sphere.a, sphere.crossings, tSphere);
    const tSheets = once(() => { sheets = mergeBySheets(a, b); });
    row(pair, 'mergeBySheets', a, b, sheets.a, sheets.created, tSheets);
  }
  const cup = shapeSample('mug', 3).mesh, ball = a5;
  let embedding!: Float64Array, cupSphere!: SphericalMerge, cupSheets!: SheetsMerge;
  const tEmbed = once(() => { embedding = sphericalEmbedding(cup); });
  const tCupSphere = once(() => { cupSphere = mergeOnSphere(cup, ball, { sphereA: embedding, centerB: [0, 0, 0] }); });
  const cupPair = `mug ${cup.indices.length / 3} + blob ${ball.indices.length / 3}`;
  row(cupPair, `sphericalEmbedding (${ms(tEmbed)}) + mergeOnSphere`, cup, ball, cupSphere.a, cupSphere.crossings, tEmbed + tCupSphere);
  const tCupSheets = once(() => { cupSheets = mergeBySheets(cup, ball); });
  row(cupPair, 'mergeBySheets', cup, ball, cupSheets.a, cupSheets.created, tCupSheets);
  printGrid('19d. Correspondence methods side by side (counts; CPU time of one call)', ['pair', 'method', 'verts / tris', 'added to A / B', 'new to both', 'time'], rows, [
    `blobs as in 19c (A ${a5.positions.length / 3} and ${a10.positions.length / 3} vertices); the mug: ${cup.positions.length / 3} vertices, thick wall, no handle.`,
    'added to A / B: vertices of the result less those of A (of B). Sheets pair vertices of A with vertices of B, so both counts are low.',
    'new to both: vertices neither original has (the sphere merge\'s crossings; for sheets those on an edge or face of both; for rays every sample).',
  ]);
}
