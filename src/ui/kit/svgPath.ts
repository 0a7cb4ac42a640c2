/**
 * SVG path data through `count` points, point i at (x(i), y(i)) in px, to one decimal
 * (a tenth of a pixel is below what a screen shows, and keeps the text short).
 */
export function svgPolyline(count: number, x: (i: number) => number, y: (i: number) => number): string {
  let d = '';
  for (let i = 0; i < count; i++) d += `${i === 0 ? 'M' : 'L'}${x(i).toFixed(1)},${y(i).toFixed(1)}`;
  return d;
}

/** SVG path data through flat xyz points (stride 3), each mapped to px by `toPx(points, offset)`. */
export function svgPolylineOf(points: ArrayLike<number>, toPx: (points: ArrayLike<number>, offset: number) => [number, number]): string {
  let d = '';
  for (let i = 0; i + 2 < points.length; i += 3) {
    const [x, y] = toPx(points, i);
    d += `${i === 0 ? 'M' : 'L'}${x.toFixed(1)},${y.toFixed(1)}`;
  }
  return d;
}

/** Points a run of the cached polyline's text holds. */
const RUN_POINTS = 32;

/**
 * svgPolylineOf for a line drawn again and again as it is edited (the path in its views while
 * a key is dragged): the text of each run of RUN_POINTS points is kept, and made again only
 * where a point of the run changed, or the mapping to px did (`mapping`: a new view). The
 * same text as svgPolylineOf gives, in a fraction of its time when an edit moves a part of
 * the line (a Catmull-Rom key moves four segments of it; issue 16, defect 10). `points` must
 * not change after it is handed in: it is kept, to compare the next points with.
 */
export class SvgPolylineCache {
  private points: ArrayLike<number> | null = null;
  private mapping: unknown = null;
  private readonly runs: string[] = [];
  private text = '';

  of(points: ArrayLike<number>, mapping: unknown, toPx: (points: ArrayLike<number>, offset: number) => [number, number]): string {
    // the same points in the same view: the text made last
    if (points === this.points && mapping === this.mapping) return this.text;
    const count = Math.floor(points.length / 3);
    const last = this.points;
    const comparable = last !== null && mapping === this.mapping && last.length === points.length;
    let run = 0;
    for (let start = 0; start < count; start += RUN_POINTS, run++) {
      const end = Math.min(count, start + RUN_POINTS);
      if (comparable && this.runs[run] !== undefined && sameValues(last, points, start * 3, end * 3)) continue;
      let d = '';
      for (let i = start; i < end; i++) {
        const [x, y] = toPx(points, i * 3);
        d += `${i === 0 ? 'M' : 'L'}${x.toFixed(1)},${y.toFixed(1)}`;
      }
      this.runs[run] = d;
    }
    this.runs.length = run;
    this.points = points;
    this.mapping = mapping;
    this.text = this.runs.join('');
    return this.text;
  }
}

function sameValues(a: ArrayLike<number>, b: ArrayLike<number>, from: number, to: number): boolean {
  for (let i = from; i < to; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}
