/**
 * The frames section of npm run bench: computeFrames(curve, count, { method }) for each of
 * the engine's four methods side by side with three.js Curve.computeFrenetFrames(count,
 * closed) on the same Catmull-Rom curves (the engine's createCurve and three's
 * CatmullRomCurve3 from the same points and type, checked to agree point for point). Per
 * curve: time for 1000 samples (1001 frames), the largest angle between successive normals
 * against the largest tangent turn (a flip shows as a normal step far above the tangent
 * step), and, for the two transport methods (ours rotation-minimizing by double reflection,
 * three's rotation method), the error against a 16x finer run of the same method at the same
 * u and how it shrinks when the step halves. Goals are reported, never asserted.
 */
import { CatmullRomCurve3, Vector3 } from 'three';
import {
  computeFrames, createCurve, parameterizeByArcLength, type CatmullRomParameterization, type Curve, type FrameMethod,
} from '../src/engine/index';
import { compareMany, mulberry32, ns, printGrid, sci, times, type Timed, met } from './harness';
import { threeCurveType, type Point } from './pointSets';

const COUNT = 1000;
const FINER = 16;
const TIME_GOAL = 2;          // our rotation-minimizing time / three's computeFrenetFrames
const ORDER_GOAL = 3.6;       // observed order log2(e(h) / e(h/2)) for "fourth order" (ratio >= 12.1)
const FLIP_FACTOR = 2;        // a normal step above this many largest tangent turns is a flip
const EXACT = 1e-14;          // err at rounding level (rad): a planar path, whose transported normal is exact
const POINT_TOLERANCE = 1e-12; // relative to the points' bounding-box diagonal
const TIMING = { warmupMs: 100, roundMs: 20, rounds: 9 };
const METHODS: readonly FrameMethod[] = ['rotation-minimizing', 'frenet', 'world-up', 'incremental-up'];
const DEG = 180 / Math.PI;

interface FrameCase {
  readonly name: string;
  readonly points: readonly Point[];
  readonly parameterization: CatmullRomParameterization;
  readonly closed: boolean;
}

/** A helix about the y axis (world up), radius 2, rising 0.5 per radian: 10 points a turn, 2.5 turns. */
function helix(): Point[] {
  const pts: Point[] = [];
  for (let k = 0; k <= 25; k++) {
    const a = (2 * Math.PI * k) / 10;
    pts.push([2 * Math.cos(a), 0.5 * a, 2 * Math.sin(a)]);
  }
  return pts;
}

/** A planar S in the ground plane (y = 0): z = 2 sin(2 pi x / 10), x = 0 .. 10 in steps of 0.4; inflection at x = 5. */
function sCurve(): Point[] {
  const pts: Point[] = [];
  for (let k = 0; k <= 25; k++) {
    const x = 0.4 * k;
    pts.push([x, 0, 2 * Math.sin((2 * Math.PI * x) / 10)]);
  }
  return pts;
}

/**
 * A road: a straight along +x (4 collinear points, exactly straight spans), a vertical loop
 * of radius 6 (12 points a turn) drifting 3 sideways so it clears itself, and a straight out.
 */
function road(): Point[] {
  const pts: Point[] = [[-30, 0, 0], [-20, 0, 0], [-10, 0, 0], [0, 0, 0]];
  for (let k = 0; k <= 12; k++) {
    const a = -Math.PI / 2 + (2 * Math.PI * k) / 12;
    pts.push([10 + 6 * Math.cos(a), 6 + 6 * Math.sin(a), (3 * k) / 12]);
  }
  pts[4] = [10, 0, 0];
  pts[16] = [10, 0, 3];
  pts.push([20, 0, 3], [30, 0, 3], [40, 0, 3], [50, 0, 3]);
  return pts;
}

/** A seeded, wobbly closed loop: 10 points at jittered angles, radius 3 to 6, height -2 to 2. */
function randomLoop(): Point[] {
  const random = mulberry32(41);
  const pts: Point[] = [];
  for (let k = 0; k < 10; k++) {
    const a = (2 * Math.PI * (k + 0.6 * (random() - 0.5))) / 10;
    const r = 3 + 3 * random();
    pts.push([r * Math.cos(a), 4 * random() - 2, r * Math.sin(a)]);
  }
  return pts;
}

const CASES: readonly FrameCase[] = [
  { name: 'helix, centripetal', points: helix(), parameterization: 'centripetal', closed: false },
  { name: 'S-curve, uniform', points: sCurve(), parameterization: 'uniform', closed: false },
  { name: 'road, chordal', points: road(), parameterization: 'chordal', closed: false },
  { name: 'random loop, centripetal, closed', points: randomLoop(), parameterization: 'centripetal', closed: true },
];

interface Prepared {
  readonly c: FrameCase;
  readonly ours: Curve;
  readonly three: CatmullRomCurve3;
}

/** Flat frames: 3 numbers per vector, vector i at 3i. */
interface Flat {
  readonly tangents: Float64Array;
  readonly normals: Float64Array;
}

function prepare(c: FrameCase): Prepared {
  const ours = createCurve({ kind: 'catmull-rom', points: c.points, parameterization: c.parameterization, closed: c.closed });
  const three = new CatmullRomCurve3(c.points.map(([x, y, z]) => new Vector3(x, y, z)), c.closed, threeCurveType(c.parameterization));
  return { c, ours, three };
}


/** The angle between the vectors at 3i of a and 3j of b, atan2(|a x b|, a . b) (accurate when small). */
function angleAt(a: Float64Array, i: number, b: Float64Array, j: number): number {
  const o = 3 * i, p = 3 * j;
  const ax = a[o]!, ay = a[o + 1]!, az = a[o + 2]!, bx = b[p]!, by = b[p + 1]!, bz = b[p + 2]!;
  return Math.atan2(Math.hypot(ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx), ax * bx + ay * by + az * bz);
}

/** The signed angle turning vector i of a into vector j of b about the unit vector i of axis. */
function signedAngleAt(a: Float64Array, i: number, b: Float64Array, j: number, axis: Float64Array): number {
  const o = 3 * i, p = 3 * j;
  const ax = a[o]!, ay = a[o + 1]!, az = a[o + 2]!, bx = b[p]!, by = b[p + 1]!, bz = b[p + 2]!;
  const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  return Math.atan2(cx * axis[o]! + cy * axis[o + 1]! + cz * axis[o + 2]!, ax * bx + ay * by + az * bz);
}

function flatten(vs: readonly Vector3[]): Float64Array {
  const out = new Float64Array(3 * vs.length);
  vs.forEach((v, i) => { out[3 * i] = v.x; out[3 * i + 1] = v.y; out[3 * i + 2] = v.z; });
  return out;
}

function oursFrames(p: Prepared, count: number, method: FrameMethod): Flat {
  return computeFrames(p.ours, count, { method, closed: p.c.closed });
}

function threeFrames(p: Prepared, count: number): Flat {
  const f = p.three.computeFrenetFrames(count, p.c.closed);
  return { tangents: flatten(f.tangents), normals: flatten(f.normals) };
}

/** The angles between successive vectors. */
function steps(vs: Float64Array): Float64Array {
  const out = new Float64Array(vs.length / 3 - 1);
  for (let i = 0; i < out.length; i++) out[i] = angleAt(vs, i, vs, i + 1);
  return out;
}

/** The largest of `xs` and its index. */
function largest(xs: Float64Array): { angle: number; at: number } {
  let angle = 0, at = 0;
  xs.forEach((x, i) => { if (x > angle) { angle = x; at = i; } });
  return { angle, at };
}

/** The largest angle between normal i of `coarse` and normal FINER i of `fine`: the same u. */
function errorAgainst(coarse: Flat, fine: Flat): number {
  let worst = 0;
  for (let i = 0; 3 * i < coarse.normals.length; i++) worst = Math.max(worst, angleAt(coarse.normals, i, fine.normals, FINER * i));
  return worst;
}

interface Convergence {
  readonly e1: number;
  readonly e2: number;
}

function convergence(frames: (count: number) => Flat): Convergence {
  return {
    e1: errorAgainst(frames(COUNT), frames(FINER * COUNT)),
    e2: errorAgainst(frames(2 * COUNT), frames(2 * FINER * COUNT)),
  };
}

/** Max |P_ours(u) - P_three(u)| over 20001 evenly spaced u, relative to the points' extent. */
function pointAgreement(p: Prepared): number {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (const q of p.c.points) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k]!, q[k]!); hi[k] = Math.max(hi[k]!, q[k]!); }
  const extent = Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!);
  const a = new Float64Array(3), b = new Vector3();
  let worst = 0;
  for (let i = 0; i <= 20_000; i++) {
    const u = i / 20_000;
    p.ours.point(u, a);
    p.three.getPoint(u, b);
    worst = Math.max(worst, Math.hypot(a[0]! - b.x, a[1]! - b.y, a[2]! - b.z));
  }
  return worst / extent;
}

/**
 * three's tangents (central differences, delta 1e-4 in t, one-sided at the ends) against
 * P'/|P'| at its sample t: the worst at the two ends and inside.
 */
function threeTangentError(p: Prepared, f: Flat): { ends: number; inside: number } {
  const d = new Float64Array(3);
  let ends = 0, inside = 0;
  for (let i = 0; i <= COUNT; i++) {
    p.ours.derivative(p.three.getUtoTmapping(i / COUNT, 0), d);
    const n = Math.hypot(d[0]!, d[1]!, d[2]!);
    for (let k = 0; k < 3; k++) d[k] = d[k]! / n;
    const e = angleAt(d, 0, f.tangents, i);
    if (i === 0 || i === COUNT) ends = Math.max(ends, e);
    else inside = Math.max(inside, e);
  }
  return { ends, inside };
}

/** Flip steps of our Frenet normals split into steps that touch a knot sample and the rest. */
function frenetFlipsAtKnots(p: Prepared, f: Flat, limit: number): string {
  const seg = p.ours.segmentCount;
  if (COUNT % seg !== 0) return '';
  const per = COUNT / seg, normalSteps = steps(f.normals);
  let knots = 0, knotMax = 0, other = 0, otherMax = 0;
  normalSteps.forEach((x, i) => {
    if (!(x > limit)) return;
    if (i % per === 0 || (i + 1) % per === 0) { knots++; knotMax = Math.max(knotMax, x); } else { other++; otherMax = Math.max(otherMax, x); }
  });
  return `ours frenet flip steps: ${knots} at knots (largest ${deg(knotMax)} deg), ${other} elsewhere (largest ${deg(otherMax)} deg)`;
}

function deg(x: number): string {
  return (x * DEG).toFixed(3);
}

function order(c: Convergence): number {
  return Math.log2(c.e1 / c.e2);
}

export function framesBench(): void {
  const started = performance.now();
  console.log('\n--- frames: inbetween computeFrames vs three.js computeFrenetFrames on the same Catmull-Rom curves ---');
  const cases = CASES.map(prepare);
  const agreement = cases.map(pointAgreement);
  if (!agreement.every((x) => x <= POINT_TOLERANCE)) {
    console.error(`\nFAIL (section 10): the engine curve and three.js CatmullRomCurve3 differ (${agreement.map(sci).join(', ')} of the extent), so no comparison would be fair.`);
    process.exitCode = 1;
    return;
  }
  const rows: string[][] = [];
  const notes: string[] = [];
  let allMet = true;
  for (const p of cases) {
    const closed = p.c.closed;
    const sides: Timed[] = [
      ...METHODS.map((method): Timed => {
        const options = { method, closed };
        return { ops: 1, run: () => computeFrames(p.ours, COUNT, options).normals[3 * COUNT]! };
      }),
      { ops: 1, run: () => p.three.computeFrenetFrames(COUNT, closed).normals[COUNT]!.x },
    ];
    const timesNs = compareMany(sides, TIMING);
    const threeNs = timesNs[METHODS.length]!;
    const threeF = threeFrames(p, COUNT);
    const threeConv = convergence((n) => threeFrames(p, n));
    const oursConv = convergence((n) => oursFrames(p, n, 'rotation-minimizing'));
    const row = (label: string, t: number, f: Flat, conv: Convergence | undefined, goal: boolean): string[] => {
      const normalSteps = steps(f.normals);
      const normal = largest(normalSteps), tangent = largest(steps(f.tangents));
      const flips = normalSteps.filter((x) => x > FLIP_FACTOR * tangent.angle).length;
      const exact = conv !== undefined && conv.e1 <= EXACT && conv.e2 <= EXACT;
      const orderOk = conv !== undefined && (exact || order(conv) >= ORDER_GOAL);
      const cells = [
        `${p.c.name}: ${label}`, ns(t), label.startsWith('three') ? '-' : times(threeNs / t),
        deg(normal.angle), (normal.at / COUNT).toFixed(3), deg(tangent.angle), String(flips),
        conv ? sci(conv.e1) : '-', conv ? sci(conv.e2) : '-',
        !conv ? '-' : exact ? 'exact' : (conv.e1 / conv.e2).toFixed(1), !conv ? '-' : exact ? 'exact' : order(conv).toFixed(2),
      ];
      if (goal && conv) {
        const ok = t <= TIME_GOAL * threeNs && flips === 0 && orderOk;
        allMet &&= ok;
        cells.push(met(t <= TIME_GOAL * threeNs), met(flips === 0), exact ? 'yes (exact)' : met(orderOk));
      } else {
        cells.push('-', '-', '-');
      }
      return cells;
    };
    rows.push(row('three computeFrenetFrames', threeNs, threeF, threeConv, false));
    METHODS.forEach((m, i) => {
      rows.push(row(`ours ${m}`, timesNs[i]!, oursFrames(p, COUNT, m), m === 'rotation-minimizing' ? oursConv : undefined, m === 'rotation-minimizing'));
    });
    const seg = p.ours.segmentCount;
    const tangentError = threeTangentError(p, threeF);
    const frenet = oursFrames(p, COUNT, 'frenet');
    notes.push(`${p.c.name}: ${p.c.points.length} points, ${seg} segments (knots ${COUNT % seg === 0 ? 'on' : 'between'} our samples);`
      + ` max |P - P_three| / extent ${sci(agreement[cases.indexOf(p)]!)};`,
    `  three's tangents vs P'/|P'| at its t: ${sci(tangentError.ends)} rad at the ends, ${sci(tangentError.inside)} inside;`
      + ` ${frenetFlipsAtKnots(p, frenet, FLIP_FACTOR * largest(steps(frenet.tangents)).angle)}.`);
    if (closed) {
      // the same loop carried open (no closing twist spread) isolates what closing costs in
      // order; the spread's turn at each sample against the closing twist shared by exact
      // arc length, phi s(u) / L, shows where it goes
      const open = convergence((n) => computeFrames(p.ours, n, { method: 'rotation-minimizing' }));
      const a = computeFrames(p.ours, COUNT, { method: 'rotation-minimizing' });
      const b = oursFrames(p, COUNT, 'rotation-minimizing');
      const param = parameterizeByArcLength(p.ours);
      const phi = signedAngleAt(a.normals, COUNT, b.normals, COUNT, a.tangents);
      let off = 0;
      for (let i = 0; i <= COUNT; i++) {
        const turn = signedAngleAt(a.normals, i, b.normals, i, a.tangents);
        off = Math.max(off, Math.abs(turn - (phi * param.distanceAt(i / COUNT)) / param.length));
      }
      notes.push(`  ours rotation-minimizing with closed: false (no twist spread): err ${sci(open.e1)} / ${sci(open.e2)},`
        + ` ratio ${(open.e1 / open.e2).toFixed(1)}; closing spreads a twist of ${sci(Math.abs(phi))} rad,`,
      `  and its turn at sample i differs from phi s(u_i) / L (s by arc length, parameterizeByArcLength) by up to ${sci(off)} rad.`);
    }
  }
  printGrid(`10. Frames along a path: computeFrames(curve, ${COUNT}, { method }) vs three.js computeFrenetFrames(${COUNT}, closed), ${COUNT + 1} frames`, [
    'curve: frames', 'time', 'three/this', 'max normal step (deg)', 'at u', 'max tangent turn (deg)', 'flip steps',
    `err N=${COUNT} (rad)`, `err N=${2 * COUNT}`, 'ratio', 'order', `time <= ${TIME_GOAL}x three`, 'no flip', `order >= ${ORDER_GOAL}`,
  ], rows, [
    `the same curve both ways: createCurve({ kind: 'catmull-rom', points, parameterization, closed }) and CatmullRomCurve3(points, closed, type).`,
    `time: median of ${TIMING.rounds} interleaved rounds of process CPU time after warm-up (harness.compareMany), all five in the same rounds; three/this = three ns / ours ns`,
    "  (above 1: ours faster). three's curve keeps its 200-chord arc-length table between calls (built in warm-up);",
    '  ours samples the curve afresh (point, P\', P\'\') in every call. three samples at arc-length fractions u (getTangentAt), ours at parameter u.',
    `steps: angle between successive normals (tangents) over the ${COUNT + 1} frames of each; "at u": the step's first sample.`,
    `  flip steps: normal steps above ${FLIP_FACTOR}x the largest tangent turn (0: no flip). Goal "no flip": 0.`,
    `err N: largest angle between normal i of an N-sample run and normal ${FINER}i of a ${FINER}N-sample run of the same method at the same u;`,
    `  ratio = err(${COUNT}) / err(${2 * COUNT}) (fourth order: 16, second order: 4); order = log2(ratio); exact: both <= ${sci(EXACT)}`,
    "  (a planar path: the transported normal stays the plane's normal). Goal: rotation-minimizing within",
    `  ${TIME_GOAL}x three's time, no flip, order >= ${ORDER_GOAL}. three's normals are measured against its own finer run, so its tangents'`,
    '  finite-difference error (same at the same u in both runs) is not in err; it is given below.',
    ...notes,
    `goals met on every curve: ${met(allMet)}; section done in ${((performance.now() - started) / 1000).toFixed(1)} s`,
  ]);
}
