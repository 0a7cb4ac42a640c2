/**
 * Finds the segment k with t_k <= time < t_k+1 of increasing key times (for t_0 <= time <
 * t_n-1): the segment found last or the one after it in O(1), as playback asks in order,
 * else by bisection. Shared by the tracks and the shape keys.
 */
export class SegmentCursor {
  /** The segment found last. */
  private last = 0;
  private readonly lastSegment: number;

  constructor(private readonly times: ArrayLike<number>) {
    this.lastSegment = Math.max(0, times.length - 2);
  }

  locate(time: number): number {
    const t = this.times, k = this.last;
    if (time >= t[k]!) {
      if (time < t[k + 1]!) return k;
      if (k + 2 < t.length && time < t[k + 2]!) return (this.last = k + 1);
    }
    let lo = 0, hi = this.lastSegment;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (t[mid]! <= time) lo = mid;
      else hi = mid - 1;
    }
    return (this.last = lo);
  }
}
