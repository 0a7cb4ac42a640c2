/**
 * The ffd section of npm run bench: free-form deformation of a 100k-vertex tube by a lattice
 * of 4 x 4 x 4 points (l = m = n = 3) with every control point moved, by the engine
 * (createFfd: registration and per-axis Bernstein weights once, then apply() = only the
 * tensor contraction over the control points as they are) side by side with the seed's
 * formula written naively (registration by the cross products, then the triple sum with
 * binomials by factorials and Math.pow, as the chapter prints it; timed on every 10th vertex
 * and scaled by 10, since the whole mesh would take seconds a round) and with a hand loop
 * (the contraction written for exactly this lattice over per-axis weights stored the same
 * way, one vertex at a time: the "tight hand-written loop"). The
 * sides must compute the same positions first, or the run fails; goals are reported, never
 * asserted. Then what registering costs, and apply() at other degrees (information).
 */
import {
  bernsteinWeights, createCurve, createCylindricalFfd, createCylindricalLattice, createFfd, createLattice, createLatticeTraversal,
  createPathMotion, easeLinear, ffdDeformer, registerPoints, type Lattice,
} from '../src/engine/index';
import { benchTube, TUBE_AROUND, TUBE_RINGS } from './tube';
import { compareMany, mulberry32, printGrid, sci, times, met } from './harness';

const RINGS = TUBE_RINGS, AROUND = TUBE_AROUND;
const APPLY_GOAL_MS = 10;
const NAIVE_GOAL = 20;                      // naive time / ours
const AGREEMENT = 1e-12;                    // max |ours - naive| / extent
const NAIVE_STRIDE = 10;                    // the naive side deforms every 10th vertex
const TIMING = { warmupMs: 200, roundMs: 60, rounds: 9 };



/** A lattice round the tube (slightly skew, so registration is the general one), every control point moved by up to 0.3. */
function movedLattice(divisions: [number, number, number], random: () => number): Lattice {
  const lattice = createLattice({ origin: [-1.3, -1.25, -0.2], axes: [[2.6, 0.05, 0], [0, 2.5, 0.05], [0.1, 0, 4.4]], divisions });
  for (let k = 0; k < lattice.controlPoints.length; k++) lattice.controlPoints[k]! += 0.6 * random() - 0.3;
  return lattice;
}

// ---------------------------------------------------------------------------------------------
// the other sides

function factorial(n: number): number {
  let f = 1;
  for (let k = 2; k <= n; k++) f *= k;
  return f;
}
const binomial = (n: number, k: number): number => factorial(n) / (factorial(k) * factorial(n - k));

/**
 * The seed's formula as it reads: s, t, u by the cross products (the three crosses made
 * once), then P(s, t, u) = sum_i C(l,i) (1-s)^(l-i) s^i (sum_j C(m,j) (1-t)^(m-j) t^j
 * (sum_k C(n,k) (1-u)^(n-k) u^k P_ijk)), the binomials and powers inside the sums; points
 * outside keep their place. Every `stride`-th vertex, into out[3 (v / stride) ..].
 */
function naive(lattice: Lattice, P: Float64Array, stride: number, out: Float64Array): Float64Array {
  const [S, T, U] = lattice.axes, P0 = lattice.origin, Q = lattice.controlPoints;
  const [l, m, n] = lattice.divisions;
  const cross = (a: ArrayLike<number>, b: ArrayLike<number>) => [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
  const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
  const TU = cross(T, U), US = cross(U, S), ST = cross(S, T);
  const dS = dot(TU, S), dT = dot(US, T), dU = dot(ST, U);
  const d = [0, 0, 0];
  for (let v = 0, w = 0; 3 * v < P.length; v += stride, w += 3) {
    d[0] = P[3 * v]! - P0[0]!; d[1] = P[3 * v + 1]! - P0[1]!; d[2] = P[3 * v + 2]! - P0[2]!;
    const s = dot(TU, d) / dS, t = dot(US, d) / dT, u = dot(ST, d) / dU;
    if (s < 0 || s > 1 || t < 0 || t > 1 || u < 0 || u > 1) {
      out[w] = P[3 * v]!; out[w + 1] = P[3 * v + 1]!; out[w + 2] = P[3 * v + 2]!;
      continue;
    }
    let x = 0, y = 0, z = 0;
    for (let i = 0; i <= l; i++) {
      let xi = 0, yi = 0, zi = 0;
      for (let j = 0; j <= m; j++) {
        let xj = 0, yj = 0, zj = 0;
        for (let k = 0; k <= n; k++) {
          const b = binomial(n, k) * Math.pow(1 - u, n - k) * Math.pow(u, k), q = 3 * ((i * (m + 1) + j) * (n + 1) + k);
          xj += b * Q[q]!; yj += b * Q[q + 1]!; zj += b * Q[q + 2]!;
        }
        const b = binomial(m, j) * Math.pow(1 - t, m - j) * Math.pow(t, j);
        xi += b * xj; yi += b * yj; zi += b * zj;
      }
      const b = binomial(l, i) * Math.pow(1 - s, l - i) * Math.pow(s, i);
      x += b * xi; y += b * yi; z += b * zi;
    }
    out[w] = x; out[w + 1] = y; out[w + 2] = z;
  }
  return out;
}

/**
 * The hand loop: per-axis weights stored flat (12 a vertex, from bernsteinWeights), then a
 * loop written for exactly l = m = n = 3 with every vertex inside (no index list, no checks,
 * no function call), one vertex at a time. Ours does two vertices at a time (each
 * displacement read once for both), which is why it can come out ahead of this.
 */
function handSetup(lattice: Lattice, P: Float64Array): Float64Array {
  const stu = registerPoints(lattice, P), weights = new Float64Array((P.length / 3) * 12), w = new Float64Array(4);
  for (let v = 0; v < P.length / 3; v++) {
    for (let a = 0; a < 3; a++) weights.set(bernsteinWeights(3, Math.min(1, Math.max(0, stu[3 * v + a]!)), w), 12 * v + 4 * a);
  }
  return weights;
}
function handApply(lattice: Lattice, W: Float64Array, P: Float64Array, out: Float64Array, D: Float64Array): number {
  const Q = lattice.controlPoints, R = lattice.restPoints;
  for (let k = 0; k < 192; k++) D[k] = Q[k]! - R[k]!;
  for (let v = 0; v < P.length / 3; v++) {
    const b = 12 * v, u0 = W[b + 8]!, u1 = W[b + 9]!, u2 = W[b + 10]!, u3 = W[b + 11]!;
    let x = 0, y = 0, z = 0;
    for (let i = 0, q = 0; i < 4; i++) {
      let xi = 0, yi = 0, zi = 0;
      for (let j = 0; j < 4; j++, q += 12) {
        const tj = W[b + 4 + j]!;
        xi += tj * (u0 * D[q]! + u1 * D[q + 3]! + u2 * D[q + 6]! + u3 * D[q + 9]!);
        yi += tj * (u0 * D[q + 1]! + u1 * D[q + 4]! + u2 * D[q + 7]! + u3 * D[q + 10]!);
        zi += tj * (u0 * D[q + 2]! + u1 * D[q + 5]! + u2 * D[q + 8]! + u3 * D[q + 11]!);
      }
      const si = W[b + i]!;
      x += si * xi; y += si * yi; z += si * zi;
    }
    const o = 3 * v;
    out[o] = P[o]! + x; out[o + 1] = P[o + 1]! + y; out[o + 2] = P[o + 2]! + z;
  }
  return out[0]!;
}

function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let worst = 0;
  for (let k = 0; k < a.length; k++) worst = Math.max(worst, Math.abs(a[k]! - b[k]!));
  return worst;
}

const ms = (x: number) => (x >= 100 ? `${x.toFixed(0)} ms` : `${x.toFixed(2)} ms`);

export function ffdBench(): void {
  const started = performance.now();
  console.log('\n--- ffd: inbetween createFfd vs the seed\'s formula written naively (binomials and powers) and a hand-written loop ---');
  const { positions: P } = benchTube();
  const lattice = movedLattice([3, 3, 3], mulberry32(5));
  const ffd = createFfd(lattice, P);
  const ours = ffd.apply(new Float64Array(P.length));
  const sub = new Float64Array(Math.ceil(P.length / 3 / NAIVE_STRIDE) * 3);
  naive(lattice, P, NAIVE_STRIDE, sub);
  const oursSub = new Float64Array(sub.length);
  for (let v = 0, w = 0; 3 * v < P.length; v += NAIVE_STRIDE, w += 3) oursSub.set(ours.subarray(3 * v, 3 * v + 3), w);
  let extent = 0;
  for (let k = 0; k < ours.length; k++) extent = Math.max(extent, Math.abs(ours[k]!));
  const naiveAgree = maxDiff(oursSub, sub) / extent;
  const deformer = ffdDeformer(lattice), oneAgree = maxDiff(deformer.apply(P, new Float64Array(P.length)), ours) / extent;
  const handWeights = handSetup(lattice, P), handOut = new Float64Array(P.length), D = new Float64Array(192);
  handApply(lattice, handWeights, P, handOut, D);
  const handAgree = maxDiff(handOut, ours) / extent;
  const ok = naiveAgree <= AGREEMENT && oneAgree <= AGREEMENT && handAgree <= AGREEMENT && ffd.outside.length === 0;
  printGrid('11. Same positions: 100k-vertex tube, 4 x 4 x 4 lattice, every control point moved (correctness; a NO fails the run)', [
    'measure', 'value', 'goal', 'met?',
  ], [
    [`max |ours - naive seed formula| / extent (every ${NAIVE_STRIDE}th vertex)`, sci(naiveAgree), `<= ${sci(AGREEMENT)}`, met(naiveAgree <= AGREEMENT)],
    ['max |createFfd.apply - ffdDeformer.apply| / extent', sci(oneAgree), `<= ${sci(AGREEMENT)}`, met(oneAgree <= AGREEMENT)],
    ['max |ours - hand loop| / extent', sci(handAgree), `<= ${sci(AGREEMENT)}`, met(handAgree <= AGREEMENT)],
    ['vertices outside the lattice', String(ffd.outside.length), '0', met(ffd.outside.length === 0)],
  ], [
    `tube: ${RINGS} rings of ${AROUND} (${P.length / 3} vertices), radius 1, z 0..4; lattice origin (-1.3, -1.25, -0.2), axes (2.6, 0.05, 0),`,
    `  (0, 2.5, 0.05), (0.1, 0, 4.4) (skew), l = m = n = 3, every control point moved by a seeded uniform -0.3..0.3; extent ${extent.toPrecision(4)}.`,
  ]);
  if (!ok) {
    console.error('\nFAIL (section 11): the engine\'s FFD and the seed\'s formula do not give the same positions, so no comparison would be fair.');
    process.exitCode = 1;
    return;
  }

  const out = new Float64Array(P.length), naiveOut = new Float64Array(sub.length);
  let frame = 0;
  // each round moves one control point a little, as a drag does (the weights stay; apply reads the points as they are)
  const drag = () => { frame++; lattice.controlPoints[3 * 21 + 1] = lattice.restPoints[3 * 21 + 1]! + 0.2 * Math.sin(frame); };
  const [tOurs, tNaiveSub, tHand] = compareMany([
    { ops: 1, run: () => { drag(); return ffd.apply(out)[0]!; } },
    { ops: 1, run: () => naive(lattice, P, NAIVE_STRIDE, naiveOut)[0]! },
    { ops: 1, run: () => { drag(); return handApply(lattice, handWeights, P, handOut, D); } },
  ], TIMING).map((x) => x / 1e6);
  const tNaive = tNaiveSub! * NAIVE_STRIDE, ratio = tNaive / tOurs!;
  printGrid('12. Time to deform 100k vertices, 4 x 4 x 4 points, every control point moved (ms a frame)', [
    'measure', 'inbetween', 'naive seed formula', 'hand loop', 'naive/ours', 'goal', 'met?',
  ], [
    ['createFfd(lattice, P).apply(out)', ms(tOurs!), ms(tNaive), ms(tHand!), times(ratio), `<= ${APPLY_GOAL_MS} ms`, met(tOurs! <= APPLY_GOAL_MS)],
    ['', '', '', '', '', `naive/ours >= ${NAIVE_GOAL}x`, met(ratio >= NAIVE_GOAL)],
    [`  naive as timed: every ${NAIVE_STRIDE}th vertex (${sub.length / 3})`, '-', ms(tNaiveSub!), '-', '-', 'info', '-'],
  ], [
    'median of 9 interleaved rounds of process CPU time after warm-up (bench/harness.ts); ours includes its checks (out, the',
    '  control points finite) and the control points\' displacements; each round of ours and the hand loop moves one control point.',
    `naive: timed on every ${NAIVE_STRIDE}th vertex and multiplied by ${NAIVE_STRIDE} (its time is linear in the vertex count).`,
    'hand loop: the contraction written for exactly l = m = n = 3 over the same stored weights, one vertex at a time, no index',
    '  list, no checks (ours: the same sums over k, then j, then i, two vertices at a time; see src/engine/deform/ffd/ffd.ts).',
    'the issue measured such a hand loop at about 9 ms on this machine unloaded: on a busy machine, read ours against the hand',
    '  loop of the same run (the 10 ms goal is for an unloaded one, and is reported as measured).',
  ]);

  const cylinder = createCylindricalLattice({ origin: [0, 0, -0.2], axis: [0, 0, 4.4], reference: [1, 0, 0], radius: 1.3, divisions: [2, 8, 3] });
  const random = mulberry32(9);
  for (let k = 0; k < cylinder.controlPoints.length; k++) cylinder.controlPoints[k]! += 0.4 * random() - 0.2;
  const cyl = createCylindricalFfd(cylinder, P);
  // the tube sliding 0.5 along its axis and back through the lattice over 1 s
  const slide = createPathMotion(createCurve({ kind: 'polyline', points: [[0, 0, -0.25], [0, 0, 0.25]] }), easeLinear(), { durationSec: 1 });
  const traversal = createLatticeTraversal(lattice, P, slide);
  let time = 0;
  const [tCreate, tRegister, tDeformer, tCylCreate, tCylApply, tTraversal] = compareMany([
    { ops: 1, run: () => createFfd(lattice, P).outside.length },
    { ops: 1, run: () => registerPoints(lattice, P)[0]! },
    { ops: 1, run: () => deformer.apply(P, out)[0]! },
    { ops: 1, run: () => createCylindricalFfd(cylinder, P).outside.length },
    { ops: 1, run: () => cyl.apply(out)[0]! },
    { ops: 1, run: () => { time = (time + 0.01) % 1; return traversal.at(time, out)[0]!; } },
  ], { warmupMs: 150, roundMs: 40, rounds: 7 }).map((x) => x / 1e6);
  printGrid('13. Registration (information): what binding and re-binding cost on the same mesh and lattice (ms)', [
    'measure', 'inbetween',
  ], [
    ['createFfd: register + store the per-axis weights (once a bind)', ms(tCreate!)],
    ['registerPoints alone (the cross products, s t u a vertex)', ms(tRegister!)],
    ['ffdDeformer.apply: register + weigh + contract every call (a stack)', ms(tDeformer!)],
    ['createCylindricalFfd (r, a, h = 2, 8, 3): bind', ms(tCylCreate!)],
    ['  its apply, every control point moved', ms(tCylApply!)],
    ['createLatticeTraversal.at: place the tube along a path, register, deform', ms(tTraversal!)],
  ], ['the deformer registers anew each call since in a stack its input changes; to deform the same vertices, bind once with createFfd.']);

  const rows: string[][] = [];
  for (const divisions of [[1, 1, 1], [2, 2, 2], [3, 3, 4], [4, 4, 4], [6, 6, 6]] as Array<[number, number, number]>) {
    const lat = movedLattice(divisions, mulberry32(13));
    const f = createFfd(lat, P);
    const [t] = compareMany([{ ops: 1, run: () => f.apply(out)[0]! }], { warmupMs: 100, roundMs: 40, rounds: 5 }).map((x) => x / 1e6);
    rows.push([`${divisions.map((d) => d + 1).join(' x ')} points (l, m, n = ${divisions.join(', ')})`, ms(t!)]);
  }
  printGrid('14. createFfd.apply at other degrees (information), 100k vertices, every control point moved (ms a frame)', ['lattice', 'apply'], rows,
    ['4 x 4 x 4 has its own unrolled contraction; the others run the general loops over k, j, i (both two vertices at a time).']);
  console.log(`\nffd section done in ${((performance.now() - started) / 1000).toFixed(1)} s`);
}
