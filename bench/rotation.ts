/**
 * The rotation section of npm run bench: the engine's slerp and quaternion splines side by
 * side with three.js (Quaternion.slerpFlat, Quaternion.slerpQuaternions,
 * QuaternionKeyframeTrack) and gl-matrix (quat.slerp). Accuracy is measured against the
 * exact fixed-point reference in rotationReference.ts; times are medians of interleaved
 * rounds after warm-up (harness.compareMany). Goals are reported, never asserted.
 */
import { quat } from 'gl-matrix';
import { Quaternion, QuaternionKeyframeTrack, type Interpolant } from 'three';
import { createQuaternionSpline, slerp, type QuaternionMethod, type QuaternionSpline } from '../src/engine/index';
import { compareMany, mulberry32, ns, printGrid, sci, times, type Timed, met } from './harness';
import {
  angleError, fxAxisAngle, fxQuat, multiplyFx, quatToDoubles, referenceSelfCheck, referenceSlerp, unitError,
} from './rotationReference';

const ANGLE_GOAL = 1e-15;   // rad, rotation-angle error of our slerp
const UNIT_GOAL = 1e-15;    // | |q| - 1 |
const TIME_GOAL = 1.2;      // our ns per slerp / three's
const BEZIER_GOAL = 4;      // a Bezier sample in our slerp calls

/** three.js uses slerp while dot < 0.9995, gl-matrix while 1 - dot > 1e-6 (dot = cos(angle / 2)). */
const THREE_CUT = 2 * Math.acos(0.9995);
const GL_CUT = 2 * Math.acos(1 - 1e-6);

const ACCURACY_ANGLES: ReadonlyArray<readonly [number, string]> = [
  [1e-12, '1e-12'], [1e-9, '1e-9'], [1e-6, '1e-6'], [1e-3, '1e-3'],
  [2.82e-3, '2.82e-3 (below gl-matrix cut-off)'],
  [0.0632, '0.0632 (below three cut-off)'], [0.0633, '0.0633 (above three cut-off)'],
  [0.1, '0.1'], [1, '1'], [3, '3'], [Math.PI - 1e-6, 'pi - 1e-6'], [Math.PI - 1e-9, 'pi - 1e-9'],
];
const PAIRS_PER_ANGLE = 48;
const FIXED_US = [0.1, 0.25, 0.5, 0.75, 0.9] as const;
const RANDOM_US_PER_PAIR = 3;

const TIMING_PAIRS = 1024;
const SPLINE_KEYS = 12;
const PASS_FRAMES = 1000;
const RANDOM_SAMPLES = 4096;
const TIMING = { warmupMs: 120, roundMs: 20, rounds: 15 };
const SPEED_STEP = 1e-4;   // of a key interval, for angular velocity
const ACCEL_STEP = 1e-3;   // of a key interval, for angular acceleration

type Random = () => number;


/** A uniformly random unit quaternion (Shoemake, Graphics Gems III), normalized in doubles. */
function randomQuat(random: Random): Float64Array {
  const u0 = random(), t1 = 2 * Math.PI * random(), t2 = 2 * Math.PI * random();
  const r1 = Math.sqrt(1 - u0), r2 = Math.sqrt(u0);
  const q = [r1 * Math.sin(t1), r1 * Math.cos(t1), r2 * Math.sin(t2), r2 * Math.cos(t2)];
  const n = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
  return Float64Array.from(q, (c) => c / n);
}

function randomAxis(random: Random): number[] {
  for (;;) {
    const v = [2 * random() - 1, 2 * random() - 1, 2 * random() - 1];
    const n = Math.hypot(v[0]!, v[1]!, v[2]!);
    if (n > 0.1 && n <= 1) return v.map((c) => c / n);
  }
}

/**
 * b = a exp(axis angle / 2), computed in the reference's fixed point and rounded once per
 * component, so b is as close to unit and to the intended angle as doubles allow.
 */
function pairAt(random: Random, angle: number): [Float64Array, Float64Array] {
  const a = randomQuat(random);
  const b = quatToDoubles(multiplyFx(fxQuat(a), fxAxisAngle(randomAxis(random), angle)));
  return [a, b];
}

// ---------------------------------------------------------------------------------------------
// 6. slerp accuracy

interface Worst {
  angle: number;
  unit: number;
}

function accuracyTable(random: Random): void {
  const rows: string[][] = [];
  const checkPairs: Array<readonly [Float64Array, Float64Array, number]> = [];
  let threeSame = true, allMet = true;
  const out = new Float64Array(4), flat = new Float64Array(4), gm = new Float64Array(4);
  const qa = new Quaternion(), qb = new Quaternion(), qo = new Quaternion();
  for (const [angle, label] of ACCURACY_ANGLES) {
    const worst: Worst[] = [0, 1, 2].map(() => ({ angle: 0, unit: 0 }));
    for (let p = 0; p < PAIRS_PER_ANGLE; p++) {
      const [a, b] = pairAt(random, angle);
      // half the pairs with b of the other sign: the same rotation, the shorter arc either way
      if (p % 2 === 1) for (let i = 0; i < 4; i++) b[i] = -b[i]!;
      const us: number[] = [...FIXED_US];
      for (let k = 0; k < RANDOM_US_PER_PAIR; k++) us.push(random());
      if (p < 2) checkPairs.push([a, b, us[us.length - 1]!]);
      for (const u of us) {
        const ref = referenceSlerp(a, b, u);
        slerp(out, a, b, u);
        Quaternion.slerpFlat(asArray(flat), 0, asArray(a), 0, asArray(b), 0, u);
        qo.slerpQuaternions(qa.fromArray(a), qb.fromArray(b), u);
        threeSame &&= qo.x === flat[0] && qo.y === flat[1] && qo.z === flat[2] && qo.w === flat[3];
        quat.slerp(gm, a, b, u);
        [out, flat, gm].forEach((q, i) => {
          worst[i]!.angle = Math.max(worst[i]!.angle, angleError(q, ref));
          worst[i]!.unit = Math.max(worst[i]!.unit, unitError(q));
        });
      }
    }
    const ok = worst[0]!.angle <= ANGLE_GOAL && worst[0]!.unit <= UNIT_GOAL;
    allMet &&= ok;
    rows.push([label, ...worst.map((w) => sci(w.angle)), ...worst.map((w) => sci(w.unit)),
      times(worst[1]!.angle / Math.max(worst[0]!.angle, Number.MIN_VALUE)), met(ok)]);
  }
  const xs: number[] = [];
  for (let i = 0; i < 40; i++) xs.push(1e-6 + 1.5 * random());
  const check = referenceSelfCheck(checkPairs, xs);
  const below = (x: number) => (x === 0 ? '0 (below 2^-240)' : sci(x));
  printGrid('6. slerp accuracy: worst rotation-angle error (rad) and unit-length error against an exact reference', [
    'rotation angle a -> b (rad)', 'angle: inbetween', 'three.js', 'gl-matrix', 'unit: inbetween', 'three.js', 'gl-matrix',
    'three/ours', `met? (<= ${sci(ANGLE_GOAL)} both)`,
  ], rows, [
    `inbetween slerp(out, a, b, u); three.js Quaternion.slerpFlat (slerpQuaternions gave bitwise the same results: ${threeSame ? 'yes' : 'NO'}); gl-matrix quat.slerp.`,
    `${PAIRS_PER_ANGLE} seeded pairs per angle (a uniform random, b = a exp(n angle/2) rounded once, every second b negated),`,
    `  at u = ${FIXED_US.join(', ')} and ${RANDOM_US_PER_PAIR} random u each. Cut-offs: three lerps + normalizes below ${THREE_CUT.toPrecision(4)} rad,`,
    `  gl-matrix lerps without normalizing below ${GL_CUT.toPrecision(4)} rad. The best a double result can do is about 1e-16.`,
    'error = rotation angle between the result (its rotation, whatever its length) and the reference; unit = | |q| - 1 |, exact.',
    'reference (bench/rotationReference.ts): BigInt fixed point with 240 fraction bits, inputs decoded exactly from their bits;',
    `  self-check: pi by Machin matches ${check.piDigits} of 70 published digits; sin, cos, atan within ${check.mathUlps.toFixed(2)} ulp of Math's`,
    `  at 40 seeded x; sin^2 + cos^2 - 1 and atan(tan x) - x at most ${below(check.identities)}; slerp from a and the same slerp`,
    `  computed back from b by 1 - u differ by ${below(check.twoRoutes)} rad; angle(a, s(u)) = u angle(a, b) and angle(s(u), b) =`,
    `  (1 - u) angle(a, b) to ${below(check.split)} rad (${checkPairs.length} pairs over all angles).`,
    `goal met at every angle: ${met(allMet)}`,
  ]);
}

// ---------------------------------------------------------------------------------------------
// 7. ns per slerp call

interface SlerpPool {
  readonly a: Float64Array[];
  readonly b: Float64Array[];
  readonly flatA: Float64Array;
  readonly flatB: Float64Array;
  readonly qa: Quaternion[];
  readonly qb: Quaternion[];
  readonly u: Float64Array;
}

function slerpPool(random: Random, angle: () => number): SlerpPool {
  const a: Float64Array[] = [], b: Float64Array[] = [];
  const flatA = new Float64Array(TIMING_PAIRS * 4), flatB = new Float64Array(TIMING_PAIRS * 4);
  const u = new Float64Array(TIMING_PAIRS);
  for (let i = 0; i < TIMING_PAIRS; i++) {
    const [p, q] = pairAt(random, angle());
    if (random() < 0.5) for (let k = 0; k < 4; k++) q[k] = -q[k]!;
    a.push(p);
    b.push(q);
    flatA.set(p, i * 4);
    flatB.set(q, i * 4);
    u[i] = random();
  }
  return {
    a, b, flatA, flatB, u,
    qa: a.map((q) => new Quaternion().fromArray(q)),
    qb: b.map((q) => new Quaternion().fromArray(q)),
  };
}

function slerpSides(pool: SlerpPool): Timed[] {
  const out = new Float64Array(4), gm = new Float64Array(4), flat = new Float64Array(4);
  const qo = new Quaternion();
  const { a, b, flatA, flatB, qa, qb, u } = pool;
  const flatOut = asArray(flat), arrA = asArray(flatA), arrB = asArray(flatB);
  return [
    {
      ops: TIMING_PAIRS,
      run: () => {
        let acc = 0;
        for (let i = 0; i < TIMING_PAIRS; i++) acc += slerp(out, a[i]!, b[i]!, u[i]!)[3]!;
        return acc;
      },
    },
    {
      ops: TIMING_PAIRS,
      run: () => {
        let acc = 0;
        for (let i = 0; i < TIMING_PAIRS; i++) {
          Quaternion.slerpFlat(flatOut, 0, arrA, i * 4, arrB, i * 4, u[i]!);
          acc += flat[3]!;
        }
        return acc;
      },
    },
    {
      ops: TIMING_PAIRS,
      run: () => {
        let acc = 0;
        for (let i = 0; i < TIMING_PAIRS; i++) acc += qo.slerpQuaternions(qa[i]!, qb[i]!, u[i]!).w;
        return acc;
      },
    },
    {
      ops: TIMING_PAIRS,
      run: () => {
        let acc = 0;
        for (let i = 0; i < TIMING_PAIRS; i++) acc += quat.slerp(gm, a[i]!, b[i]!, u[i]!)[3]!;
        return acc;
      },
    },
  ];
}

/** Returns our median ns per slerp call on the random-angle pool. */
function slerpTimeTable(random: Random): number {
  const rows: string[][] = [];
  const cases: Array<readonly [string, () => number]> = [
    ['random angles in (0, pi), random u', () => Math.PI * random()],
    ['angle 1e-3 (three, gl-matrix: linear branch)', () => 1e-3],
  ];
  let oursRandom = 0;
  for (const [label, angle] of cases) {
    const [ours, flat, objects, gm] = compareMany(slerpSides(slerpPool(random, angle)), TIMING);
    if (oursRandom === 0) oursRandom = ours!;
    const rf = flat! / ours!, ro = objects! / ours!;
    rows.push([label, ns(ours!), ns(flat!), ns(objects!), ns(gm!), times(rf), times(ro), times(gm! / ours!),
      `>= ${times(1 / TIME_GOAL)}`, met(rf >= 1 / TIME_GOAL), met(ro >= 1 / TIME_GOAL)]);
  }
  printGrid('7. ns per slerp call', [
    'pairs', 'inbetween slerp', 'three slerpFlat', 'three slerpQuaternions', 'gl-matrix quat.slerp',
    'slerpFlat/ours', 'slerpQuat./ours', 'gl-matrix/ours', 'goal', 'met? (slerpFlat)', 'met? (slerpQuat.)',
  ], rows, [
    `${TIMING_PAIRS} seeded pairs per case, half with b negated, random u; median of ${TIMING.rounds} interleaved rounds of process CPU time after warm-up (harness.ts).`,
    'inbetween and gl-matrix: a Float64Array(4) per quaternion; slerpFlat: offsets into flat Float64Arrays (as three\'s',
    '  QuaternionLinearInterpolant calls it); slerpQuaternions: three Quaternion objects. ratio = theirs / ours (above 1: ours faster);',
    `  goal: ours at most ${TIME_GOAL} x three's time, i.e. ratio >= ${times(1 / TIME_GOAL)}, judged against each of three's two calls.`,
    'below its cut-off three (and gl-matrix) interpolate linearly, no trigonometry: cheaper, and 1e-12 rad off at 1e-3 (section 6).',
  ]);
  return oursRandom;
}

// ---------------------------------------------------------------------------------------------
// 8. Spline evaluation

function splineKeys(random: Random): Float64Array[] {
  const keys = [randomQuat(random)];
  while (keys.length < SPLINE_KEYS) {
    // a turn of 0.3 to 2 rad about a random axis from the key before
    const next = quatToDoubles(multiplyFx(fxQuat(keys[keys.length - 1]!), fxAxisAngle(randomAxis(random), 0.3 + 1.7 * random())));
    keys.push(next);
  }
  return keys;
}

/**
 * three's interpolant for a QuaternionKeyframeTrack with the keys at times 0, 1, 2, ...
 * (track.createInterpolant is set at run time by setInterpolation; @types/three omits it).
 * float64: the track's values as a Float64Array instead of its default Float32Array.
 */
function threeInterpolant(keys: Float64Array, float64: boolean): Interpolant {
  const count = keys.length / 4;
  const track = new QuaternionKeyframeTrack('.quaternion', Array.from({ length: count }, (_, i) => i), Array.from(keys));
  if (float64) track.values = Float64Array.from(keys) as unknown as Float32Array;
  return (track as unknown as { createInterpolant(): Interpolant }).createInterpolant();
}

/** three's flat-array statics are typed for number[]; they index any array. */
function asArray(a: Float64Array): number[] {
  return a as unknown as number[];
}

const METHODS: readonly QuaternionMethod[] = ['slerp', 'bezier', 'squad', 'c2'];

function splineTable(random: Random, slerpNs: number, splines: ReadonlyMap<QuaternionMethod, QuaternionSpline>): void {
  const keys = splines.get('slerp')!.keys;
  const segments = SPLINE_KEYS - 1;
  const interpolant = threeInterpolant(keys, false);
  const keyViews = Array.from({ length: SPLINE_KEYS }, (_, i) => keys.slice(i * 4, i * 4 + 4));
  const ordered = new Float64Array(PASS_FRAMES), shuffled = new Float64Array(RANDOM_SAMPLES);
  for (let i = 0; i < PASS_FRAMES; i++) ordered[i] = i / (PASS_FRAMES - 1);
  for (let i = 0; i < RANDOM_SAMPLES; i++) shuffled[i] = random();
  const passes = 4;
  const out = new Float64Array(4);
  const sides = (us: Float64Array, reps: number): Timed[] => {
    const seg = Int32Array.from(us, (u) => Math.min(segments - 1, Math.floor(u * segments)));
    const vs = Float64Array.from(us, (u, i) => u * segments - seg[i]!);
    const n = us.length, ops = n * reps;
    const spline = (method: QuaternionMethod): Timed => {
      const s = splines.get(method)!;
      return {
        ops,
        run: () => {
          let acc = 0;
          for (let r = 0; r < reps; r++) for (let i = 0; i < n; i++) acc += s.at(us[i]!, out)[3]!;
          return acc;
        },
      };
    };
    return [
      {
        ops,
        run: () => {
          let acc = 0;
          for (let r = 0; r < reps; r++) {
            for (let i = 0; i < n; i++) acc += interpolant.evaluate(us[i]! * segments)[3]!;
          }
          return acc;
        },
      },
      {
        ops,
        run: () => {
          let acc = 0;
          for (let r = 0; r < reps; r++) {
            for (let i = 0; i < n; i++) acc += slerp(out, keyViews[seg[i]!]!, keyViews[seg[i]! + 1]!, vs[i]!)[3]!;
          }
          return acc;
        },
      },
      ...METHODS.map(spline),
      {
        // for scale: one 4-number view of a Float64Array, the way the engine passes keys around
        ops,
        run: () => {
          let acc = 0;
          for (let r = 0; r < reps; r++) for (let i = 0; i < n; i++) acc += keys.subarray(seg[i]! * 4, seg[i]! * 4 + 4)[3]!;
          return acc;
        },
      },
    ];
  };
  const inOrder = compareMany(sides(ordered, passes), TIMING);
  const randomOrder = compareMany(sides(shuffled, 1), TIMING);
  const label = ['three QuaternionKeyframeTrack (linear)', 'slerp() between the keys (the unit)', ...METHODS.map((m) => `createQuaternionSpline '${m}'.at`)];
  const viewNs = inOrder[label.length]!;
  const rows = label.map((name, i) => {
    const isBezier = i === 3;
    const units = inOrder[i]! / inOrder[1]!;
    return [
      name, ns(inOrder[i]!), ns(randomOrder[i]!), i === 0 ? '-' : times(inOrder[0]! / inOrder[i]!),
      `${units.toFixed(2)}`, `${(randomOrder[i]! / randomOrder[1]!).toFixed(2)}`,
      isBezier ? `<= ${BEZIER_GOAL} slerps` : 'info', isBezier ? met(units <= BEZIER_GOAL && randomOrder[i]! / randomOrder[1]! <= BEZIER_GOAL) : '-',
    ];
  });
  printGrid(`8. Spline evaluation, ns per sample: createQuaternionSpline(keys, { method }).at(u, out) vs three.js QuaternionKeyframeTrack`, [
    'method', 'in order', 'random u', 'three/this (in order)', 'slerps (in order)', 'slerps (random)', 'goal', 'met?',
  ], rows, [
    `${SPLINE_KEYS} seeded keys, each a turn of 0.3 to 2 rad from the one before; three's track has the same keys at times 0..${segments}`,
    '  (its default Float32Array values), sampled by track.createInterpolant().evaluate(u * ' + segments + ').',
    `in order: ${passes} passes of ${PASS_FRAMES} frames from u = 0 to 1 (playback; three's interpolant caches its key index);`,
    `  random: ${RANDOM_SAMPLES} seeded u. "slerps" = ns per sample / ns of a bare slerp() call on the same segment and v, in the same run.`,
    `  (section 7's random-pair slerp: ${ns(slerpNs)}; a Bezier sample in those units: ${(inOrder[3]! / slerpNs).toFixed(2)} in order, ${(randomOrder[3]! / slerpNs).toFixed(2)} random.)`,
    `for scale, in the same rounds: one keys.subarray(4 i, 4 i + 4) view costs ${ns(viewNs)} in order, ${ns(randomOrder[label.length]!)} random.`,
    'three/this = three ns / ours ns (below 1: three faster; three only slerps linearly).',
  ]);
}

// ---------------------------------------------------------------------------------------------
// 9. Continuity at the keys

type Sampler = (t: number, out: Float64Array) => Float64Array;

function mulD(out: Float64Array, a: Float64Array, b: Float64Array): Float64Array {
  const [ax, ay, az, aw] = a as unknown as [number, number, number, number];
  const [bx, by, bz, bw] = b as unknown as [number, number, number, number];
  out[0] = ax * bw + aw * bx + ay * bz - az * by;
  out[1] = ay * bw + aw * by + az * bx - ax * bz;
  out[2] = az * bw + aw * bz + ax * by - ay * bx;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** The world-frame rotation vector from q0 to q: 2 log(q q0^-1), along the shorter arc. */
function rotationVector(q: Float64Array, q0: Float64Array): number[] {
  const inv = Float64Array.of(-q0[0]!, -q0[1]!, -q0[2]!, q0[3]!);
  const d = mulD(new Float64Array(4), q, inv);
  const sign = d[3]! < 0 ? -1 : 1;
  const s = Math.hypot(d[0]!, d[1]!, d[2]!);
  if (s === 0) return [0, 0, 0];
  const k = (2 * Math.atan2(s, sign * d[3]!)) / s * sign;
  return [d[0]! * k, d[1]! * k, d[2]! * k];
}

/** The rotation angle between q and p, 2 atan2(|v|, |w|) of p^-1 q. */
function angleBetween(q: Float64Array, p: Float64Array): number {
  const d = mulD(new Float64Array(4), Float64Array.of(-p[0]!, -p[1]!, -p[2]!, p[3]!), q);
  return 2 * Math.atan2(Math.hypot(d[0]!, d[1]!, d[2]!), Math.abs(d[3]!));
}

interface Jumps {
  speed: number;
  velocity: number;
  acceleration: number;
  meanSpeed: number;
}

/**
 * At each interior key t = k: one-sided angular velocity and acceleration from each side, by
 * second-order one-sided differences of v(s) = 2 log(q(k + s) q(k)^-1) (v(0) = 0, v'(0) = omega,
 * v''(0) = d omega / dt).
 */
function jumpsAtKeys(sample: Sampler): Jumps {
  const q0 = new Float64Array(4), q = new Float64Array(4);
  const v = (k: number, s: number) => rotationVector(sample(k + s, q), q0);
  let speed = 0, velocity = 0, acceleration = 0, total = 0;
  for (let k = 1; k < SPLINE_KEYS - 1; k++) {
    sample(k, q0);
    const h = SPEED_STEP, g = ACCEL_STEP;
    const vr1 = v(k, h), vr2 = v(k, 2 * h), vl1 = v(k, -h), vl2 = v(k, -2 * h);
    const right = vr1.map((x, i) => (4 * x - vr2[i]!) / (2 * h));
    const left = vl1.map((x, i) => (4 * x - vl2[i]!) / (-2 * h));
    const ar = [v(k, g), v(k, 2 * g), v(k, 3 * g)], al = [v(k, -g), v(k, -2 * g), v(k, -3 * g)];
    const accR = [0, 1, 2].map((i) => (-5 * ar[0]![i]! + 4 * ar[1]![i]! - ar[2]![i]!) / (g * g));
    const accL = [0, 1, 2].map((i) => (-5 * al[0]![i]! + 4 * al[1]![i]! - al[2]![i]!) / (g * g));
    const sr = Math.hypot(...right), sl = Math.hypot(...left);
    speed = Math.max(speed, Math.abs(sr - sl));
    velocity = Math.max(velocity, Math.hypot(...right.map((x, i) => x - left[i]!)));
    acceleration = Math.max(acceleration, Math.hypot(...accR.map((x, i) => x - accL[i]!)));
    total += (sr + sl) / 2;
  }
  return { speed, velocity, acceleration, meanSpeed: total / (SPLINE_KEYS - 2) };
}

function continuityTable(splines: ReadonlyMap<QuaternionMethod, QuaternionSpline>): void {
  const segments = SPLINE_KEYS - 1;
  const interpolant = threeInterpolant(splines.get('slerp')!.keys, true);
  const samplers: Array<readonly [string, Sampler]> = [
    ['three QuaternionKeyframeTrack (linear slerp)', (t, out) => {
      const r = interpolant.evaluate(t);
      for (let i = 0; i < 4; i++) out[i] = r[i]!;
      return out;
    }],
    ...METHODS.map((m) => [`inbetween '${m}'`, (t: number, out: Float64Array) => splines.get(m)!.at(t / segments, out)] as const),
  ];
  // the same keys at the same times: ours 'slerp' and three's track are the same curve
  let agree = 0;
  const a = new Float64Array(4), b = new Float64Array(4);
  for (let i = 0; i <= 10_000; i++) {
    const t = (segments * i) / 10_000;
    agree = Math.max(agree, angleBetween(samplers[0]![1](t, a), samplers[1]![1](t, b)));
  }
  const rows = samplers.map(([name, sample]) => {
    const j = jumpsAtKeys(sample);
    return [name, sci(j.speed), sci(j.speed / j.meanSpeed), sci(j.velocity), sci(j.acceleration), j.meanSpeed.toFixed(3)];
  });
  printGrid('9. Continuity at the keys (information): largest jump across an interior key, one key per second', [
    'curve', 'angular speed jump (rad/s)', 'jump / mean speed', '|omega jump| (rad/s)', '|accel. jump| (rad/s^2)', 'mean speed (rad/s)',
  ], rows, [
    `the same ${SPLINE_KEYS} keys as section 8 (three's track given Float64Array values here, so float32 rounding does not`,
    `  show up as jumps); one-sided second-order differences of 2 log(q(k + s) q(k)^-1), s = ${SPEED_STEP} (velocity)`,
    `  and ${ACCEL_STEP} (acceleration) of a key interval; the differences' own error puts the floor for a continuous quantity`,
    '  near 1e-7 rad/s for velocity and 1e-5 rad/s^2 for acceleration.',
    `three's track and ours 'slerp' agree to ${sci(agree)} rad at 10001 evenly spaced times.`,
    "linear slerp (three's only quaternion track, and ours 'slerp') turns at a constant speed per segment and changes speed",
    "  and axis at every key; 'bezier' and 'squad' are C1 (velocity continuous); 'c2' is also continuous in acceleration.",
  ]);
}

// ---------------------------------------------------------------------------------------------

export function rotationBench(): void {
  const started = performance.now();
  console.log('\n--- rotation: inbetween slerp and quaternion splines vs three.js and gl-matrix ---');
  accuracyTable(mulberry32(21));
  const slerpNs = slerpTimeTable(mulberry32(22));
  const keys = splineKeys(mulberry32(23));
  const splines = new Map(METHODS.map((m) => [m, createQuaternionSpline(keys, { method: m })] as const));
  splineTable(mulberry32(24), slerpNs, splines);
  continuityTable(splines);
  console.log(`\nrotation section done in ${((performance.now() - started) / 1000).toFixed(1)} s`);
}
