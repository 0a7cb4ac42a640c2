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
