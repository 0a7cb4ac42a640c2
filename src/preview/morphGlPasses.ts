import * as THREE from 'three';

/**
 * The mesh warp's two passes on the GPU (morphGl.ts's MorphGpu draws them): Smythe's x pass
 * and y pass as the engine's warpImageByMesh does them (src/engine/morph/mesh.ts, pass()),
 * each output pixel the mean of its scan line's input, read as a step function, over the
 * pixel's preimage under the line's Catmull-Rom map. The map is the uniform Catmull-Rom curve
 * through where the grid curves cross the line (meshPassCrossings, in a float texture), solved
 * for each of the pixel's two boundaries by Newton in a bracket; the mean adds the two end
 * pixels' parts and every whole pixel between, one by one (exact as the engine's running sum;
 * a prefix-sum texture would save the loop where a cell is squeezed a lot, at the price of a
 * float32 difference of large sums). All in float32, the intermediate image in a float target.
 */

/** The quad's vertex shader for a pass drawn into a render target: clip space straight from position. */
export const passVertex = `
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;

/**
 * One scan line's map and box average, shared by both passes. cross: a float texture, a row a
 * scan line, a texel a grid curve: (input, output) position for A in .xy, for B in .zw.
 */
const scanLine = `
precision highp float;
precision highp int;
uniform highp sampler2D cross;
uniform int curves;
// the crossing of curve c with line L, of picture side (0: A, 1: B): (input, output)
vec2 crossing(int L, int c, int side) {
  vec4 v = texelFetch(cross, ivec2(c, L), 0);
  return side == 0 ? v.xy : v.zw;
}
// uniform Catmull-Rom segment k of n through values p[0..n], end points reflected (mesh.ts's crCoefficients), relative to p_k
vec4 crSegment(float p0, float p1, float p2, float p3) {
  return vec4(0.0, 0.5 * (p2 - p0), 0.5 * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3), 0.5 * (-p0 + 3.0 * p1 - 3.0 * p2 + p3));
}
// d(s) = b solved on [0, 1] for the cubic d (offsets from the segment's start p_k = dk; clamped), as the engine's pass()
float solveSegment(vec4 d, float dk, float b) {
  float g0 = dk - b, g1 = g0 + d.y + d.z + d.w;
  if (g0 >= 0.0) return 0.0;
  if (g1 <= 0.0) return 1.0;
  float lo = 0.0, hi = 1.0, s = -g0 / (g1 - g0);
  for (int it = 0; it < 40; it++) {
    float f = g0 + s * (d.y + s * (d.z + s * d.w));
    // a hundred-thousandth of a pixel: below what float32 holds of a position here, and 0.003 of a level at most
    if (abs(f) < 1e-5) break;
    if (f < 0.0) lo = s; else hi = s;
    float next = s - f / (d.y + s * (2.0 * d.z + 3.0 * s * d.w));
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (abs(next - s) < 1e-7 || hi - lo < 1e-7) return next;
    s = next;
  }
  return s;
}
// segment k of line L's map: its start (input, output) and its input and output cubics, in offsets from the start
// (float32 keeps a hundredth of a thousandth of a pixel so)
void segmentAt(int L, int side, int k, out vec2 c1, out vec4 d, out vec4 e) {
  int n = curves - 1;
  c1 = crossing(L, k, side);
  vec2 c2 = crossing(L, k + 1, side);
  vec2 c0 = k > 0 ? crossing(L, k - 1, side) : 2.0 * c1 - c2;
  vec2 c3 = k + 1 < n ? crossing(L, k + 2, side) : 2.0 * c2 - c1;
  d = crSegment(c0.y - c1.y, 0.0, c2.y - c1.y, c3.y - c1.y);
  e = crSegment(c0.x - c1.x, 0.0, c2.x - c1.x, c3.x - c1.x);
}
// the input positions of output positions b and b + 1 (an output pixel's two boundaries) along line L: for each, the
// segment whose output span holds it (the last whose start is at or before it; b + 1's search goes on from b's, and
// b's curves serve unless it lies in a later segment), the output cubic solved there, the input cubic at that s
vec2 lineMap(int L, int side, float b) {
  int n = curves - 1, k = 0;
  while (k < n - 1 && crossing(L, k + 1, side).y <= b) k++;
  vec2 c1;
  vec4 d, e;
  segmentAt(L, side, k, c1, d, e);
  float s = solveSegment(d, c1.y, b);
  float x0 = c1.x + s * (e.y + s * (e.z + s * e.w));
  int k1 = k;
  while (k1 < n - 1 && crossing(L, k1 + 1, side).y <= b + 1.0) k1++;
  if (k1 != k) segmentAt(L, side, k1, c1, d, e);
  s = solveSegment(d, c1.y, b + 1.0);
  return vec2(x0, c1.x + s * (e.y + s * (e.z + s * e.w)));
}
// pixel q of line L of an image n pixels along the line (clamped: the border pixels continue outside)
vec4 pixelOf(sampler2D image, bool alongX, int L, int q, int n) {
  q = clamp(q, 0, n - 1);
  return alongX ? texelFetch(image, ivec2(q, L), 0) : texelFetch(image, ivec2(L, q), 0);
}
// the mean of the line's step function over [x0, x1] (either order; a point's pixel where it vanishes), as pass() in mesh.ts
vec4 boxMean(sampler2D image, bool alongX, int L, int n, float x0, float x1) {
  float lo = min(x0, x1), hi = max(x0, x1), w = hi - lo;
  if (w <= 1e-9) return pixelOf(image, alongX, L, int(floor(x0)), n);
  float f0 = floor(lo), f1 = floor(hi);
  int q0 = int(f0), q1 = int(f1);
  if (q0 == q1) return pixelOf(image, alongX, L, q0, n);
  vec4 sum = (f0 + 1.0 - lo) * pixelOf(image, alongX, L, q0, n) + (hi - f1) * pixelOf(image, alongX, L, q1, n);
  // the whole pixels q0 + 1 .. q1 - 1: those outside the line are its end pixels, the rest read one by one
  int first = q0 + 1, last = q1 - 1;
  sum += float(max(0, min(last, -1) - first + 1)) * pixelOf(image, alongX, L, 0, n);
  sum += float(max(0, last - max(first, n) + 1)) * pixelOf(image, alongX, L, n - 1, n);
  for (int q = max(first, 0); q <= min(last, n - 1); q++) sum += pixelOf(image, alongX, L, q, n);
  return clamp(sum / w, 0.0, 1.0);
}`;

/** Pass 1 (x) of picture `side` into a float target of the picture's size: target row L is image row L. */
export const xPassFragment = `${scanLine}
uniform sampler2D image;
uniform ivec2 size;
uniform int side;
out vec4 colour;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 x = lineMap(p.y, side, float(p.x));
  colour = boxMean(image, true, p.y, size.x, x.x, x.y);
}`;

/** Pass 2 (y) of both intermediate pictures down the columns, then the dissolve: the object's shader. */
export const yPassFragment = `${scanLine}
uniform sampler2D middleA, middleB;
uniform ivec2 sizeA;
uniform float dissolve;
in vec2 pixel;
out vec4 colour;
void main() {
  ivec2 p = ivec2(floor(pixel));
  vec2 ya = lineMap(p.x, 0, float(p.y)), yb = lineMap(p.x, 1, float(p.y));
  vec4 ca = boxMean(middleA, false, p.x, sizeA.y, ya.x, ya.y);
  vec4 cb = boxMean(middleB, false, p.x, sizeA.y, yb.x, yb.y);
  colour = (1.0 - dissolve) * ca + dissolve * cb;
}`;

/** A float RGBA texture of w x h texels, read by texelFetch (the crossing tables). */
export function floatTexture(w: number, h: number): THREE.DataTexture {
  const texture = new THREE.DataTexture(new Float32Array(4 * w * h), w, h, THREE.RGBAFormat, THREE.FloatType);
  texture.minFilter = texture.magFilter = THREE.NearestFilter;
  texture.generateMipmaps = false;
  texture.flipY = false;
  return texture;
}

/** The crossing tables of A's and B's passes as one texture's texels: (A's input, output, B's input, output). */
export function fillCrossings(texture: THREE.DataTexture, a: Float64Array, b: Float64Array): void {
  const data = texture.image.data as Float32Array;
  for (let k = 0, n = a.length / 2; k < n; k++) {
    data[4 * k] = a[2 * k]!; data[4 * k + 1] = a[2 * k + 1]!; data[4 * k + 2] = b[2 * k]!; data[4 * k + 3] = b[2 * k + 1]!;
  }
  texture.needsUpdate = true;
}

