/**
 * The keyframes section of npm run bench: createTrack's Bezier tracks side by side with
 * three.js AnimationMixer playing the same curves (NumberKeyframeTrack with InterpolateBezier,
 * three's own 2D Bezier interpolant, given the same control points) on a scene of Object3Ds,
 * per track and sample. The curves are checked to be the same first (a NO fails the run and
 * skips the timing); times are medians of interleaved rounds after warm-up
 * (harness.compareMany). Goals are reported, never asserted. Section 14 times createShapeKeys.at
 * (information, no goal).
 */
import {
  AnimationClip, AnimationMixer, InterpolateBezier, NumberKeyframeTrack, Object3D, type Interpolant,
} from 'three';
import { createShapeKeys, createTrack, type ScalarKey, type Track } from '../src/engine/index';
import { compareMany, mulberry32, ns, printGrid, sci, times, type Timed, met, warmInTurns } from './harness';

const TRACKS = 64;
const KEYS = 24;              // one a second: the clip lasts 23 s
const FRAMES = 1000;          // one playback pass
const RANDOM_SAMPLES = 1000;
const TIME_GOAL = 2;          // three ns / ours ns per track-sample (ours at most half of three's time)
const SAME_CURVE = 1e-5;      // of the value range: three keeps times, values and tangents in Float32Array
const TIMING = { warmupMs: 150, roundMs: 25, rounds: 11 };
const CONSTRUCTION_KEYS = 9984;  // 416 runs of the 24 seeded keys, end to end

type Random = () => number;
type KeySet = 'auto-clamped' | 'free';

/**
 * Seeded keys, one a second, values a random walk; 'free': handles of 0.1 to 0.5 of their
 * interval in time with random slopes (so every segment needs the time solve, and no pair is
 * overlong, which three would not scale), 'auto-clamped': the default handles.
 */
function keySet(random: Random, kind: KeySet): ScalarKey[] {
  const keys: ScalarKey[] = [];
  let v = 0;
  for (let i = 0; i < KEYS; i++) {
    v += 4 * random() - 2;
    const key: ScalarKey = { time: i, value: v, handleType: kind };
    if (kind === 'free') {
      const slope = 6 * random() - 3;
      const a = 0.1 + 0.4 * random(), b = 0.1 + 0.4 * random();
      key.inHandle = [-a, -a * slope];
      key.outHandle = [b, b * (6 * random() - 3)];
    }
    keys.push(key);
  }
  return keys;
}

/** three's Bezier track of our resolved keys: absolute (time, value) control points per key. */
function threeTrack(name: string, track: Track): NumberKeyframeTrack {
  const k = track.keys;
  const t = new NumberKeyframeTrack(name, k.map((key) => key.time), k.map((key) => key.value), InterpolateBezier);
  t.settings = {
    inTangents: Float32Array.from(k.flatMap((key) => [key.time + key.inHandle[0], key.value + key.inHandle[1]])),
    outTangents: Float32Array.from(k.flatMap((key) => [key.time + key.outHandle[0], key.value + key.outHandle[1]])),
  };
  return t;
}

interface Scene {
  readonly ours: Track[];
  readonly mixer: AnimationMixer;
  readonly objects: Object3D[];
  readonly interpolants: Interpolant[];
  readonly duration: number;
}

/** TRACKS tracks of one key set, and a mixer playing the same curves onto position.x of TRACKS objects. */
function scene(random: Random, kind: KeySet): Scene {
  const ours = Array.from({ length: TRACKS }, () => createTrack(keySet(random, kind)));
  const root = new Object3D();
  const objects = ours.map((_, i) => {
    const o = new Object3D();
    o.name = `o${i}`;
    root.add(o);
    return o;
  });
  const tracks = ours.map((t, i) => threeTrack(`o${i}.position[x]`, t));
  const clip = new AnimationClip('bench', -1, tracks);
  const mixer = new AnimationMixer(root);
  mixer.clipAction(clip).play();
  const interpolants = tracks.map((t) => (t as unknown as { createInterpolant(): Interpolant }).createInterpolant());
  return { ours, mixer, objects, interpolants, duration: clip.duration };
}


// ---------------------------------------------------------------------------------------------
// 11. The same curves

function sameCurves(scenes: ReadonlyMap<KeySet, Scene>): boolean {
  const rows: string[][] = [];
  let allOk = true;
  const all = [...scenes];
  const worst = all.map(() => 0);
  // the key sets in turn, time by time: the engine's evaluate (one function for both) meets a
  // free handle's solve before it is first optimized, as the mixer meets both sets of curves
  for (let f = 0; f < 4 * FRAMES; f++) {
    all.forEach(([, s], j) => {
      const time = (f / (4 * FRAMES)) * s.duration;
      s.mixer.setTime(time);
      for (let i = 0; i < TRACKS; i++) worst[j] = Math.max(worst[j]!, Math.abs(s.objects[i]!.position.x - s.ours[i]!.evaluate(time)));
    });
  }
  for (const [j, [kind, s]] of all.entries()) {
    let range = 0;
    for (const t of s.ours) for (const k of t.keys) range = Math.max(range, Math.abs(k.value));
    const ok = worst[j]! <= SAME_CURVE * range;
    allOk &&= ok;
    rows.push([`${kind}: max |three - ours| / max |value|`, sci(worst[j]! / range), `<= ${sci(SAME_CURVE)}`, met(ok)]);
  }
  printGrid('11. Same curves: AnimationMixer (InterpolateBezier) onto position.x vs createTrack(keys).evaluate (correctness; a NO fails the run)', [
    'keys', 'difference', 'bound', 'met?',
  ], rows, [
    `${TRACKS} tracks of ${KEYS} seeded keys, ${4 * FRAMES} times over the clip; three is given our resolved handles as absolute control points.`,
    "three keeps times, values and tangents in Float32Array and stops its Newton solve at 1e-10: it agrees to float32's 6e-8, not to ours' rounding.",
  ]);
  return allOk;
}

// ---------------------------------------------------------------------------------------------
// 12. ns per track-sample

function sides(s: Scene, sampleTimes: Float64Array): Timed[] {
  const n = sampleTimes.length, ops = n * TRACKS;
  const { ours, mixer, objects, interpolants } = s;
  return [
    {
      ops,
      run: () => {
        for (let f = 0; f < n; f++) mixer.setTime(sampleTimes[f]!);
        return objects[0]!.position.x;
      },
    },
    {
      ops,
      run: () => {
        for (let f = 0; f < n; f++) {
          const time = sampleTimes[f]!;
          for (let i = 0; i < TRACKS; i++) objects[i]!.position.x = ours[i]!.evaluate(time);
        }
        return objects[0]!.position.x;
      },
    },
    {
      ops,
      run: () => {
        let acc = 0;
        for (let f = 0; f < n; f++) {
          const time = sampleTimes[f]!;
          for (let i = 0; i < TRACKS; i++) acc += ours[i]!.evaluate(time);
        }
        return acc;
      },
    },
    {
      ops,
      run: () => {
        let acc = 0;
        for (let f = 0; f < n; f++) {
          const time = sampleTimes[f]!;
          for (let i = 0; i < TRACKS; i++) acc += interpolants[i]!.evaluate(time)[0]!;
        }
        return acc;
      },
    },
  ];
}

/** Every row's sides run in turns for this long a key set, all rows before any is timed (timeTable). */
const ALL_ROWS_WARMUP_MS = 120;

function timeTable(scenes: ReadonlyMap<KeySet, Scene>, random: Random): void {
  const rows: string[][] = [];
  const orderRows: string[][] = [];
  const configs = [...scenes].map(([kind, s]) => {
    const inOrder = Float64Array.from({ length: FRAMES }, (_, f) => (f / FRAMES) * s.duration);
    const shuffled = Float64Array.from({ length: RANDOM_SAMPLES }, () => random() * s.duration);
    return { kind, orders: [['in order', sides(s, inOrder)], ['random order', sides(s, shuffled)]] as const };
  });
  // one evaluate for both key sets and orders, one mixer: every row warmed before any is timed
  // (random order's probe and a free handle's solve met before the first optimization), for ours and three's alike
  warmInTurns(configs.flatMap(({ orders }) => orders.flatMap(([, timed]) => timed)), ALL_ROWS_WARMUP_MS * configs.length);
  for (const { kind, orders } of configs) {
    const results: number[][] = [];
    for (const [label, timed] of orders) {
      const [mixer, ours, bare, interpolant] = compareMany(timed, TIMING) as [number, number, number, number];
      results.push([ours, bare]);
      const ratio = mixer / ours;
      rows.push([`${kind}, ${label}`, ns(mixer), ns(ours), times(ratio), ns(bare), ns(interpolant), times(interpolant / bare),
        `>= ${times(TIME_GOAL)}`, met(ratio >= TIME_GOAL)]);
    }
    orderRows.push([kind, ns(results[0]![1]!), ns(results[1]![1]!), `${(results[1]![1]! / results[0]![1]!).toFixed(2)}`]);
  }
  printGrid('12. ns per track-sample: AnimationMixer.setTime(t) vs each track\'s evaluate(t) written to position.x', [
    'keys, sample order', 'three mixer', 'ours (+ write)', 'mixer/ours', 'ours evaluate', 'three interpolant', 'interp./evaluate', 'goal', 'met?',
  ], rows, [
    `${TRACKS} tracks bound by PropertyBinding to position.x of ${TRACKS} Object3Ds under one root, one clip, one action;`,
    `  in order: ${FRAMES} frames over the clip (playback); random: ${RANDOM_SAMPLES} seeded times. ns = per track and sample,`,
    `  median of ${TIMING.rounds} interleaved rounds of process CPU time after warm-up (harness.ts), the four rows warmed in turns`,
    '  first (and section 11 takes the two key sets in turn), so that no row is timed on code compiled for the rows before it.',
    'three mixer: mixer.setTime(t) per sample (interpolate, accumulate by weight, apply through the bindings);',
    '  ours (+ write): objects[i].position.x = tracks[i].evaluate(t), the same end effect; ours evaluate: the sum of the values;',
    "  three interpolant: the track's BezierInterpolant.evaluate(t) alone (no mixer), three's cost of the curve itself.",
    `goal: ours (+ write) at most half of the mixer's time, mixer/ours >= ${TIME_GOAL} (the issue measured the mixer at 152 ns).`,
    "auto-clamped handles sit at a third of their interval (X(s) = s, no time solve); free ones need our time solve (one Halley step from the inverse table's certified piece), as three's Newton solve always runs.",
  ]);
  printGrid('12b. ours, in order vs random order (evaluate alone, ns per track-sample; the segment cache vs bisection over 23 segments)', [
    'keys', 'in order', 'random', 'random / in order',
  ], orderRows);
}

// ---------------------------------------------------------------------------------------------
// 13. Construction

function constructionTable(random: Random): void {
  const rows: string[][] = [];
  for (const kind of ['auto-clamped', 'free'] as const) {
    const keys: ScalarKey[] = [];
    for (let i = 0; i < CONSTRUCTION_KEYS / KEYS; i++) {
      for (const k of keySet(random, kind)) keys.push({ ...k, time: k.time + i * KEYS });
    }
    const sampleEach = (track: Track) => {
      let acc = 0;
      for (const key of keys) acc += track.evaluate(key.time + 0.5);
      return acc;
    };
    const [built, sampled] = compareMany([
      { ops: keys.length, run: () => createTrack(keys).endTime },
      { ops: keys.length, run: () => sampleEach(createTrack(keys)) },
    ], { warmupMs: 100, roundMs: 40, rounds: 7 });
    rows.push([kind, String(keys.length), ns(built!), ns(built! * keys.length), ns(sampled!), ns(sampled! * keys.length)]);
  }
  printGrid(`13. Construction (information): createTrack of ${CONSTRUCTION_KEYS} keys, once per edit`, [
    'keys', 'count', 'per key', 'whole track', 'and each segment read once, per key', 'whole track',
  ], rows, [
    'createTrack checks the keys and resolves the handles; a segment is written when first read: its record, and where its',
    '  handles are not at a third, the first time it solves for time, its inverse table (25 solves, 24 quintic pieces, each',
    "  piece's certificate: inverseTable.ts). three's tracks precompute nothing.",
  ]);
}

// ---------------------------------------------------------------------------------------------
// 14. Shape keys

/** A closed outline of `count` points: an egg (e = 0) flattening into a splat (e = 1), wobbled by `random`. */
function outline(random: Random, count: number, e: number): number[][] {
  return Array.from({ length: count }, (_, i) => {
    const a = (2 * Math.PI * i) / count, r = 1 + 0.05 * random();
    return [r * Math.cos(a) * (1 + 1.5 * e), r * Math.sin(a) * (1.3 - e) * (Math.sin(a) > 0 ? 1 : 0.8)];
  });
}

function shapeKeysTable(random: Random): void {
  const rows: string[][] = [];
  for (const samples of [64, 256, 1024]) {
    for (const temporal of ['linear', 'catmull-rom'] as const) {
      // four closed keys of different point counts, the egg to the splat, drawn from different starts
      const keys = [0, 1, 2, 3].map((k) => ({ time: 0.4 * k, closed: true, points: outline(random, 40 + 17 * k, k / 3) }));
      const shapes = createShapeKeys(keys, { samples, temporal });
      const out = new Float64Array(3 * samples);
      const frameTimes = Float64Array.from({ length: FRAMES }, (_, f) => (f / FRAMES) * 1.2);
      const [at] = compareMany([{ ops: FRAMES, run: () => {
        let acc = 0;
        for (let f = 0; f < FRAMES; f++) acc += shapes.at(frameTimes[f]!, out)[0]!;
        return acc;
      } }], { warmupMs: 100, roundMs: 25, rounds: 7 });
      const [build] = compareMany([{ ops: 1, run: () => createShapeKeys(keys, { samples, temporal }).samples }], { warmupMs: 50, roundMs: 25, rounds: 5 });
      rows.push([String(samples), temporal, ns(at!), ns(at! / samples), ns(build!)]);
    }
  }
  printGrid('14. Shape keys (information): createShapeKeys(4 closed keys).at(t, out), in playback order', [
    'samples', 'temporal', 'per at()', 'per point', 'construction',
  ], rows, [
    `${FRAMES} frames over the keys; at() writes 3 numbers a point into a given out (2 key curves read for linear, 2 curves and 2 tangent sets for catmull-rom).`,
    "construction resamples every key by arc length and aligns each closed key's start and direction to the key before (O(samples^2) a key).",
  ]);
}

// ---------------------------------------------------------------------------------------------

export function keyframesBench(): void {
  const started = performance.now();
  console.log('\n--- keyframes: createTrack vs three.js AnimationMixer (InterpolateBezier) ---');
  const random = mulberry32(31);
  const scenes = new Map<KeySet, Scene>([['auto-clamped', scene(random, 'auto-clamped')], ['free', scene(random, 'free')]]);
  if (!sameCurves(scenes)) {
    console.error('\nFAIL: the keyframe tracks and three.js play different curves, so no timing below would be fair.');
    process.exitCode = 1;
    return;
  }
  timeTable(scenes, mulberry32(32));
  constructionTable(mulberry32(33));
  shapeKeysTable(mulberry32(34));
  console.log(`\nkeyframes section done in ${((performance.now() - started) / 1000).toFixed(1)} s`);
}
