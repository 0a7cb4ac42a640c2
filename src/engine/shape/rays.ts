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
 * The distinct distances t > minT at which the ray o + t d (d need not be unit; t is in
 * units of |d|) crosses the prepared triangles, ascending, hits closer than `merge` taken as
 * one, in `hits` (as many as fit); returns how many distinct crossings there are (counted
 * even past what fits). Moller and Trumbore 1997: t = (e2 . q) / (e1 . p) with p = d x e2,
 * s = o - a, q = s x e1, u = (s . p) / det, v = (d . q) / det; a ray parallel to a triangle's
 * plane (|det| tiny) misses it.
 */
export function castRay(triangles: Float64Array, ox: number, oy: number, oz: number, dx: number, dy: number, dz: number,
  minT: number, merge: number, hits: Float64Array): number {
  let raw = 0, overflow = 0;   // distinct hits stored, and distinct ones past the capacity
  const capacity = hits.length;
  const dd = Math.hypot(dx, dy, dz);
  for (let o = 0; o < triangles.length; o += 9) {
    const e1x = triangles[o + 3]!, e1y = triangles[o + 4]!, e1z = triangles[o + 5]!;
    const e2x = triangles[o + 6]!, e2y = triangles[o + 7]!, e2z = triangles[o + 8]!;
    const px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    // |det| = |d . (e1 x e2)|: the ray's direction against twice the triangle's area; below
    // 1e-14 of |d| |e1| |e2| the ray runs along the plane (the edges it touches are hit by the neighbours)
    if (Math.abs(det) <= 1e-14 * dd * Math.hypot(e1x, e1y, e1z) * Math.hypot(e2x, e2y, e2z)) continue;
    const inv = 1 / det;
    const sx = ox - triangles[o]!, sy = oy - triangles[o + 1]!, sz = oz - triangles[o + 2]!;
    const u = (sx * px + sy * py + sz * pz) * inv;
    if (u < -BARYCENTRIC_SLACK || u > 1 + BARYCENTRIC_SLACK) continue;
    const qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
    const v = (dx * qx + dy * qy + dz * qz) * inv;
    if (v < -BARYCENTRIC_SLACK || u + v > 1 + BARYCENTRIC_SLACK) continue;
    const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
    if (t <= minT) continue;
    // insertion into the sorted list of distinct hits (a ray crosses a handful of triangles); a hit
    // within `merge` of one already there is that one (the same point found on several triangles)
    let i = raw;
    while (i > 0 && hits[i - 1]! > t) i--;
    if ((i > 0 && t - hits[i - 1]! <= merge) || (i < raw && hits[i]! - t <= merge)) continue;
    if (raw === capacity) { overflow++; continue; }
    for (let k = raw; k > i; k--) hits[k] = hits[k - 1]!;
    hits[i] = t;
    raw++;
  }
  return raw + overflow;
}

/** "(x, y, z)" to 6 significant digits, for messages. */
export function formatPoint(x: number, y: number, z: number): string {
  const f = (v: number) => String(Number(v.toPrecision(6)));
  return `(${f(x)}, ${f(y)}, ${f(z)})`;
}
