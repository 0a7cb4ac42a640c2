/**
 * npm run bench: the engine's Catmull-Rom curves and arc length side by side with three.js
 * CatmullRomCurve3 on the same points, then (bench/rotation.ts) slerp and quaternion splines
 * against three.js and gl-matrix, then (bench/frames.ts) frames along a path against three.js
 * computeFrenetFrames, then (bench/deform.ts) the global deformation stack and the warp
 * against three.js Matrix4 per vertex and the formulas one step at a time, then (bench/ffd.ts)
 * free-form deformation against the seed's formula written naively, then
 * (bench/keyframes.ts) keyframe tracks against three.js AnimationMixer, then (bench/paths.ts)
 * smoothing digitized points and paths across a terrain against plain loops, then
 * (bench/shape.ts) radial and axial resampling through a grid against the brute force, then
 * (bench/morph.ts) image morphing against the Beier-Neely formula written naively, in one run.
 * Prints plain-text tables of accuracy,
 * time and the ratio three.js / inbetween (above 1: inbetween is better, i.e. more accurate
 * or faster). Goals are reported, never asserted; the process fails only when the two
 * curves are not the same curve (then no comparison would be fair).
 */
import { CatmullRomCurve3, Vector3 } from 'three';
import {
  arcLength, createCurve, createPathMotion, easeLinear, parameterizeByArcLength,
  type ArcLengthParameterization, type Curve,
} from '../src/engine/index';
import { compare, mulberry32, ns, printTable, sci, times, type Row, met } from './harness';
import { CASES, threeCurveType, type BenchCase } from './pointSets';
import { legendreRule, ourDerivativeLength, ReferenceCurve, ruleSelfCheck } from './reference';
import { deformBench } from './deform';
import { ffdBench } from './ffd';
import { framesBench } from './frames';
import { keyframesBench } from './keyframes';
import { morphBench } from './morph';
import { pathsBench } from './paths';
import { shapeBench } from './shape';
import { rotationBench } from './rotation';

const started = performance.now();

// Reference quadrature: 20-point Gauss-Legendre, 4096 panels per segment for whole lengths and
// 256 panels per unit of local v for steps; a 16-point rule on 4x fewer panels estimates its error.
const FINE = legendreRule(20);
const COARSE = legendreRule(16);
const LENGTH_PANELS_FINE = 4096, LENGTH_PANELS_COARSE = 1024;
const STEP_PANELS_FINE = 256, STEP_PANELS_COARSE = 64;

// Correctness thresholds: the two curves must agree to rounding.
const POINT_TOLERANCE = 1e-12;       // relative to the points' bounding-box diagonal
const DERIVATIVE_TOLERANCE = 1e-10;  // relative to the largest |dP/du|

const STEP_COUNTS = [100, 1000] as const;
const STEP_GOAL = 1e-6;
const LENGTH_GOAL = 1e-10;
const SAMPLE_GOAL = 1;    // three / ours, ns per arc-length sample
const BATCH_GOAL = 10;    // three / ours, ns per point in batch
const BATCH_SIZE = 100_000;
const PASS_STEPS = 1000;  // one playback pass: 1000 frames from s = 0 to s = length
const RANDOM_SAMPLES = 16_384;

interface Prepared {
  readonly c: BenchCase;
  readonly ours: Curve;
  readonly three: CatmullRomCurve3;
  readonly vectors: Vector3[];
  readonly ref: ReferenceCurve;
  readonly param: ArcLengthParameterization;
  readonly refLength: number;
}

function specOf(c: BenchCase) {
  return { kind: 'catmull-rom' as const, points: c.points, parameterization: c.parameterization, closed: c.closed };
}


function prepare(c: BenchCase): Prepared {
  const ours = createCurve(specOf(c));
  const vectors = c.points.map(([x, y, z]) => new Vector3(x, y, z));
  const three = new CatmullRomCurve3(vectors, c.closed, threeCurveType(c.parameterization));
  const ref = new ReferenceCurve(three);
  const param = parameterizeByArcLength(ours);
  const refLength = ref.length(0, 1, FINE, LENGTH_PANELS_FINE);
  return { c, ours, three, vectors, ref, param, refLength };
}

// ---------------------------------------------------------------------------------------------
// 0. The curves are the same curve

function checkCurves(cases: readonly Prepared[]): boolean {
  const rows: Row[] = [];
  const random = mulberry32(1);
  let allOk = true;
  const rule = ruleSelfCheck(FINE);
  for (const p of cases) {
    const { ours, three, ref } = p;
    const n = ref.segments;
    const us: number[] = [];
    for (let i = 0; i <= 20_000; i++) us.push(i / 20_000);
    for (let i = 0; i < 5000; i++) us.push(random());
    for (let i = 0; i <= n; i++) for (const e of [-1e-12, 0, 1e-12]) us.push(Math.min(1, Math.max(0, i / n + e)));
    let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (const [x, y, z] of p.c.points) {
      lo = [Math.min(lo[0]!, x), Math.min(lo[1]!, y), Math.min(lo[2]!, z)];
      hi = [Math.max(hi[0]!, x), Math.max(hi[1]!, y), Math.max(hi[2]!, z)];
    }
    const extent = Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!);
    const a = new Float64Array(3), b = new Vector3(), da = new Float64Array(3), db = new Float64Array(3);
    let pointDiff = 0, derivDiff = 0, maxSpeed = 0;
    for (const u of us) {
      ours.point(u, a);
      three.getPoint(u, b);
      pointDiff = Math.max(pointDiff, Math.hypot(a[0]! - b.x, a[1]! - b.y, a[2]! - b.z));
      ours.derivative(u, da);
      ref.derivative(u, db);
      derivDiff = Math.max(derivDiff, Math.hypot(da[0]! - db[0]!, da[1]! - db[1]!, da[2]! - db[2]!));
      maxSpeed = Math.max(maxSpeed, Math.hypot(db[0]!, db[1]!, db[2]!));
    }
    const recovery = ref.recoveryError(random, 200) / extent;
    const pointRel = pointDiff / extent, derivRel = derivDiff / maxSpeed;
    const segOk = ours.segmentCount === n;
    const pointOk = pointRel <= POINT_TOLERANCE, derivOk = derivRel <= DERIVATIVE_TOLERANCE;
    const recoveryOk = recovery <= POINT_TOLERANCE;
    allOk &&= segOk && pointOk && derivOk && recoveryOk;
    rows.push(
      [`${p.c.name}: segments`, String(ours.segmentCount), String(n), '-', 'equal', met(segOk)],
      [`${p.c.name}: max |P - P_three| / extent, ${us.length} u`, sci(pointRel), '(getPoint)', '-', `<= ${sci(POINT_TOLERANCE)}`, met(pointOk)],
      [`${p.c.name}: max |dP/du - ref| / max|dP/du|`, sci(derivRel), '(ref cubic)', '-', `<= ${sci(DERIVATIVE_TOLERANCE)}`, met(derivOk)],
      [`${p.c.name}: ref cubic vs getPoint / extent`, '-', sci(recovery), '-', `<= ${sci(POINT_TOLERANCE)}`, met(recoveryOk)],
    );
  }
  printTable('0. Same curve: inbetween catmull-rom vs three.js CatmullRomCurve3 (correctness; a NO here fails the run)', rows, [
    'u: 20001 evenly spaced, 5000 seeded random, and every join at -1e-12, 0, +1e-12.',
    "ref cubic: three's getPoint sampled at v = 0, 1/3, 2/3, 1 of each segment, solved for monomial",
    '  coefficients (bench/reference.ts); its analytic derivative is the reference integrand.',
    `Gauss-Legendre 20-point rule (bench's own nodes): worst error on x^0..x^39 = ${sci(rule)}.`,
  ]);
  return allOk;
}

// ---------------------------------------------------------------------------------------------
// 1. Length

function lengthTable(cases: readonly Prepared[]): void {
  const rows: Row[] = [];
  const notes: string[] = [];
  for (const p of cases) {
    const ours = arcLength(p.ours);
    const three = new CatmullRomCurve3(p.vectors, p.c.closed, threeCurveType(p.c.parameterization)).getLength();
    const fine2000 = new CatmullRomCurve3(p.vectors, p.c.closed, threeCurveType(p.c.parameterization));
    fine2000.arcLengthDivisions = 2000;
    const three2000 = fine2000.getLength();
    const L = p.refLength;
    const coarse = p.ref.length(0, 1, COARSE, LENGTH_PANELS_COARSE);
    const cross = ourDerivativeLength(p.ours, FINE, LENGTH_PANELS_FINE);
    const eo = Math.abs(ours - L) / L, et = Math.abs(three - L) / L;
    rows.push([`${p.c.name}: |L - L_ref| / L_ref`, sci(eo), sci(et), times(et / Math.max(eo, Number.EPSILON)),
      `<= ${sci(LENGTH_GOAL)}`, met(eo <= LENGTH_GOAL)]);
    notes.push(`${p.c.name}: L_ref = ${L.toPrecision(17)}; ref self-check (16-pt, ${LENGTH_PANELS_COARSE} panels) ${sci(Math.abs(coarse - L) / L)};`
      + ` same quadrature on our curve.derivative ${sci(Math.abs(cross - L) / L)}; three at 2000 divisions ${sci(Math.abs(three2000 - L) / L)}.`);
  }
  printTable('1. Length: arcLength(curve) (default adaptive-gauss 1e-12) vs getLength() (200 divisions), relative error against L_ref', rows, [
    `L_ref: composite 20-point Gauss-Legendre, ${LENGTH_PANELS_FINE} panels per segment, on |dP/dv| of the cubics recovered from three's getPoint.`,
    'ratio = three error / inbetween error (floored at 2.2e-16). Goal 1e-10 is the engine\'s documented accuracy.',
    ...notes,
  ]);
}

// ---------------------------------------------------------------------------------------------
// 2. Equal steps

interface StepResult {
  readonly worst: number;
  /** u at the start and end of the worst step. */
  readonly from: number;
  readonly to: number;
}

function stepDeviation(p: Prepared, us: Float64Array, stats: { refDisagreement: number }): StepResult {
  const ideal = p.refLength / (us.length - 1);
  let worst = 0, at = 0;
  for (let i = 0; i + 1 < us.length; i++) {
    const step = p.ref.length(us[i]!, us[i + 1]!, FINE, STEP_PANELS_FINE);
    const check = p.ref.length(us[i]!, us[i + 1]!, COARSE, STEP_PANELS_COARSE);
    stats.refDisagreement = Math.max(stats.refDisagreement, Math.abs(check - step) / ideal);
    const deviation = Math.abs(step / ideal - 1);
    if (deviation > worst) {
      worst = deviation;
      at = i;
    }
  }
  return { worst, from: us[at]!, to: us[at + 1]! };
}

/** Whether a segment join lies inside one of three's table chords that the step [from, to] touches. */
function chordHasJoin(p: Prepared, from: number, to: number): boolean {
  const divisions = p.three.arcLengthDivisions, n = p.ref.segments;
  const lo = Math.floor(from * divisions) / divisions, hi = (Math.floor(to * divisions) + 1) / divisions;
  for (let i = 1; i < n; i++) if (i / n > lo && i / n < hi && (i * divisions) % n !== 0) return true;
  return false;
}

function stepTable(cases: readonly Prepared[]): void {
  const rows: Row[] = [];
  const notes: string[] = [];
  const stats = { refDisagreement: 0 };
  for (const p of cases) {
    const extra: string[] = [];
    for (const N of STEP_COUNTS) {
      const oursU = new Float64Array(N + 1), threeU = new Float64Array(N + 1);
      for (let i = 0; i <= N; i++) {
        oursU[i] = p.param.parameterAt((p.param.length * i) / N);
        // getUtoTmapping(u, distance): a distance of 0 is falsy, so three uses u * its length
        threeU[i] = p.three.getUtoTmapping(i / N, 0);
      }
      const ro = stepDeviation(p, oursU, stats), rt = stepDeviation(p, threeU, stats);
      const eo = ro.worst, et = rt.worst;
      rows.push([`${p.c.name}: N = ${N}, max |step/ideal - 1|`, sci(eo), sci(et),
        times(et / Math.max(eo, Number.EPSILON)), `<= ${sci(STEP_GOAL)}`, met(eo <= STEP_GOAL)]);
      if (N === 1000) {
        extra.push(`three's worst step u ${rt.from.toFixed(5)}..${rt.to.toFixed(5)}, `
          + `${chordHasJoin(p, rt.from, rt.to) ? 'in a table chord that straddles a segment join' : 'no segment join in its table chords'}`);
        const t2000 = new CatmullRomCurve3(p.vectors, p.c.closed, threeCurveType(p.c.parameterization));
        t2000.arcLengthDivisions = 2000;
        const u2000 = new Float64Array(N + 1);
        for (let i = 0; i <= N; i++) u2000[i] = t2000.getUtoTmapping(i / N, 0);
        extra.push(`three at 2000 divisions: ${sci(stepDeviation(p, u2000, stats).worst)}`);
      }
    }
    notes.push(`${p.c.name}, N = 1000: ${extra.join('; ')}`);
  }
  printTable('2. Equal steps: N steps of length/N by parameterAt(s) vs getUtoTmapping(u) (getPointAt), true step by the reference', rows, [
    'ideal = L_ref / N; step = reference arc length between consecutive samples (20-point Gauss-Legendre,',
    `  ${STEP_PANELS_FINE} panels per unit v); ratio = three / inbetween.`,
    `reference self-check: 16-point rule on ${STEP_PANELS_COARSE} panels per unit v differs by at most ${sci(stats.refDisagreement)} of a step.`,
    ...notes,
  ]);
}

// ---------------------------------------------------------------------------------------------
// 3. ns per arc-length sample

function sampleTable(cases: readonly Prepared[]): void {
  const rows: Row[] = [];
  const random = mulberry32(7);
  const fractions = new Float64Array(RANDOM_SAMPLES);
  for (let i = 0; i < fractions.length; i++) fractions[i] = random();
  for (const p of cases) {
    const { ours, three, param } = p;
    const L = param.length;
    const out = new Float64Array(3);
    const v = new Vector3();
    const passes = 10;
    const ds = L / (PASS_STEPS - 1), du = 1 / (PASS_STEPS - 1);
    const oursOrdered = {
      ops: passes * PASS_STEPS,
      run: () => {
        let acc = 0;
        for (let pass = 0; pass < passes; pass++) {
          for (let i = 0; i < PASS_STEPS; i++) {
            ours.point(param.parameterAt(Math.min(L, i * ds)), out);
            acc += out[0]!;
          }
        }
        return acc;
      },
    };
    const threeOrdered = {
      ops: passes * PASS_STEPS,
      run: () => {
        let acc = 0;
        for (let pass = 0; pass < passes; pass++) {
          for (let i = 0; i < PASS_STEPS; i++) {
            three.getPointAt(Math.min(1, i * du), v);
            acc += v.x;
          }
        }
        return acc;
      },
    };
    const ordered = compare(oursOrdered, threeOrdered);
    const randomOrder = compare(
      {
        ops: RANDOM_SAMPLES,
        run: () => {
          let acc = 0;
          for (let i = 0; i < RANDOM_SAMPLES; i++) {
            ours.point(param.parameterAt(fractions[i]! * L), out);
            acc += out[0]!;
          }
          return acc;
        },
      },
      {
        ops: RANDOM_SAMPLES,
        run: () => {
          let acc = 0;
          for (let i = 0; i < RANDOM_SAMPLES; i++) {
            three.getPointAt(fractions[i]!, v);
            acc += v.x;
          }
          return acc;
        },
      },
    );
    const motion = createPathMotion(ours, easeLinear(), { durationSec: 1 });
    const motionOrdered = compare(
      {
        ops: passes * PASS_STEPS,
        run: () => {
          let acc = 0;
          for (let pass = 0; pass < passes; pass++) {
            for (let i = 0; i < PASS_STEPS; i++) {
              motion.positionAt(Math.min(1, i * du), out);
              acc += out[0]!;
            }
          }
          return acc;
        },
      },
      threeOrdered,
    );
    const row = (what: string, r: { a: number; b: number }, goal: boolean): Row => {
      const ratio = r.b / r.a;
      return [`${p.c.name}: ${what}`, ns(r.a), ns(r.b), times(ratio), goal ? `>= ${SAMPLE_GOAL}x` : 'info', goal ? met(ratio >= SAMPLE_GOAL) : '-'];
    };
    rows.push(
      row(`in order (${PASS_STEPS}-frame passes)`, ordered, true),
      row('random order', randomOrder, true),
      row('createPathMotion.positionAt, in order', motionOrdered, false),
    );
  }
  printTable('3. ns per arc-length sample, s -> position: parameterAt(s) + point(u, out) vs getPointAt(u, target)', rows, [
    'median of 9 interleaved rounds of process CPU time after warm-up (bench/harness.ts); ratio = three ns / inbetween ns (above 1: inbetween faster).',
    `in order: s = 0 .. length in ${PASS_STEPS} equal steps, repeated (playback); random: ${RANDOM_SAMPLES} seeded fractions.`,
    'createPathMotion row: linear ease, positionAt(timeSec) (adds ease call and argument checks) vs the same three loop.',
  ]);
}

// ---------------------------------------------------------------------------------------------
// 4. Batch evaluation

function batchTable(cases: readonly Prepared[]): void {
  const rows: Row[] = [];
  const random = mulberry32(11);
  const sorted = new Float64Array(BATCH_SIZE), shuffled = new Float64Array(BATCH_SIZE);
  for (let i = 0; i < BATCH_SIZE; i++) {
    sorted[i] = i / (BATCH_SIZE - 1);
    shuffled[i] = random();
  }
  const outOurs = new Float64Array(BATCH_SIZE * 3), outThree = new Float64Array(BATCH_SIZE * 3);
  for (const p of cases) {
    const { ours, three } = p;
    const v = new Vector3();
    for (const [label, us] of [['sorted u', sorted], ['random u', shuffled]] as const) {
      const r = compare(
        { ops: BATCH_SIZE, run: () => ours.pointsInto(us, outOurs)[BATCH_SIZE]! },
        {
          ops: BATCH_SIZE,
          run: () => {
            for (let i = 0, j = 0; i < BATCH_SIZE; i++, j += 3) {
              three.getPoint(us[i]!, v);
              outThree[j] = v.x;
              outThree[j + 1] = v.y;
              outThree[j + 2] = v.z;
            }
            return outThree[BATCH_SIZE]!;
          },
        },
      );
      const ratio = r.b / r.a;
      rows.push([`${p.c.name}: ${BATCH_SIZE / 1000}k ${label}, per point`, ns(r.a), ns(r.b), times(ratio), `>= ${BATCH_GOAL}x`, met(ratio >= BATCH_GOAL)]);
    }
  }
  printTable('4. Batch evaluation: curve.pointsInto(us, out) vs a loop of getPoint(u, target) copied into a Float64Array', rows, [
    'ratio = three ns / inbetween ns per point.',
  ]);
}

// ---------------------------------------------------------------------------------------------
// 5. Construction

function constructionTable(cases: readonly Prepared[]): void {
  const rows: Row[] = [];
  const opts = { warmupMs: 80, roundMs: 15, rounds: 9 };
  for (const p of cases) {
    const spec = specOf(p.c);
    const type = threeCurveType(p.c.parameterization);
    const out = new Float64Array(3);
    const v = new Vector3();
    const fresh = () => new CatmullRomCurve3(p.vectors, p.c.closed, type);
    const create = compare(
      { ops: 1, run: () => createCurve(spec).segmentCount },
      { ops: 1, run: () => fresh().points.length },
      opts,
    );
    const table = compare(
      { ops: 1, run: () => parameterizeByArcLength(p.ours).length },
      { ops: 1, run: () => fresh().getLengths().length },
      opts,
    );
    const length = compare(
      { ops: 1, run: () => arcLength(p.ours) },
      { ops: 1, run: () => fresh().getLength() },
      opts,
    );
    const rebuild = compare(
      {
        ops: 1,
        run: () => {
          const c = createCurve(spec);
          const q = parameterizeByArcLength(c);
          return c.point(q.parameterAt(q.length / 2), out)[0]!;
        },
      },
      { ops: 1, run: () => fresh().getPointAt(0.5, v).x },
      opts,
    );
    const entries = p.param.table().s.length;
    const info = (what: string, r: { a: number; b: number }): Row =>
      [`${p.c.name}: ${what}`, ns(r.a), ns(r.b), times(r.b / r.a), 'info', '-'];
    rows.push(
      info('createCurve vs new CatmullRomCurve3', create),
      info('parameterizeByArcLength vs first getLengths()', table),
      info('arcLength vs first getLength()', length),
      info('edit: create + table + 1 sample', rebuild),
      [`${p.c.name}: table entries`, String(entries), String(p.three.arcLengthDivisions + 1), '-', 'info', '-'],
    );
  }
  printTable('5. Construction: building the arc-length table (once per edit of the points)', rows, [
    'three does no work in its constructor (coefficients are rebuilt in every getPoint); its table is 200 chords.',
    'ours: createCurve computes the cubic coefficients; parameterizeByArcLength builds the adaptive Gauss (1e-12) leaves.',
    'ratio = three / inbetween.',
  ]);
}

// ---------------------------------------------------------------------------------------------

/**
 * Sections by name: `npm run bench -- rotation samples` runs only those (the curve check of
 * section 0 always runs first: the curve sections compare nothing without it); no names run all.
 */
const SECTIONS: ReadonlyArray<readonly [string, (cases: readonly Prepared[]) => void]> = [
  ['length', lengthTable], ['steps', stepTable], ['samples', sampleTable], ['batch', batchTable],
  ['construction', constructionTable], ['rotation', rotationBench], ['frames', framesBench],
  ['deform', deformBench], ['ffd', ffdBench], ['keyframes', keyframesBench], ['paths', pathsBench],
  ['shape', shapeBench], ['morph', morphBench],
];

function main(): void {
  const chosen = process.argv.slice(2);
  const unknown = chosen.filter((name) => !SECTIONS.some(([known]) => known === name));
  if (unknown.length > 0) {
    console.error(`unknown bench section(s) ${unknown.join(', ')}; known: ${SECTIONS.map(([name]) => name).join(', ')}`);
    process.exit(2);
  }
  console.log('inbetween bench: engine Catmull-Rom + arc length vs three.js CatmullRomCurve3 (three 0.187)');
  console.log(`node ${process.version}; cases: ${CASES.map((c) => `${c.name} (${c.points.length} points)`).join('; ')}`);
  const cases = CASES.map(prepare);
  if (!checkCurves(cases)) {
    console.error('\nFAIL: the engine curve and three.js CatmullRomCurve3 differ, so no comparison below would be fair.');
    process.exit(1);
  }
  for (const [name, section] of SECTIONS) if (chosen.length === 0 || chosen.includes(name)) section(cases);
  console.log(`\nbench done in ${((performance.now() - started) / 1000).toFixed(1)} s`);
}

main();
