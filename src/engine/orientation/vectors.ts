/**
 * Small vector steps on flat arrays (stride 3, vector i at offset 3i) shared by the frame
 * methods. gl-matrix's vec3 works on whole arrays; the frame tables are flat, so these take
 * an (array, offset) pair instead and allocate nothing.
 */

/** a . b of the vectors at offsets ia and ib. */
export function dotAt(a: ArrayLike<number>, ia: number, b: ArrayLike<number>, ib: number): number {
  return a[ia]! * b[ib]! + a[ia + 1]! * b[ib + 1]! + a[ia + 2]! * b[ib + 2]!;
}

/** out[io..] = a[ia..] x b[ib..]; out must not overlap a or b. */
export function crossAt(out: Float64Array, io: number, a: ArrayLike<number>, ia: number, b: ArrayLike<number>, ib: number): void {
  const ax = a[ia]!, ay = a[ia + 1]!, az = a[ia + 2]!, bx = b[ib]!, by = b[ib + 1]!, bz = b[ib + 2]!;
  out[io] = ay * bz - az * by;
  out[io + 1] = az * bx - ax * bz;
  out[io + 2] = ax * by - ay * bx;
}

/** The world axis least aligned with the unit vector t (x, then y, then z on ties). */
function leastAlignedAxis(t: ArrayLike<number>, it: number): number {
  const ax = Math.abs(t[it]!), ay = Math.abs(t[it + 1]!), az = Math.abs(t[it + 2]!);
  return ax <= ay && ax <= az ? 0 : ay <= az ? 1 : 2;
}

/**
 * Makes the vector at out[io..] unit and perpendicular to the unit vector t[it..]
 * (Gram-Schmidt: v - (v.t) t, normalized). Where v is (numerically) parallel to t, uses the
 * world axis least aligned with t instead, so the result is always a unit normal of t.
 */
export function orthonormalizeAgainst(out: Float64Array, io: number, t: ArrayLike<number>, it: number): void {
  for (let pass = 0; pass < 2; pass++) {
    const d = dotAt(out, io, t, it);
    let x = out[io]! - d * t[it]!, y = out[io + 1]! - d * t[it + 1]!, z = out[io + 2]! - d * t[it + 2]!;
    let n = Math.hypot(x, y, z);
    if (!(n > 1e-8)) {
      const axis = leastAlignedAxis(t, it);
      const ta = t[it + axis]!;
      x = -ta * t[it]!; y = -ta * t[it + 1]!; z = -ta * t[it + 2]!;
      if (axis === 0) x += 1; else if (axis === 1) y += 1; else z += 1;
      n = Math.hypot(x, y, z);
    }
    out[io] = x / n; out[io + 1] = y / n; out[io + 2] = z / n;
    // a second pass only when the first had to cancel a lot (v nearly along t)
    if (n > 0.5) break;
  }
}

/**
 * Turns the vector v = out[io..] (perpendicular to the unit axis a[ia..]) by `angle` about a,
 * right-handed: v cos(angle) + (a x v) sin(angle), then re-orthonormalizes it against a.
 */
export function rotateAbout(out: Float64Array, io: number, a: ArrayLike<number>, ia: number, angle: number): void {
  if (angle === 0) return;
  const c = Math.cos(angle), s = Math.sin(angle);
  const vx = out[io]!, vy = out[io + 1]!, vz = out[io + 2]!;
  const ax = a[ia]!, ay = a[ia + 1]!, az = a[ia + 2]!;
  out[io] = c * vx + s * (ay * vz - az * vy);
  out[io + 1] = c * vy + s * (az * vx - ax * vz);
  out[io + 2] = c * vz + s * (ax * vy - ay * vx);
  orthonormalizeAgainst(out, io, a, ia);
}

/**
 * The angle, in (-pi, pi], that turns a[ia..] into b[ib..] about the unit axis[ix..]
 * (both perpendicular to it): atan2(axis . (a x b), a . b).
 */
export function signedAngle(a: ArrayLike<number>, ia: number, b: ArrayLike<number>, ib: number, axis: ArrayLike<number>, ix: number): number {
  const ax = a[ia]!, ay = a[ia + 1]!, az = a[ia + 2]!, bx = b[ib]!, by = b[ib + 1]!, bz = b[ib + 2]!;
  const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  return Math.atan2(cx * axis[ix]! + cy * axis[ix + 1]! + cz * axis[ix + 2]!, ax * bx + ay * by + az * bz);
}

/**
 * Writes into out[io..] the normal r[ir..] (perpendicular to the unit tangent ta[ia..]) turned by
 * the smallest rotation that takes ta to the unit tangent tb[ib..] (about ta x tb). For r
 * perpendicular to ta this is r - (r . tb) / (1 + ta . tb) (ta + tb): the reflection through the
 * plane normal to ta + tb followed by the one normal to tb. Used where two samples share a
 * point (the seam of a closed path), where a chord gives no direction to reflect in.
 */
export function rotateMinimally(
  out: Float64Array, io: number, r: ArrayLike<number>, ir: number,
  ta: ArrayLike<number>, ia: number, tb: ArrayLike<number>, ib: number,
): void {
  const c = dotAt(ta, ia, tb, ib);
  const rx = r[ir]!, ry = r[ir + 1]!, rz = r[ir + 2]!;
  if (c > -1 + 1e-12) {
    const k = (rx * tb[ib]! + ry * tb[ib + 1]! + rz * tb[ib + 2]!) / (1 + c);
    out[io] = rx - k * (ta[ia]! + tb[ib]!);
    out[io + 1] = ry - k * (ta[ia + 1]! + tb[ib + 1]!);
    out[io + 2] = rz - k * (ta[ia + 2]! + tb[ib + 2]!);
  } else {
    // the tangent reverses: every half turn about a normal is as small; keep r as it is
    out[io] = rx; out[io + 1] = ry; out[io + 2] = rz;
  }
  orthonormalizeAgainst(out, io, tb, ib);
}

/**
 * One step of the double reflection method (Wang, Juttler, Zheng and Liu, "Computation of
 * rotation minimizing frames", ACM TOG 27(1), 2008): carries the normal r[ir..] of the frame at
 * point xa[ia..] with unit tangent ta[ia..] to the point xb[ib..] with unit tangent tb[ib..] and
 * writes it into out[io..]:
 *   v1 = xb - xa,  rL = r - (2/c1)(v1.r) v1,  tL = ta - (2/c1)(v1.ta) v1     (c1 = v1.v1)
 *   v2 = tb - tL,  out = rL - (2/c2)(v2.rL) v2                               (c2 = v2.v2)
 * The first reflection (in the plane bisecting the chord) maps the frame at a onto b's point;
 * the second maps the reflected tangent onto tb. Two reflections make a rotation; its error
 * against the exact rotation-minimizing frame is O(h^5) per step, O(h^4) over the curve.
 * Works in either direction along the curve (the reflection only depends on the chord's line).
 * When the chord is shorter than `tinyChordSq` (coincident samples) the smallest rotation from
 * ta to tb replaces both reflections: a chord of rounding noise would add a random twist.
 * `out` may be `r` itself.
 */
export function doubleReflect(
  out: Float64Array, io: number, r: ArrayLike<number>, ir: number,
  xa: ArrayLike<number>, ta: ArrayLike<number>, ia: number,
  xb: ArrayLike<number>, tb: ArrayLike<number>, ib: number,
  tinyChordSq: number,
): void {
  const v1x = xb[ib]! - xa[ia]!, v1y = xb[ib + 1]! - xa[ia + 1]!, v1z = xb[ib + 2]! - xa[ia + 2]!;
  const c1 = v1x * v1x + v1y * v1y + v1z * v1z;
  if (!(c1 > tinyChordSq)) {
    rotateMinimally(out, io, r, ir, ta, ia, tb, ib);
    return;
  }
  let rx = r[ir]!, ry = r[ir + 1]!, rz = r[ir + 2]!;
  const kr = (2 / c1) * (v1x * rx + v1y * ry + v1z * rz);
  rx -= kr * v1x; ry -= kr * v1y; rz -= kr * v1z;
  const kt = (2 / c1) * (v1x * ta[ia]! + v1y * ta[ia + 1]! + v1z * ta[ia + 2]!);
  const tLx = ta[ia]! - kt * v1x, tLy = ta[ia + 1]! - kt * v1y, tLz = ta[ia + 2]! - kt * v1z;
  const v2x = tb[ib]! - tLx, v2y = tb[ib + 1]! - tLy, v2z = tb[ib + 2]! - tLz;
  const c2 = v2x * v2x + v2y * v2y + v2z * v2z;
  // c2 ~ 0 only when the reflected tangent already is tb (a U-turn within one step): then
  // the plane of the second reflection is noise and rL is already the answer
  if (c2 > 1e-24) {
    const k = (2 / c2) * (v2x * rx + v2y * ry + v2z * rz);
    rx -= k * v2x; ry -= k * v2y; rz -= k * v2z;
  }
  out[io] = rx; out[io + 1] = ry; out[io + 2] = rz;
  // exact reflections keep r perpendicular to the tangent; this removes the rounding
  orthonormalizeAgainst(out, io, tb, ib);
}
