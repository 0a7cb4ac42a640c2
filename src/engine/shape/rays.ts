/**
 * Ray casting against a triangle mesh for the chapter's ray-based correspondences (radial
 * mapping, axial slices): every crossing of a ray with the surface, with hits at the same
 * distance merged (a ray through an edge or a vertex hits every triangle there, but crosses
 * the surface once). Brute force over the triangles, which are prepared once into one flat
 * array; no allocation per ray.
 */

/** Per triangle 9 numbers: vertex a, then the edges b - a and c - a (Moller-Trumbore's e1, e2). */
export function prepareTriangles(positions: Float64Array, indices: Uint32Array): Float64Array {
  const count = indices.length / 3;
  const out = new Float64Array(count * 9);
  for (let t = 0; t < count; t++) {
    const a = indices[3 * t]! * 3, b = indices[3 * t + 1]! * 3, c = indices[3 * t + 2]! * 3;
    const o = 9 * t;
    out[o] = positions[a]!; out[o + 1] = positions[a + 1]!; out[o + 2] = positions[a + 2]!;
    out[o + 3] = positions[b]! - positions[a]!; out[o + 4] = positions[b + 1]! - positions[a + 1]!; out[o + 5] = positions[b + 2]! - positions[a + 2]!;
    out[o + 6] = positions[c]! - positions[a]!; out[o + 7] = positions[c + 1]! - positions[a + 1]!; out[o + 8] = positions[c + 2]! - positions[a + 2]!;
  }
  return out;
}

/** The length of the bounding box's diagonal (at least 1e-300): the scale tolerances are taken against. */
export function meshScale(positions: Float64Array): number {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (let i = 0; i < positions.length; i += 3) {
    const x = positions[i]!, y = positions[i + 1]!, z = positions[i + 2]!;
    if (x < x0) x0 = x; if (x > x1) x1 = x;
    if (y < y0) y0 = y; if (y > y1) y1 = y;
    if (z < z0) z0 = z; if (z > z1) z1 = z;
  }
  return positions.length === 0 ? 1e-300 : Math.max(Math.hypot(x1 - x0, y1 - y0, z1 - z0), 1e-300);
}

/** Barycentric slack: a hit this close outside a triangle's edge counts (a ray through an edge hits both sides). */
const BARYCENTRIC_SLACK = 1e-9;

/**
 * Where the ray o + t d crosses the prepared triangle at offset `o9`: its t, or -Infinity when
 * it misses. Moller and Trumbore 1997: p = d x e2, det = e1 . p, s = o - a, q = s x e1,
 * u = (s . p) / det, v = (d . q) / det, t = (e2 . q) / det; inside when u, v >= 0 and
 * u + v <= 1 (with a slack of 1e-9: a ray through an edge hits both sides, and they merge);
 * a ray along the triangle's plane (|det| below 1e-14 |d| |e1| |e2|) misses it (the edges it
 * touches are hit by the neighbours).
 */
export function intersectTriangle(triangles: Float64Array, o9: number, ox: number, oy: number, oz: number,
  dx: number, dy: number, dz: number): number {
  const e1x = triangles[o9 + 3]!, e1y = triangles[o9 + 4]!, e1z = triangles[o9 + 5]!;
  const e2x = triangles[o9 + 6]!, e2y = triangles[o9 + 7]!, e2z = triangles[o9 + 8]!;
  const px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
  const det = e1x * px + e1y * py + e1z * pz;
  const scale = Math.sqrt((dx * dx + dy * dy + dz * dz) * (e1x * e1x + e1y * e1y + e1z * e1z) * (e2x * e2x + e2y * e2y + e2z * e2z));
  if (Math.abs(det) <= 1e-14 * scale) return -Infinity;
  const inv = 1 / det;
  const sx = ox - triangles[o9]!, sy = oy - triangles[o9 + 1]!, sz = oz - triangles[o9 + 2]!;
  const u = (sx * px + sy * py + sz * pz) * inv;
  if (u < -BARYCENTRIC_SLACK || u > 1 + BARYCENTRIC_SLACK) return -Infinity;
  const qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
  const v = (dx * qx + dy * qy + dz * qz) * inv;
  if (v < -BARYCENTRIC_SLACK || u + v > 1 + BARYCENTRIC_SLACK) return -Infinity;
  return (e2x * qx + e2y * qy + e2z * qz) * inv;
}

/**
 * Inserts t into the ascending list of distinct hits hits[0 .. counts[0]) unless one there is
 * within `merge` of it (the same point found on several triangles, or in several grid cells);
 * a distinct hit past the list's capacity is only counted, in counts[1].
 */
export function insertHit(hits: Float64Array, t: number, merge: number, counts: Int32Array): void {
  const raw = counts[0]!;
  let i = raw;
  while (i > 0 && hits[i - 1]! > t) i--;
  if ((i > 0 && t - hits[i - 1]! <= merge) || (i < raw && hits[i]! - t <= merge)) return;
  if (raw === hits.length) { counts[1]++; return; }
  for (let k = raw; k > i; k--) hits[k] = hits[k - 1]!;
  hits[i] = t;
  counts[0] = raw + 1;
}

/** Scratch for the hit counts (stored, past the capacity) of one ray: rays are cast one at a time. */
export const HIT_COUNTS = new Int32Array(2);

/**
 * The distinct distances t > minT at which the ray o + t d (d need not be unit; t is in
 * units of |d|) crosses the prepared triangles, ascending, hits closer than `merge` taken as
 * one, in `hits` (as many as fit); returns how many distinct crossings there are (counted
 * even past what fits). Brute force: every triangle.
 */
export function castRay(triangles: Float64Array, ox: number, oy: number, oz: number, dx: number, dy: number, dz: number,
  minT: number, merge: number, hits: Float64Array): number {
  HIT_COUNTS[0] = 0; HIT_COUNTS[1] = 0;
  for (let o = 0; o < triangles.length; o += 9) {
    const t = intersectTriangle(triangles, o, ox, oy, oz, dx, dy, dz);
    if (t > minT) insertHit(hits, t, merge, HIT_COUNTS);
  }
  return HIT_COUNTS[0]! + HIT_COUNTS[1]!;
}

/** "(x, y, z)" to 6 significant digits, for messages. */
export function formatPoint(x: number, y: number, z: number): string {
  const f = (v: number) => String(Number(v.toPrecision(6)));
  return `(${f(x)}, ${f(y)}, ${f(z)})`;
}
