import { InvalidInputError } from '../errors';
import type { Track } from './track';
import type { Vec3Track } from './vec3Track';

/** A glTF 2.0 animation sampler's data: what its input and output accessors hold. */
export interface GltfSampler {
  readonly interpolation: 'STEP' | 'LINEAR' | 'CUBICSPLINE';
  /** Key times in seconds, strictly increasing. */
  readonly input: Float32Array;
  /**
   * STEP and LINEAR: one value a key (3 for a vec3 track); CUBICSPLINE: per key the
   * in-tangent, the value and the out-tangent, each of that size (glTF's layout).
   */
  readonly output: Float32Array;
  /** True when the track was sampled at the frame rate (and the key times) instead of converted key for key. */
  readonly baked: boolean;
}

/** A baked sampler holds at most this many keys (a 2-hour track at 1000 fps). */
const MAX_BAKED_KEYS = 10_000_000;
/** The track's own snap (bezierSegment.ts THIRD_SNAP): handles this close to a third run with time linear in s. */
const THIRD_SNAP = 1e-15;

function componentsOf(track: Track | Vec3Track): readonly Track[] {
  return 'components' in track ? track.components : [track];
}

/**
 * The glTF 2.0 animation sampler of a track (a scalar track: one number a key, for a
 * morph-target weight; a vec3 track: 3, for a translation or a scale), as exact as glTF
 * can hold it (times and values become float32, the format's type):
 *
 * - STEP where every segment is 'constant' (glTF's STEP holds a key's value until the next
 *   key, as a constant segment does), and for a track of one key;
 * - LINEAR where every segment is 'linear';
 * - CUBICSPLINE where every segment is a cubic Hermite in time: a Bezier segment whose
 *   handles lie at a third of the interval in time (within the track's own 1e-15 of the
 *   span: then X(s) = s, bezierSegment.ts), a linear one, or a constant one between equal
 *   values. glTF's cubic spline (glTF 2.0 specification, Appendix C, "Cubic Spline
 *   Interpolation") on [t_k, t_k+1], t_d = t_k+1 - t_k, s = (t - t_k) / t_d, is
 *     v(t) = (2s^3 - 3s^2 + 1) v_k + t_d (s^3 - 2s^2 + s) b_k + (-2s^3 + 3s^2) v_k+1 + t_d (s^3 - s^2) a_k+1,
 *   with tangents in value per second (the interval factor t_d is glTF's). The Bezier
 *   V(s) with control values v_k, v_k + dv_out, v_k+1 + dv_in, v_k+1 has V'(0) = 3 dv_out and
 *   V'(1) = -3 dv_in per unit s, so b_k = 3 dv_out / t_d and a_k+1 = -3 dv_in / t_d (that
 *   is the handle's own slope dv / dt); a linear segment has b_k = a_k+1 = (v_k+1 - v_k) / t_d,
 *   a flat constant one 0. A key's in-tangent before the first key and out-tangent after
 *   the last are unused and 0.
 * - otherwise LINEAR, baked: the track evaluated at every frame start + i / fps from its
 *   first key to its last and at every key time (so each key is kept exactly and a corner
 *   stays a corner); between samples h = 1 / fps apart the error is at most h^2 / 8 times
 *   the largest |v''| there (linear interpolation's bound), and a constant segment's jump
 *   becomes a ramp over the frame before it.
 *
 * A vec3 track's three coordinates share their keys; it gets the mode all three allow
 * (any one baked bakes all). Refused: fps not a finite number > 0 ('fps'), or one that
 * would bake more than 1e7 keys.
 */
export function trackToGltfSampler(track: Track | Vec3Track, fps: number): GltfSampler {
  if (typeof fps !== 'number' || !(fps > 0) || fps === Infinity) {
    throw new InvalidInputError('fps', `must be a finite number of frames a second > 0, got ${String(fps)}`);
  }
  const tracks = componentsOf(track);
  const size = tracks.length;
  const keys = tracks[0]!.keys, n = keys.length;
  const input = Float32Array.from(keys, (k) => k.time);
  const allOf = (interpolation: string) => tracks.every((t) => t.keys.every((k, i) => i === n - 1 || k.interpolation === interpolation));
  if (n === 1 || allOf('constant') || allOf('linear')) {
    const output = new Float32Array(n * size);
    tracks.forEach((t, d) => t.keys.forEach((k, i) => (output[i * size + d] = k.value)));
    return { interpolation: n === 1 || allOf('constant') ? 'STEP' : 'LINEAR', input, output, baked: false };
  }
  const tangents = tracks.map(hermiteTangents);
  if (tangents.every((t) => t !== null)) {
    const output = new Float32Array(3 * n * size);
    tracks.forEach((t, d) => {
      const m = tangents[d]!;
      t.keys.forEach((k, i) => {
        output[(3 * i) * size + d] = m[2 * i]!;
        output[(3 * i + 1) * size + d] = k.value;
        output[(3 * i + 2) * size + d] = m[2 * i + 1]!;
      });
    });
    return { interpolation: 'CUBICSPLINE', input, output, baked: false };
  }
  return bake(tracks, fps);
}

/**
 * Per key the in and out tangent (value per second) of a track all of whose segments are
 * cubic Hermite in time, [in_0, out_0, in_1, out_1, ..]; null if one is not (see trackToGltfSampler).
 */
function hermiteTangents(track: Track): Float64Array | null {
  const keys = track.keys, n = keys.length;
  const m = new Float64Array(2 * n);
  for (let i = 0; i + 1 < n; i++) {
    const a = keys[i]!, b = keys[i + 1]!, span = b.time - a.time;
    let out: number, inTangent: number;
    if (a.interpolation === 'constant') {
      if (a.value !== b.value) return null; // a jump at b: no Hermite holds it
      out = inTangent = 0;
    } else if (a.interpolation === 'linear') {
      out = inTangent = (b.value - a.value) / span;
    } else {
      const third = span / 3;
      if (Math.abs(a.outHandle[0] - third) > THIRD_SNAP * span || Math.abs(-b.inHandle[0] - third) > THIRD_SNAP * span) return null;
      out = (3 * a.outHandle[1]) / span;
      inTangent = (-3 * b.inHandle[1]) / span;
    }
    // + 0: a flat handle's -3 * 0 is -0, and glTF readers need not see the sign
    m[2 * i + 1] = out + 0;
    m[2 * i + 2] = inTangent + 0;
  }
  return m;
}

/** LINEAR at every frame and key time (trackToGltfSampler, otherwise). */
function bake(tracks: readonly Track[], fps: number): GltfSampler {
  const first = tracks[0]!, start = first.startTime, end = first.endTime;
  const times = frameTimes(start, end, fps, 'fps');
  const all = [...times, ...first.keys.map((k) => k.time)].sort((x, y) => x - y);
  // one time a float32: two times that round to one float32 would make glTF's input not increasing
  const kept: number[] = [];
  for (const t of all) if (kept.length === 0 || Math.fround(t) > Math.fround(kept[kept.length - 1]!)) kept.push(t);
  const size = tracks.length;
  const output = new Float32Array(kept.length * size);
  tracks.forEach((t, d) => kept.forEach((time, i) => (output[i * size + d] = t.evaluate(time))));
  return { interpolation: 'LINEAR', input: Float32Array.from(kept), output, baked: true };
}

/** start + i / fps for i = 0, 1, .. while within end (1e-9 of a frame's slack), the last being end itself when within that slack. */
function frameTimes(start: number, end: number, fps: number, field: string): number[] {
  const frames = Math.floor((end - start) * fps + 1e-9);
  if (!(frames + 1 <= MAX_BAKED_KEYS)) {
    throw new InvalidInputError(field, `would sample ${frames + 1} frames (at most ${MAX_BAKED_KEYS}): give fewer frames a second`);
  }
  return Array.from({ length: frames + 1 }, (_, i) => Math.min(end, start + i / fps));
}

/** A column of tracksToCsv: a scalar track gives one column `name`, a vec3 track three, `name.x`, `name.y`, `name.z`. */
export interface CsvColumn {
  name: string;
  track: Track | Vec3Track;
}

/**
 * The tracks sampled at every frame, as CSV (RFC 4180's quoting; lines end in \n): a
 * header `time,<names>`, then a row a frame, time = start + i / fps from the earliest first
 * key to the latest last key (or options.start / options.end), values as JavaScript prints
 * doubles (shortest round trip). Each track holds its first / last value outside its keys.
 * Refused: no columns ('columns'), a column without a name or track ('columns[i]'), fps as
 * in trackToGltfSampler, start after end ('end').
 */
export function tracksToCsv(columns: ReadonlyArray<CsvColumn>, fps: number, options: { start?: number; end?: number } = {}): string {
  if (!Array.isArray(columns) || columns.length === 0) throw new InvalidInputError('columns', 'needs at least one { name, track }');
  columns.forEach((c, i) => {
    if (!c || typeof c.name !== 'string' || !c.track || typeof c.track.startTime !== 'number') {
      throw new InvalidInputError(`columns[${i}]`, 'must be { name: string, track: Track | Vec3Track }');
    }
  });
  if (typeof fps !== 'number' || !(fps > 0) || fps === Infinity) {
    throw new InvalidInputError('fps', `must be a finite number of frames a second > 0, got ${String(fps)}`);
  }
  const start = options.start ?? Math.min(...columns.map((c) => c.track.startTime));
  const end = options.end ?? Math.max(...columns.map((c) => c.track.endTime));
  if (!Number.isFinite(start)) throw new InvalidInputError('start', `must be a finite number, got ${String(start)}`);
  if (!Number.isFinite(end) || end < start) throw new InvalidInputError('end', `must be a finite number not before start (${start}), got ${String(end)}`);
  const header = ['time'];
  const series: Track[] = [];
  for (const { name, track } of columns) {
    const parts = componentsOf(track);
    parts.forEach((t, d) => {
      header.push(quote(parts.length === 1 ? name : `${name}.${'xyz'[d]}`));
      series.push(t);
    });
  }
  const lines = [header.join(',')];
  for (const time of frameTimes(start, end, fps, 'fps')) lines.push([time, ...series.map((t) => t.evaluate(time))].map(String).join(','));
  return lines.join('\n') + '\n';
}

function quote(field: string): string {
  return /[",\n\r]/.test(field) ? `"${field.replace(/"/g, '""')}"` : field;
}
