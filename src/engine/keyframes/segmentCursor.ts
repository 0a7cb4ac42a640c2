/**
 * Finds the segment k with t_k <= time < t_k+1 of increasing key times (for t_0 <= time <
 * t_n-1): the segment found last or the one after it in O(1), as playback asks in order,
 * else by bisection (findSegment). Used by the shape keys; the tracks check their own
 * segment records (track.ts) and bisect with findSegment.
 */
export class SegmentCursor {
  /** The segment found last. */
  private last = 0;

  constructor(private readonly times: ArrayLike<number>) {}

  locate(time: number): number {
    const t = this.times, k = this.last;
    if (time >= t[k]!) {
      if (time < t[k + 1]!) return k;
      if (k + 2 < t.length && time < t[k + 2]!) return (this.last = k + 1);
    }
    return (this.last = findSegment(t, time));
  }
}

/** The k with times[k] <= time < times[k + 1] by bisection (k = 0 before, the last segment at or after the end). */
export function findSegment(times: ArrayLike<number>, time: number): number {
  let lo = 0, hi = Math.max(0, times.length - 2);
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid]! <= time) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}
