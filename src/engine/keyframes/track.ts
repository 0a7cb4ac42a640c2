import { findSegment } from './segmentCursor';
import { InvalidInputError } from '../errors';
import {
  C0, C1, C2, C3, D, E, endSlope, F, HI, INV_SPAN, LO, RECORD, SOLVE, TA, TB, timeSlope, U1, U2, writeSegment,
} from './bezierSegment';
import { oneStepTime, segmentParameter, TABLE_SIZE, tableTime } from './inverseTable';
import { handleAt, resolveHandles } from './handles';
import { checkKeys, type HandleType, type ResolvedKey, type ScalarKey } from './keys';

/**
 * A track: one articulation variable (the chapter's avar) keyed over time, Blender's F-curve
 * read with its conventions (DESIGN.md, keyframes/).
 */
export interface Track {
  /** The keys with every field filled in and the handles resolved (before an overlong pair is scaled into its segment). */
  readonly keys: ReadonlyArray<ResolvedKey>;
  readonly startTime: number;
  readonly endTime: number;
  /** The value at `time`; the first / last key's value before / after the keys. */
  evaluate(time: number): number;
  /**
   * dvalue/dtime at `time`: on [t_k, t_k+1) that of the segment from key k, at endTime the
   * last segment's (a left limit), 0 outside the keys and on a track of one key. Finite
   * everywhere, a handle of dt 0 included (the limit there, bezierSegment.ts endSlope),
   * except exactly at a key where the curve itself is vertical, +-Infinity there: its handle
   * has dt 0 and dv != 0 (or length 0 while the other handle reaches back to the key in time
   * with a value of its own).
   */
  derivative(time: number): number;
  /** evaluate at every time of `times`, into out[0 .. times.length - 1]; returns out. */
  sampleInto(times: ArrayLike<number>, out: Float64Array): Float64Array;
  /**
   * Segment k's 2D Bezier, from key k to key k + 1, as (time, value) control points
   * t0 v0 t1 v1 t2 v2 t3 v3 into out[0 .. 7]: what evaluate follows there, an overlong pair
   * of handles already scaled into its segment (a graph editor draws it exactly, as SVG's C).
   * A constant segment's four points are all at key k's value (held until key k + 1's time);
   * a linear one has its inner points at thirds. Returns out.
   */
  segmentInto(k: number, out: Float64Array): Float64Array;
}

/**
 * A track through `keys` (sorted by time, times strictly increasing and at least 1e-308
 * apart, at least one key; one key makes a constant). Each segment is constant (the first
 * key's value held until the next key), linear, or the 2D Bezier of the first key's out
 * handle and the second key's in handle, solved for its time (bezierSegment.ts); handles
 * are resolved by their types as handles.ts describes.
 */
export function createTrack(keys: ReadonlyArray<ScalarKey>): Track {
  const checked = checkKeys(keys);
  const { times, values, interpolation, handleType } = checked;
  const { inHandle, outHandle } = resolveHandles(checked);
  const n = times.length;
  // room for inverse tables only where a time solve can come: auto, auto-clamped and vector
  // handles are a third of their interval long in time (handles.ts), so only a Bezier segment
  // beside a free or aligned key can have handles off the thirds
  const tables = interpolation.some((ipo, k) => ipo === 'bezier' && k + 1 < n && (givenHandles(handleType[k]!) || givenHandles(handleType[k + 1]!)));
  const stride = tables ? RECORD + TABLE_SIZE : RECORD;
  const segments = new Float64Array(Math.max(0, n - 1) * stride);
  const build = (k: number): boolean => writeSegment(segments, k * stride, tables, interpolation[k]!, times[k]!, times[k + 1]!,
    values[k]!, values[k + 1]!, outHandle[2 * k]!, outHandle[2 * k + 1]!, inHandle[2 * k + 2]!, inHandle[2 * k + 3]!);
  // A segment is written when first evaluated: playback at the playhead reads one segment of
  // a track, and an editor rebuilding 100 tracks of 100 keys every drag step would otherwise
  // write 10 000. The refusal stays at construction: with every value and handle dv within
  // SAFE_MAGNITUDE no segment number can overflow (writeSegment's control values are sums of
  // a few of them, its times in [0, 1], 1 / span finite by checkKeys), so only tracks beyond
  // it are written whole here, to refuse them as before. The records of the others stay
  // zeros (bezierSegment.ts: INV_SPAN 0, no time inside TA = TB = 0), untouched memory.
  if (!withinSafeMagnitude(values) || !withinSafeMagnitude(inHandle) || !withinSafeMagnitude(outHandle)) {
    for (let k = 0; k + 1 < n; k++) {
      if (!build(k)) {
        throw new InvalidInputError(`keys[${k}]`, 'and the key after it make a segment whose numbers overflow a double (keep values and handles well below 1e300)');
      }
    }
  }
  // the reported keys are made when first read: sampling never needs them, and an editor
  // rebuilding a track of 10 000 keys on every drag should not pay for 10 000 objects
  const report = (): ResolvedKey[] => Array.from({ length: n }, (_, i) => ({
    time: times[i]!, value: values[i]!, interpolation: interpolation[i]!, handleType: handleType[i]!,
    inHandle: handleAt(inHandle, i), outHandle: handleAt(outHandle, i),
  }));
  return new KeyframeTrack(report, times, values, segments, stride, build);
}

/** Whether keys of this handle type take the handles given (which may lie off the thirds). */
function givenHandles(type: HandleType): boolean {
  return type === 'free' || type === 'aligned';
}

/**
 * The record offsets the sample's path reads (valueAt, segmentOf, segmentValue), as this
 * module's own constants: in optimized code V8 reads an imported binding through its module
 * cell at every use (a load, and a check that it is initialized) but folds a module's own
 * constant (same-process A/B of the sample: 0.86-0.93 of the time in random order, with
 * inverseTable.ts's oneStepTime done the same way).
 */
const AT_TA = TA, AT_TB = TB, AT_INV_SPAN = INV_SPAN, AT_SOLVE = SOLVE;
const AT_C0 = C0, AT_C1 = C1, AT_C2 = C2, AT_C3 = C3, AT_LO = LO, AT_HI = HI;

/** V(s) of the segment at offset o (Estrin's form), kept within the hull of its control values, where the Bezier lies and rounding must not carry it out. */
function segmentValue(seg: Float64Array, o: number, s: number): number {
  const v = (seg[o + AT_C0]! + s * seg[o + AT_C1]!) + s * s * (seg[o + AT_C2]! + s * seg[o + AT_C3]!);
  const lo = seg[o + AT_LO]!, hi = seg[o + AT_HI]!;
  return v < lo ? lo : v > hi ? hi : v;
}

/** Values and handle offsets within this keep every segment number finite (see createTrack). */
const SAFE_MAGNITUDE = 1e300;

function withinSafeMagnitude(xs: Float64Array): boolean {
  for (let i = 0; i < xs.length; i++) if (!(Math.abs(xs[i]!) <= SAFE_MAGNITUDE)) return false;
  return true;
}

function refuseTime(time: number, field: string): never {
  throw new InvalidInputError(field, `must be a number, got ${String(time)}`);
}

class KeyframeTrack implements Track {
  readonly startTime: number;
  readonly endTime: number;
  private readonly firstValue: number;
  private readonly lastValue: number;
  private readonly lastSegment: number;
  /**
   * The offset (k stride) of the segment found last: playback samples in order, so the next
   * time is in it or in the one after (segmentOf).
   */
  private last = 0;
  /** Segments per unit of time, (n - 1) / (endTime - startTime), for segmentOf's evenly spaced probe. */
  private readonly segmentsPerTime: number;
  private reported: ReadonlyArray<ResolvedKey> | null = null;

  constructor(
    private readonly report: () => ReadonlyArray<ResolvedKey>,
    private readonly times: Float64Array,
    values: Float64Array,
    /** Segment records (bezierSegment.ts), all zeros until a segment is first read. */
    private readonly segments: Float64Array,
    /** Numbers a segment: a record, and its table in a track that may solve for time. */
    private readonly stride: number,
    private readonly build: (k: number) => boolean,
  ) {
    const n = times.length;
    this.startTime = times[0]!;
    this.endTime = times[n - 1]!;
    this.firstValue = values[0]!;
    this.lastValue = values[n - 1]!;
    this.lastSegment = Math.max(0, n - 2);
    this.segmentsPerTime = n > 1 ? (n - 1) / (this.endTime - this.startTime) : 0;
  }

  get keys(): ReadonlyArray<ResolvedKey> {
    return (this.reported ??= this.report());
  }

  evaluate(time: number): number {
    if (!(time >= -Infinity)) refuseTime(time, 'time');
    return this.valueAt(time);
  }

  sampleInto(times: ArrayLike<number>, out: Float64Array): Float64Array {
    if (!times || typeof times.length !== 'number') throw new InvalidInputError('times', 'must be an array of times');
    if (!(out instanceof Float64Array) || out.length < times.length) {
      throw new InvalidInputError('out', `must be a Float64Array of at least ${times.length} numbers`);
    }
    for (let i = 0; i < times.length; i++) {
      const time = times[i]!;
      if (!(time >= -Infinity)) refuseTime(time, `times[${i}]`);
      out[i] = this.valueAt(time);
    }
    return out;
  }

  segmentInto(k: number, out: Float64Array): Float64Array {
    if (!Number.isInteger(k) || k < 0 || k >= this.times.length - 1) {
      throw new InvalidInputError('k', `must be a segment index from 0 to ${this.times.length - 2}, got ${String(k)}`);
    }
    if (!(out instanceof Float64Array) || out.length < 8) throw new InvalidInputError('out', 'must be a Float64Array of at least 8 numbers');
    this.ensure(k * this.stride);
    const seg = this.segments, o = k * this.stride, ta = this.times[k]!, span = this.times[k + 1]! - ta;
    // the control values from the Bernstein differences the segment keeps (bezierSegment.ts: D, E, F)
    const v0 = seg[o + C0]!, v1 = v0 + seg[o + D]!, v2 = v1 + seg[o + E]!;
    out[0] = ta; out[1] = v0;
    out[2] = ta + seg[o + U1]! * span; out[3] = v1;
    out[4] = ta + seg[o + U2]! * span; out[5] = v2;
    out[6] = this.times[k + 1]!; out[7] = v2 + seg[o + F]!;
    return out;
  }

  derivative(time: number): number {
    if (!(time >= -Infinity)) refuseTime(time, 'time');
    if (!(time >= this.startTime && time <= this.endTime) || this.times.length === 1) return 0;
    const seg = this.segments;
    let o: number, s: number;
    if (time === this.endTime) {
      o = this.lastSegment * this.stride;
      this.ensure(o);
      s = 1;
    } else {
      o = this.segmentOf(time);
      s = this.localParameter(o, time);
    }
    const inverseSpan = seg[o + INV_SPAN]!, u1 = seg[o + U1]!, u2 = seg[o + U2]!;
    const dv = seg[o + C1]! + s * (2 * seg[o + C2]! + 3 * s * seg[o + C3]!);
    const dx = seg[o + SOLVE] === 0 ? 1 : timeSlope(s, u1, u2);
    if (dx > 0) return (dv / dx) * inverseSpan;
    return endSlope(s < 0.5, u1, u2, seg[o + D]!, seg[o + E]!, seg[o + F]!) * inverseSpan;
  }

  private valueAt(time: number): number {
    if (!(time > this.startTime)) return this.firstValue;
    if (!(time < this.endTime)) return this.lastValue;
    const seg = this.segments, o = this.segmentOf(time);
    // tau <= 1 with no clamp: time - t_a <= span (rounding is monotone), and span RN(1 / span) is
    // within 2^-53 of 1, so it rounds to at most 1 (tests/engine/keyframes/properties.test.ts)
    const tau = (time - seg[o + AT_TA]!) * seg[o + AT_INV_SPAN]!;
    const s = seg[o + AT_SOLVE] === 0 ? tau : oneStepTime(seg, o, tau);
    // NaN: a piece of the inverse table its certificate leaves out, or a table not written
    // yet; the solve's loop then runs in a call of its own, which keeps the registers of this,
    // the sample's path, free of anything that call would need kept across it
    if (s !== s) return this.solvedValue(o, tau);
    return segmentValue(seg, o, s);
  }

  /** valueAt's value where oneStepTime declines: the solve from the table (tableTime). */
  private solvedValue(o: number, tau: number): number {
    return segmentValue(this.segments, o, tableTime(this.segments, o, tau));
  }

  /**
   * The offset of the segment with t_k <= time < t_k+1 (time inside the keys): the one found
   * last (its record's TA, TB say), else the one where time would fall were the keys evenly
   * spaced (one probe: keys on a regular grid of frames, as baked or captured motion has, are
   * found in O(1) in any order, with no call; a record not yet written holds no time), else
   * locate's.
   */
  private segmentOf(time: number): number {
    const seg = this.segments;
    let o = this.last;
    if (time >= seg[o + AT_TA]! && time < seg[o + AT_TB]!) return o;
    const k = ((time - this.startTime) * this.segmentsPerTime) | 0;
    o = (k < this.lastSegment ? k : this.lastSegment) * this.stride;
    if (time >= seg[o + AT_TA]! && time < seg[o + AT_TB]!) return (this.last = o);
    return this.locate(time);
  }

  /**
   * segmentOf's segment where its two checks miss, written if it is not yet: the one after
   * the segment found last (playback, across a key), else by bisection. Both read the
   * track's times, a small array kept in cache, not the records.
   */
  private locate(time: number): number {
    const times = this.times, next = this.last / this.stride + 1;
    const k = next <= this.lastSegment && time >= times[next]! && time < times[next + 1]! ? next : findSegment(times, time);
    const o = k * this.stride;
    this.ensure(o);
    return (this.last = o);
  }

  /** s of the segment at offset o at `time` (in the segment): tau = (time - t_k) / span, solved for s where the handles are not at thirds. */
  private localParameter(o: number, time: number): number {
    const seg = this.segments;
    return segmentParameter(seg, o, (time - seg[o + TA]!) * seg[o + INV_SPAN]!);
  }

  /** Writes the segment at offset o if it is not yet (its numbers are finite: see createTrack). */
  private ensure(o: number): void {
    if (this.segments[o + INV_SPAN] === 0) this.build(o / this.stride);
  }
}
