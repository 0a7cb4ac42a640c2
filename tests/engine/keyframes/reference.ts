/**
 * Random keys for the keyframe tests, and an independent reference for a track's value: the
 * 2D cubic Bezier of the reported handles (with Blender's correct_bezpart applied here, not
 * by the engine), solved for its time by plain bisection on x(s) and evaluated by de
 * Casteljau. It shares no code with src/engine/keyframes.
 */
import fc from 'fast-check';
import type { HandleType, KeyInterpolation, ResolvedKey, ScalarKey, Track } from '../../../src/engine/index';

/** de Casteljau on one coordinate of a cubic Bezier. */
export function bezier(p0: number, p1: number, p2: number, p3: number, s: number): number {
  const a = p0 + (p1 - p0) * s, b = p1 + (p2 - p1) * s, c = p2 + (p3 - p2) * s;
  const d = a + (b - a) * s, e = b + (c - b) * s;
  return d + (e - d) * s;
}

/** The 2D control points of the Bezier segment from key a to key b, overlong handles scaled as correct_bezpart. */
export function controlPoints(a: ResolvedKey, b: ResolvedKey): { x: number[]; y: number[] } {
  let [odt, odv] = a.outHandle, [idt, idv] = b.inHandle;
  const span = b.time - a.time, sum = Math.abs(odt) + Math.abs(idt);
  if (sum > span) {
    const f = span / sum;
    odt *= f; odv *= f; idt *= f; idv *= f;
  }
  return { x: [a.time, a.time + odt, b.time + idt, b.time], y: [a.value, a.value + odv, b.value + idv, b.value] };
}

/** s with x(s) = time on a segment whose x is monotone, by bisection down to adjacent doubles. */
export function bisectTime(x: readonly number[], time: number): number {
  let lo = 0, hi = 1;
  for (let i = 0; i < 2000; i++) {
    const mid = 0.5 * (lo + hi);
    if (mid === lo || mid === hi) break;
    if (bezier(x[0]!, x[1]!, x[2]!, x[3]!, mid) < time) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/** The track's value at `time`, recomputed from its reported keys alone. */
export function referenceValue(keys: ReadonlyArray<ResolvedKey>, time: number): number {
  const first = keys[0]!, last = keys[keys.length - 1]!;
  if (time <= first.time) return first.value;
  if (time >= last.time) return last.value;
  let k = 0;
  while (keys[k + 1]!.time <= time) k++;
  const a = keys[k]!, b = keys[k + 1]!;
  if (a.interpolation === 'constant') return a.value;
  if (a.interpolation === 'linear') return a.value + ((b.value - a.value) * (time - a.time)) / (b.time - a.time);
  const { x, y } = controlPoints(a, b);
  return bezier(y[0]!, y[1]!, y[2]!, y[3]!, bisectTime(x, time));
}

/** Times spread over every segment (count per segment, ends included) plus a little before and after. */
export function sampleTimes(track: Track, perSegment = 40): number[] {
  const out = [track.startTime - 1];
  const keys = track.keys;
  for (let k = 0; k + 1 < keys.length; k++) {
    const a = keys[k]!.time, b = keys[k + 1]!.time;
    for (let j = 0; j < perSegment; j++) out.push(a + ((b - a) * j) / perSegment);
  }
  out.push(track.endTime, track.endTime + 1);
  return out;
}

export interface KeyOptions {
  minLength?: number;
  maxLength?: number;
  handleTypes?: readonly HandleType[];
  interpolations?: readonly KeyInterpolation[];
  /**
   * Handle dt as a fraction of the neighbouring gap: [min, max]. Negative fractions make
   * handles that point the wrong way in time; above 1, overlong ones.
   */
  handleDt?: readonly [number, number];
  /** Leave handles out half the time (free and aligned keys then get auto-clamped ones). */
  missingHandles?: boolean;
}

/**
 * Random keys: gaps of 0.05 to 3 from time -1, values in [-5, 5] with plenty of exact
 * repeats (|v| < 1 becomes 0: flat stretches and extremes that are not strict), random
 * types and handles.
 */
export function keyList(options: KeyOptions = {}): fc.Arbitrary<ScalarKey[]> {
  const {
    minLength = 1, maxLength = 8, handleTypes = ['free', 'aligned', 'vector', 'auto', 'auto-clamped'],
    interpolations = ['constant', 'linear', 'bezier'], handleDt = [-0.3, 2.5], missingHandles = false,
  } = options;
  const fraction = fc.double({ min: handleDt[0], max: handleDt[1], noNaN: true });
  const dv = fc.double({ min: -5, max: 5, noNaN: true });
  const handle = fc.tuple(fraction, dv);
  const key = fc.record({
    gap: fc.double({ min: 0.05, max: 3, noNaN: true }),
    value: fc.double({ min: -5, max: 5, noNaN: true }),
    handleType: fc.constantFrom(...handleTypes),
    interpolation: fc.constantFrom(...interpolations),
    inHandle: handle, outHandle: handle,
    leaveOut: fc.constantFrom(...(missingHandles ? ['none', 'in', 'out', 'both'] : ['none'])),
  });
  return fc.array(key, { minLength, maxLength }).map((raw) => {
    const times: number[] = [];
    let t = -1;
    for (const r of raw) times.push((t += r.gap));
    return raw.map((r, i) => {
      const before = i > 0 ? times[i]! - times[i - 1]! : raw[0]!.gap;
      const after = i + 1 < raw.length ? times[i + 1]! - times[i]! : before;
      const k: ScalarKey = {
        time: times[i]!, value: Math.abs(r.value) < 1 ? 0 : r.value,
        handleType: r.handleType, interpolation: r.interpolation,
      };
      if (r.leaveOut !== 'in' && r.leaveOut !== 'both') k.inHandle = [-r.inHandle[0] * before, r.inHandle[1]];
      if (r.leaveOut !== 'out' && r.leaveOut !== 'both') k.outHandle = [r.outHandle[0] * after, r.outHandle[1]];
      return k;
    });
  });
}

/** Largest |value| of the keys and their handle ends, at least 1: the size value errors are measured against. */
export function valueScale(keys: ReadonlyArray<ResolvedKey>): number {
  let m = 1;
  for (const k of keys) m = Math.max(m, Math.abs(k.value), Math.abs(k.value + k.inHandle[1]), Math.abs(k.value + k.outHandle[1]));
  return m;
}
