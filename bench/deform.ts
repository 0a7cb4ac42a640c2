/**
 * The deform section of npm run bench: the global stack taper + twist + bend on a 100k-vertex
 * tube, positions and normals, by the engine (createGlobalDeformation: steps compiled once,
 * one loop a vertex) side by side with three.js doing the same work through a Matrix4 per
 * vertex and step (made with its Matrix4 methods, applied with Vector3.applyMatrix4, normals
 * by the normal matrix) and with the formulas one step at a time (a pass a step, each making
 * new arrays). Then the warp re-evaluated while dragging (createWarp, then apply per
 * displacement) on the same mesh. The three sides must agree on the positions, or the run
 * fails; goals are reported, never asserted.
 */
import { benchTube, TUBE_AROUND, TUBE_RINGS } from './tube';
import { Matrix3, Matrix4, Vector3 } from 'three';
import {
  createGlobalDeformation, createWarp, edgeDistances, vertexNormals, warpVertices, type GlobalDeformation, type TriangleMesh,
} from '../src/engine/index';
import { sinCos } from '../src/engine/rotation/trig';
import { compareMany, mulberry32, printGrid, sci, times, type Timed, met } from './harness';

const RINGS = TUBE_RINGS, AROUND = TUBE_AROUND;
const STACK_GOAL_MS = 6;                    // ours, positions and normals
const THREE_GOAL = 3;                       // three's time / ours
const WARP_GOAL_MS = 1;
const AGREEMENT = 1e-12;                    // max |ours - other| / extent, positions
const TIMING = { warmupMs: 200, roundMs: 60, rounds: 9 };

const STEPS: GlobalDeformation[] = [
  { kind: 'taper', zMin: 0, zMax: 4, scaleMin: 1, scaleMax: 0.5 },
  { kind: 'twist', zMin: 0, zMax: 4, angleMin: 0, angleMax: Math.PI },
  { kind: 'bend', yMin: -1, yMax: 1, y0: 0, rate: 0.2 },
];



// ---------------------------------------------------------------------------------------------
// the other two sides

/** three.js: per vertex and step a Matrix4 from its make* methods, the point by applyMatrix4, the normal by the normal matrix. */
function threeStack(P: Float64Array, N: Float64Array, outP: Float64Array, outN: Float64Array): void {
  const m = THREE_SCRATCH.m, t = THREE_SCRATCH.t, nm = THREE_SCRATCH.nm, v = THREE_SCRATCH.v, n = THREE_SCRATCH.n;
  for (let o = 0; o < P.length; o += 3) {
    v.set(P[o]!, P[o + 1]!, P[o + 2]!);
    n.set(N[o]!, N[o + 1]!, N[o + 2]!);
    for (const s of STEPS) {
      if (s.kind === 'taper') {
        const z = Math.min(s.zMax, Math.max(s.zMin, v.z));
        const r = s.scaleMin + ((s.scaleMax - s.scaleMin) * (z - s.zMin)) / (s.zMax - s.zMin);
        m.makeScale(r, r, 1);
      } else if (s.kind === 'twist') {
        const z = Math.min(s.zMax, Math.max(s.zMin, v.z));
        m.makeRotationZ(s.angleMin + ((s.angleMax - s.angleMin) * (z - s.zMin)) / (s.zMax - s.zMin));
      } else {
        // Barr's bend as T(0, y0, R) Rx(theta) T(0, -yh, -R)
        const yh = Math.min(s.yMax, Math.max(s.yMin, v.y)), R = 1 / s.rate;
        m.makeTranslation(0, -yh, -R);
        m.premultiply(t.makeRotationX(s.rate * (yh - s.y0)));
        m.premultiply(t.makeTranslation(0, s.y0, R));
      }
      v.applyMatrix4(m);
      n.applyNormalMatrix(nm.getNormalMatrix(m));
    }
    outP[o] = v.x; outP[o + 1] = v.y; outP[o + 2] = v.z;
    outN[o] = n.x; outN[o + 1] = n.y; outN[o + 2] = n.z;
  }
}
const THREE_SCRATCH = { m: new Matrix4(), t: new Matrix4(), nm: new Matrix3(), v: new Vector3(), n: new Vector3() };

/**
 * The formulas one step at a time: for each step a pass over all vertices, Math.sin and
 * Math.cos, the step's J^-T on the normal, made unit after each step. The passes write into
 * buffers made once (so that no side's timing carries another's garbage collection).
 */
function stepByStep(P: Float64Array, N: Float64Array): [Float64Array, Float64Array] {
  if (STEP_BUFFERS.length === 0 || STEP_BUFFERS[0]!.length !== P.length) {
    STEP_BUFFERS.length = 0;
    for (let k = 0; k < 4; k++) STEP_BUFFERS.push(new Float64Array(P.length));
  }
  let p = P, n = N;
  STEPS.forEach((s, i) => {
    const q = STEP_BUFFERS[2 * (i % 2)]!, m = STEP_BUFFERS[2 * (i % 2) + 1]!;
    for (let o = 0; o < p.length; o += 3) {
      const x = p[o]!, y = p[o + 1]!, z = p[o + 2]!;
      let nx = n[o]!, ny = n[o + 1]!, nz = n[o + 2]!;
      if (s.kind === 'bend') {
        const yh = Math.min(s.yMax, Math.max(s.yMin, y)), th = s.rate * (yh - s.y0), R = 1 / s.rate;
        const c = Math.cos(th), sn = Math.sin(th), inside = y >= s.yMin && y <= s.yMax;
        q[o] = x; q[o + 1] = -sn * (z - R) + s.y0 + c * (y - yh); q[o + 2] = c * (z - R) + R + sn * (y - yh);
        const w = inside ? 1 - s.rate * z : 1;
        const my = (c * ny) / w - sn * nz, mz = (sn * ny) / w + c * nz;
        ny = my; nz = mz;
      } else {
        const zc = Math.min(s.zMax, Math.max(s.zMin, z)), inside = z >= s.zMin && z <= s.zMax;
        const a = s.kind === 'taper' ? s.scaleMin : s.angleMin, b = s.kind === 'taper' ? s.scaleMax : s.angleMax;
        const value = a + ((b - a) * (zc - s.zMin)) / (s.zMax - s.zMin), slope = inside ? (b - a) / (s.zMax - s.zMin) : 0;
        if (s.kind === 'taper') {
          q[o] = value * x; q[o + 1] = value * y; q[o + 2] = z;
          nz = nz - (slope * (x * nx + y * ny)) / value; nx /= value; ny /= value;
        } else {
          const c = Math.cos(value), sn = Math.sin(value), tx = c * x - sn * y, ty = sn * x + c * y;
          q[o] = tx; q[o + 1] = ty; q[o + 2] = z;
          const mx = c * nx - sn * ny, my = sn * nx + c * ny;
          nz += slope * (ty * mx - tx * my); nx = mx; ny = my;
        }
      }
      const length = Math.hypot(nx, ny, nz);
      m[o] = nx / length; m[o + 1] = ny / length; m[o + 2] = nz / length;
    }
    p = q; n = m;
  });
  return [p, n];
}
const STEP_BUFFERS: Float64Array[] = [];

/**
 * The floor: a loop written for exactly these three steps and this mesh (every vertex inside
 * every range, so no clamping; the constants folded in), with sinCos as ours uses it. What
 * a compiled step list cannot quite reach, for scale on this machine.
 */
function handWritten(P: Float64Array, N: Float64Array, outP: Float64Array, outN: Float64Array): void {
  const taperSlope = -0.5 / 4, twistSlope = Math.PI / 4, rate = 0.2, inverse = 1 / rate, sc = HAND_SC;
  for (let o = 0; o < P.length; o += 3) {
    let x = P[o]!, y = P[o + 1]!, z = P[o + 2]!, nx = N[o]!, ny = N[o + 1]!, nz = N[o + 2]!;
    const r = 1 + taperSlope * z;
    nz = r * nz - taperSlope * (x * nx + y * ny); x *= r; y *= r;
    sinCos(twistSlope * z, sc);
    let s = sc[0]!, c = sc[1]!;
    const tx = c * x - s * y, ty = s * x + c * y; x = tx; y = ty;
    const mx = c * nx - s * ny, my = s * nx + c * ny;
    nz += twistSlope * (ty * mx - tx * my); nx = mx; ny = my;
    sinCos(rate * y, sc);
    s = sc[0]!; c = sc[1]!;
    const w = 1 - rate * z;
    const by = c * ny - s * w * nz, bz = s * ny + c * w * nz;
    nx *= w; ny = by; nz = bz;
    y = -s * z + s * inverse; z = c * z + sc[2]! * inverse;
    outP[o] = x; outP[o + 1] = y; outP[o + 2] = z;
    const k = 1 / Math.sqrt(nx * nx + ny * ny + nz * nz);
    outN[o] = nx * k; outN[o + 1] = ny * k; outN[o + 2] = nz * k;
  }
}
const HAND_SC = new Float64Array(3);

// ---------------------------------------------------------------------------------------------
// 11. The same shape, 12. normals against the surface

function maxDiff(a: Float64Array, b: Float64Array): number {
  let worst = 0;
  for (let k = 0; k < a.length; k++) worst = Math.max(worst, Math.abs(a[k]! - b[k]!));
  return worst;
}

/**
 * The angle between each side's normal and the normal of the deformed surface itself,
 * (J t1) x (J t2) for the tube's two tangent directions at the vertex (around and along),
 * J t by central differences of our apply (h = 1e-5, truncation ~1e-10). Worst over a sample.
 */
function normalErrors(mesh: TriangleMesh, sides: Float64Array[], random: () => number): number[] {
  const d = createGlobalDeformation(STEPS);
  const f = (x: number, y: number, z: number) => d.apply(Float64Array.of(x, y, z), new Float64Array(3));
  const worst = sides.map(() => 0);
  const h = 1e-5;
  for (let s = 0; s < 2000; s++) {
    const v = Math.floor(random() * (RINGS - 2) + 1) * AROUND + Math.floor(random() * AROUND), o = 3 * v;
    const x = mesh.positions[o]!, y = mesh.positions[o + 1]!, z = mesh.positions[o + 2]!;
    const image = (tx: number, ty: number, tz: number) => {
      const a = f(x + h * tx, y + h * ty, z + h * tz), b = f(x - h * tx, y - h * ty, z - h * tz);
      return [(a[0]! - b[0]!) / (2 * h), (a[1]! - b[1]!) / (2 * h), (a[2]! - b[2]!) / (2 * h)];
    };
    const around = image(-y, x, 0), along = image(0, 0, 1);
    const nx = around[1]! * along[2]! - around[2]! * along[1]!, ny = around[2]! * along[0]! - around[0]! * along[2]!;
    const nz = around[0]! * along[1]! - around[1]! * along[0]!, nl = Math.hypot(nx, ny, nz);
    sides.forEach((normals, k) => {
      const cos = (normals[o]! * nx + normals[o + 1]! * ny + normals[o + 2]! * nz) / nl;
      worst[k] = Math.max(worst[k]!, Math.acos(Math.min(1, cos)));
    });
  }
  return worst;
}

function stackTables(mesh: TriangleMesh): boolean {
  const P = mesh.positions, N = vertexNormals(mesh);
  const ours = createGlobalDeformation(STEPS);
  const oursP = new Float64Array(P.length), oursN = new Float64Array(P.length);
  ours.applyWithNormals(P, N, oursP, oursN);
  const threeP = new Float64Array(P.length), threeN = new Float64Array(P.length);
  threeStack(P, N, threeP, threeN);
  const [stepP, stepN] = stepByStep(P, N);
  let extent = 0;
  for (let k = 0; k < oursP.length; k++) extent = Math.max(extent, Math.abs(oursP[k]!));
  const threeAgree = maxDiff(oursP, threeP) / extent, stepAgree = maxDiff(oursP, stepP) / extent;
  const normalsAgree = maxDiff(oursN, stepN);
  const ok = threeAgree <= AGREEMENT && stepAgree <= AGREEMENT && normalsAgree <= AGREEMENT;
  printGrid('11. Same shape: taper + twist + bend on a 100k-vertex tube (correctness; a NO here fails the run)', [
    'measure', 'value', 'goal', 'met?',
  ], [
    ['max |P_ours - P_three| / extent', sci(threeAgree), `<= ${sci(AGREEMENT)}`, met(threeAgree <= AGREEMENT)],
    ['max |P_ours - P_one step at a time| / extent', sci(stepAgree), `<= ${sci(AGREEMENT)}`, met(stepAgree <= AGREEMENT)],
    ['max |N_ours - N_one step at a time| (unit normals)', sci(normalsAgree), `<= ${sci(AGREEMENT)}`, met(normalsAgree <= AGREEMENT)],
  ], [
    `tube: ${RINGS} rings of ${AROUND} vertices (${RINGS * AROUND} vertices, ${mesh.indices.length / 3} triangles), radius 1, z 0..4; extent ${extent.toPrecision(4)}.`,
    'steps: taper z 0..4 scale 1 -> 0.5; twist z 0..4 angle 0 -> pi; bend y -1..1, y0 0, rate 0.2 (R = 5).',
  ]);
  if (!ok) return false;
  const [errOurs, errThree, errSteps] = normalErrors(mesh, [oursN, threeN, stepN], mulberry32(31));
  const deg = (x: number) => `${((x * 180) / Math.PI).toPrecision(3)} deg`;
  printGrid('12. Normals against the deformed surface: worst angle to (J t_around) x (J t_along), 2000 seeded vertices', [
    'side', 'worst angle',
  ], [
    ['inbetween applyWithNormals (J^-T)', deg(errOurs!)],
    ['three.js normal matrix of each step\'s Matrix4', deg(errThree!)],
    ['formulas one step at a time (J^-T)', deg(errSteps!)],
  ], [
    'J t by central differences of the positions (h = 1e-5: about 1e-10 rad of its own error).',
    'three\'s normal matrix is that of the matrix at the vertex; the matrix changes along the surface (dM/dp), which it cannot see.',
  ]);

  const handP = new Float64Array(P.length), handN = new Float64Array(P.length);
  handWritten(P, N, handP, handN);
  const handAgree = Math.max(maxDiff(oursP, handP) / extent, maxDiff(oursN, handN));
  const sides: Timed[] = [
    { ops: 1, run: () => ours.applyWithNormals(P, N, oursP, oursN)[0]! },
    { ops: 1, run: () => { threeStack(P, N, threeP, threeN); return threeP[0]!; } },
    { ops: 1, run: () => stepByStep(P, N)[1][0]! },
    { ops: 1, run: () => { handWritten(P, N, handP, handN); return handP[0]!; } },
    { ops: 1, run: () => ours.apply(P, oursP)[0]! },
    { ops: 1, run: () => ours.applyToNormals(P, N, oursN)[0]! + ours.apply(P, oursP)[0]! },
  ];
  const [tOurs, tThree, tSteps, tHand, tPositions, tSeparate] = compareMany(sides, TIMING).map((x) => x / 1e6);
  const ms = (x: number) => `${x.toFixed(2)} ms`;
  const ratio = tThree! / tOurs!;
  printGrid('13. Time for the stack on 100k vertices, positions and normals (ms a pass over the mesh)', [
    'measure', 'inbetween', 'three.js', 'one step at a time', 'three/ours', 'steps/ours', 'goal', 'met?',
  ], [
    ['taper + twist + bend, positions + normals', ms(tOurs!), ms(tThree!), ms(tSteps!), times(ratio), times(tSteps! / tOurs!),
      `<= ${STACK_GOAL_MS} ms`, met(tOurs! <= STACK_GOAL_MS)],
    ['', '', '', '', '', '', `three/ours >= ${THREE_GOAL}x`, met(ratio >= THREE_GOAL)],
    ['ours: positions only (apply)', ms(tPositions!), '-', '-', '-', '-', 'info', '-'],
    ['ours: apply + applyToNormals (two passes)', ms(tSeparate!), '-', '-', '-', '-', 'info', '-'],
    [`floor: a loop for exactly these steps (agrees to ${sci(handAgree)})`, ms(tHand!), '-', '-', '-', '-', 'info', '-'],
  ], [
    'median of 9 interleaved rounds of process CPU time after warm-up (bench/harness.ts); ours include the input checks.',
    'inbetween: createGlobalDeformation(steps).applyWithNormals(P, N, outP, outN), one loop a vertex, sinCos, no allocation.',
    'three.js: per vertex and step makeScale / makeRotationZ / makeTranslation + makeRotationX + premultiply,',
    '  Vector3.applyMatrix4, Matrix3.getNormalMatrix and Vector3.applyNormalMatrix; no allocation either.',
    'one step at a time: a pass a step (buffers made once), Math.sin and Math.cos, normals made unit after each step.',
    'floor: the three steps written out for this mesh, constants folded, no clamps or checks, the same sinCos: the cost of',
    '  reading a compiled step list (any steps, any order) is the difference.',
  ]);
  return true;
}

// ---------------------------------------------------------------------------------------------
// 14. Warp while dragging

function warpTable(mesh: TriangleMesh): void {
  const rows: string[][] = [];
  const out = new Float64Array(mesh.positions.length);
  const seed = (RINGS >> 1) * AROUND + (AROUND >> 1);
  const d = [0, 0, 0];
  let frame = 0;
  const drag = () => { frame++; d[0] = 0.01 * Math.sin(frame); d[1] = 0.02; d[2] = 0.01 * Math.cos(frame); return d; };
  for (const edges of [40, 1000]) {
    const options = { edges, power: 1 };
    const warp = createWarp(mesh, [seed], options);
    const moved = warp.weights.reduce((count, w) => count + (w !== 0 ? 1 : 0), 0);
    // the same displacement through the three routes must give the same vertices
    const a = warp.apply([0.1, 0.2, 0.3], new Float64Array(out.length));
    const b = warpVertices(mesh, [seed], [0.1, 0.2, 0.3], options, new Float64Array(out.length));
    if (maxDiff(a, b) !== 0) throw new Error('bench: createWarp().apply and warpVertices differ');
    const [tApply, tVertices, tCreate, tSearch] = compareMany([
      { ops: 1, run: () => warp.apply(drag(), out)[0]! },
      { ops: 1, run: () => warpVertices(mesh, [seed], drag(), options, out)[0]! },
      { ops: 1, run: () => createWarp(mesh, [seed], options).weights[seed]! },
      { ops: 1, run: () => edgeDistances(mesh, [seed], edges)[seed]! },
    ], { warmupMs: 150, roundMs: 30, rounds: 9 }).map((x) => x / 1e6);
    const ms = (x: number) => `${x.toFixed(3)} ms`;
    rows.push(
      [`n = ${edges} edges (${moved} vertices move): createWarp(...).apply(d, out)`, ms(tApply!), `<= ${WARP_GOAL_MS} ms`, met(tApply! <= WARP_GOAL_MS)],
      ['  warpVertices(mesh, seeds, d, options, out) (positions checked each call)', ms(tVertices!), 'info', '-'],
      ['  createWarp (breadth-first search + weights + rest copy), once a drag', ms(tCreate!), 'info', '-'],
      ['  edgeDistances alone (adjacency kept)', ms(tSearch!), 'info', '-'],
    );
  }
  printGrid('14. Warp re-evaluated while dragging, 100k-vertex tube, one seed, power 1 (ms a new displacement)', [
    'measure', 'inbetween', 'goal', 'met?',
  ], rows, [
    'apply: out.set(rest) and p + S(i) d over the moved vertices only (their list and weights made once);',
    '  where more than a quarter of the vertices move, one dense pass p + S(i) d instead.',
    `n = 1000 reaches every vertex of the ${RINGS * AROUND}: the worst case. Timed as in section 13.`,
  ]);
}

export function deformBench(): void {
  const started = performance.now();
  console.log('\n--- deform: inbetween global deformations and warp vs three.js Matrix4 per vertex and the formulas one step at a time ---');
  const mesh = benchTube();
  if (!stackTables(mesh)) {
    console.error('\nFAIL (section 11): the engine, three.js and the step-by-step formulas do not give the same shape, so no comparison would be fair.');
    process.exitCode = 1;
    return;
  }
  warpTable(mesh);
  console.log(`\ndeform section done in ${((performance.now() - started) / 1000).toFixed(1)} s`);
}
