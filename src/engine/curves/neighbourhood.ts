/**
 * The four points around segment i of a curve through `p` (flat, stride 3):
 * P_{i-1}, P_i, P_{i+1}, P_{i+2}, written to `out` (12 numbers). Open curves reflect
 * a phantom point past each end (P_{-1} = 2 P_0 - P_1, P_N = 2 P_{N-1} - P_{N-2}, as
 * three.js does); closed curves wrap around.
 */
export function segmentNeighbourhood(p: Float64Array, closed: boolean, i: number, out: Float64Array): Float64Array {
  const count = p.length / 3;
  for (let k = 0; k < 4; k++) {
    const index = i - 1 + k;
    for (let d = 0; d < 3; d++) {
      let value: number;
      if (closed) {
        value = p[(((index % count) + count) % count) * 3 + d]!;
      } else if (index < 0) {
        value = 2 * p[d]! - p[3 + d]!;
      } else if (index >= count) {
        value = 2 * p[(count - 1) * 3 + d]! - p[(count - 2) * 3 + d]!;
      } else {
        value = p[index * 3 + d]!;
      }
      out[k * 3 + d] = value;
    }
  }
  return out;
}

/** How many segments a curve through `count` points has, open or closed. */
export function segmentsThrough(count: number, closed: boolean): number {
  return closed ? count : count - 1;
}
