import * as THREE from 'three';
import { meshPassCrossings, packSourceLines, packTargetLines, type FeatureLine, type MorphSetup } from '../engine/index';
import { fillCrossings, floatTexture, passVertex, xPassFragment, yPassFragment } from './morphGlPasses';

/**
 * The morph on the GPU (issue 13), as three.js shader materials: the same mappings as the
 * engine's src/engine/morph, for the preview while dragging and playing.
 *   Feature lines: one fragment shader over a quad; the interpolated (target) lines and both
 *   images' (source) lines are a uniform array, each fragment does Beier and Neely's sum for
 *   its pixel centre (as featureSourcePoint), samples A and B bilinearly with the border
 *   clamped (texelFetch and the engine's arithmetic, not the texture unit's fixed-point
 *   filter) and cross-dissolves them.
 *   Mesh: Smythe's two passes as the engine does them (warpImageByMesh), each output pixel the
 *   box average of its scan line's input over the pixel's preimage. The CPU finds where the
 *   Catmull-Rom grid curves cross every scan line (meshPassCrossings: a few numbers a line) into
 *   float textures; pass 1 (x) draws A and B into float render targets, each fragment solving
 *   the line's Catmull-Rom map for its two pixel boundaries (Newton in a bracket, as the engine)
 *   and averaging the input row between them (the end pixels in part, the whole ones between
 *   summed, the border pixels continued outside: the engine's step function); pass 2 (y), the
 *   object's own shader, does the same down the intermediate images' columns and dissolves.
 *   (Before, a textured triangle mesh sampled A and B at a point of the two passes' composed
 *   map: up to 17 levels off the engine at sharp edges, where the passes average by area.)
 * Geometry is in image pixels * Geometry is in image pixels (x right, y down); the object is flipped and scaled to world
 * units by its parent (the preview) or drawn 1:1 by an orthographic camera (readMorphPixels).
 */

/** The most feature-line pairs the GPU path takes (a uniform array: 5 vec4 a pair). */
export const MAX_GPU_LINES = 64;
/** Steps a grid curve is drawn in, a cell (gridSurface). */
export const SUB = 8;

/** An 8-bit RGBA picture, rows from the top (ImageData's layout). */
export interface Picture8 {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array | Uint8ClampedArray;
}

/** What both fragment shaders start with: the two pictures, their sizes, the dissolve and bilinear sampling. */
const fragmentHead = `
precision highp float;
precision highp int;
uniform sampler2D imageA, imageB;
uniform ivec2 sizeA, sizeB;
uniform float dissolve;
out vec4 colour;
// the engine's sampleBilinearRaw: centres at half integers, the point clamped to the border
vec4 sampleImage(sampler2D image, ivec2 size, vec2 at) {
  vec2 f = clamp(at - 0.5, vec2(0.0), vec2(size - 1));
  ivec2 i0 = ivec2(floor(f));
  vec2 w = f - vec2(i0);
  ivec2 i1 = min(i0 + 1, size - 1);
  // rows from the top: texture row j is image row j (uploaded without a flip)
  vec4 c00 = texelFetch(image, i0, 0), c10 = texelFetch(image, ivec2(i1.x, i0.y), 0);
  vec4 c01 = texelFetch(image, ivec2(i0.x, i1.y), 0), c11 = texelFetch(image, i1, 0);
  return (1.0 - w.y) * ((1.0 - w.x) * c00 + w.x * c10) + w.y * ((1.0 - w.x) * c01 + w.x * c11);
}`;

const featureVertex = `
out vec2 pixel;
void main() {
  pixel = position.xy;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position.x, -position.y, 0.0, 1.0);
}`;

const featureFragment = `${fragmentHead}
uniform vec4 lines[${5 * MAX_GPU_LINES}];
uniform int count;
uniform float a, b;
in vec2 pixel;
void main() {
  // the pixel centre (the varying interpolates pixel coordinates exactly at centres, to rounding)
  vec2 X = floor(pixel) + 0.5;
  vec2 sumA = vec2(0.0), sumB = vec2(0.0);
  float wsum = 0.0;
  for (int i = 0; i < count; i++) {
    vec4 t0 = lines[5 * i], t1 = lines[5 * i + 1], sa = lines[5 * i + 2], sb = lines[5 * i + 3], n = lines[5 * i + 4];
    // t0: P, Q - P; t1: 1 / |Q - P|^2, 1 / |Q - P|, |Q - P|^p; t1.w unused; sa, sb: P', Q' - P'; n: perp(Q' - P') / |Q' - P'| of A, of B
    vec2 e = X - t0.xy, d = t0.zw;
    float u = dot(e, d) * t1.x;
    float v = (e.y * d.x - e.x * d.y) * t1.y;
    float dist = u < 0.0 ? length(e) : u > 1.0 ? length(e - d) : abs(v);
    float w = pow(t1.z / (a + dist), b);
    wsum += w;
    sumA += w * (sa.xy + u * sa.zw + v * n.xy - X);
    sumB += w * (sb.xy + u * sb.zw + v * n.zw - X);
  }
  float inv = wsum > 0.0 ? 1.0 / wsum : 0.0;
  vec4 ca = sampleImage(imageA, sizeA, X + sumA * inv), cb = sampleImage(imageB, sizeB, X + sumB * inv);
  colour = (1.0 - dissolve) * ca + dissolve * cb;
}`;

/** A picture as a texture read by texelFetch (no filtering, no flip, no colour conversion). */
export function pictureTexture(picture: Picture8): THREE.DataTexture {
  const texture = new THREE.DataTexture(new Uint8Array(picture.data.buffer, picture.data.byteOffset, picture.data.byteLength), picture.width, picture.height, THREE.RGBAFormat, THREE.UnsignedByteType);
  texture.minFilter = texture.magFilter = THREE.NearestFilter;
  texture.generateMipmaps = false;
  texture.flipY = false;
  texture.colorSpace = THREE.NoColorSpace;
  texture.needsUpdate = true;
  return texture;
}

/** The five vec4 a line pair of the feature shader, for target lines `mid` and sources `la`, `lb`. */
export function packGpuLines(mid: readonly FeatureLine[], la: readonly FeatureLine[], lb: readonly FeatureLine[], p: number, out: Float32Array): number {
  const n = Math.min(MAX_GPU_LINES, mid.length);
  const T = packTargetLines(mid.slice(0, n), p), SA = packSourceLines(la.slice(0, n)), SB = packSourceLines(lb.slice(0, n));
  for (let i = 0; i < n; i++) {
    const o = 20 * i, t = 9 * i, s = 6 * i;
    out.set([T[t]!, T[t + 1]!, T[t + 2]!, T[t + 3]!, T[t + 4]!, T[t + 5]!, T[t + 6]!, 0,
      SA[s]!, SA[s + 1]!, SA[s + 2]!, SA[s + 3]!, SB[s]!, SB[s + 1]!, SB[s + 2]!, SB[s + 3]!,
      SA[s + 4]!, SA[s + 5]!, SB[s + 4]!, SB[s + 5]!], o);
  }
  return n;
}

/** Uniform Catmull-Rom weights of P_k-1, P_k, P_k+1, P_k+2 at s in [0, 1] (the engine's matrix form). */
function crWeights(s: number, out: number[]): number[] {
  const s2 = s * s, s3 = s2 * s;
  out[0] = 0.5 * (-s + 2 * s2 - s3); out[1] = 0.5 * (2 - 5 * s2 + 3 * s3);
  out[2] = 0.5 * (s + 4 * s2 - 3 * s3); out[3] = 0.5 * (-s2 + s3);
  return out;
}

/**
 * The bicubic Catmull-Rom surface of a grid (2 numbers a point, (cols+1)(rows+1) points, index
 * j (cols+1) + i) sampled at SUB steps a cell: 2 numbers a vertex, (SUB cols + 1)(SUB rows + 1)
 * vertices, row by row. Rows and columns of points past the ends are reflected (2 P_0 - P_1),
 * so the surface's edges are the grid's border curves.
 */
export function gridSurface(grid: ArrayLike<number>, cols: number, rows: number, out = new Float32Array(2 * (SUB * cols + 1) * (SUB * rows + 1))): Float32Array {
  const nx = cols + 1;
  const at = (i: number, j: number, c: number): number => {
    // reflected phantom rows and columns, in each direction in turn
    if (i < 0) return 2 * at(0, j, c) - at(1, j, c);
    if (i > cols) return 2 * at(cols, j, c) - at(cols - 1, j, c);
    if (j < 0) return 2 * at(i, 0, c) - at(i, 1, c);
    if (j > rows) return 2 * at(i, rows, c) - at(i, rows - 1, c);
    return grid[2 * (j * nx + i) + c]!;
  };
  const wu = [0, 0, 0, 0], wv = [0, 0, 0, 0];
  const W = SUB * cols + 1;
  for (let J = 0; J <= SUB * rows; J++) {
    const j = Math.min(rows - 1, Math.floor(J / SUB)), sv = J / SUB - j;
    crWeights(sv, wv);
    for (let I = 0; I <= SUB * cols; I++) {
      const i = Math.min(cols - 1, Math.floor(I / SUB)), su = I / SUB - i;
      crWeights(su, wu);
      for (let c = 0; c < 2; c++) {
        let sum = 0;
        for (let m = 0; m < 4; m++) {
          let row = 0;
          for (let l = 0; l < 4; l++) row += wu[l]! * at(i - 1 + l, j - 1 + m, c);
          sum += wv[m]! * row;
        }
        out[2 * (J * W + I) + c] = sum;
      }
    }
  }
  return out;
}

/**
 * The morph object: a THREE.Mesh in image pixels whose material is the feature or the mesh
 * shader, kept up to date by setImages and setSetup. The same object can be shown in the
 * preview and read back by readMorphPixels. The mesh's first pass is drawn by setSetup with
 * `renderer` into float targets the object's shader reads.
 */
export class MorphGpu {
  readonly object: THREE.Mesh;
  private readonly uniforms = {
    imageA: { value: null as THREE.Texture | null }, imageB: { value: null as THREE.Texture | null },
    sizeA: { value: new THREE.Vector2(1, 1) }, sizeB: { value: new THREE.Vector2(1, 1) },
    lines: { value: new Float32Array(20 * MAX_GPU_LINES) }, count: { value: 0 }, a: { value: 1 }, b: { value: 1 }, dissolve: { value: 0 },
    middleA: { value: null as THREE.Texture | null }, middleB: { value: null as THREE.Texture | null },
    cross: { value: null as THREE.Texture | null }, curves: { value: 2 },
  };
  private readonly xUniforms = {
    image: { value: null as THREE.Texture | null }, size: { value: new THREE.Vector2(1, 1) }, side: { value: 0 },
    cross: { value: null as THREE.Texture | null }, curves: { value: 2 },
  };
  private readonly featureMaterial: THREE.ShaderMaterial;
  private readonly meshMaterial: THREE.ShaderMaterial;
  private readonly quad = new THREE.BufferGeometry();
  /** Pass 1: a quad over the whole target, its material, the scene and camera it is drawn with. */
  private readonly xPass: THREE.Mesh;
  private readonly xScene = new THREE.Scene();
  private readonly xCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, -1, 1);
  private middles: THREE.WebGLRenderTarget[] = [];
  private crossX: THREE.DataTexture | null = null;
  private crossY: THREE.DataTexture | null = null;
  private textures: THREE.Texture[] = [];
  width = 1;
  height = 1;

  constructor(private readonly renderer: THREE.WebGLRenderer) {
    const common = { uniforms: this.uniforms, glslVersion: THREE.GLSL3, side: THREE.DoubleSide, depthWrite: false };
    this.featureMaterial = new THREE.ShaderMaterial({ ...common, vertexShader: featureVertex, fragmentShader: featureFragment });
    this.meshMaterial = new THREE.ShaderMaterial({ ...common, vertexShader: featureVertex, fragmentShader: yPassFragment });
    this.object = new THREE.Mesh(this.quad, this.featureMaterial);
    this.object.frustumCulled = false;
    const full = new THREE.BufferGeometry();
    full.setAttribute('position', new THREE.Float32BufferAttribute([-1, -1, 0, 3, -1, 0, -1, 3, 0], 3));
    this.xPass = new THREE.Mesh(full, new THREE.ShaderMaterial({
      uniforms: this.xUniforms, glslVersion: THREE.GLSL3, vertexShader: passVertex, fragmentShader: xPassFragment, depthTest: false, depthWrite: false,
    }));
    this.xPass.frustumCulled = false;
    this.xScene.add(this.xPass);
  }

  /** The two pictures (A's size is the morph's; B is sampled in its own pixels, so it must be that size too). */
  setImages(a: Picture8, b: Picture8): void {
    for (const t of this.textures) t.dispose();
    const ta = pictureTexture(a), tb = pictureTexture(b);
    this.textures = [ta, tb];
    this.uniforms.imageA.value = ta; this.uniforms.imageB.value = tb;
    this.uniforms.sizeA.value.set(a.width, a.height); this.uniforms.sizeB.value.set(b.width, b.height);
    if (a.width !== this.width || a.height !== this.height) {
      for (const m of this.middles) m.dispose();
      this.middles = [];
    }
    this.width = a.width; this.height = a.height;
    const W = a.width, H = a.height;
    this.quad.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, W, 0, 0, W, H, 0, 0, H, 0], 3));
    this.quad.setIndex([0, 3, 1, 1, 3, 2]);
  }

  /**
   * The morph at warp parameter t with the cross-dissolve `dissolve` (the engine's morphImages
   * with its own dissolve): uniforms for lines; for a mesh, the crossing tables of the
   * in-between grid with A's and B's, and pass 1 drawn.
   */
  setSetup(setup: MorphSetup, t: number, dissolve: number): void {
    this.uniforms.dissolve.value = dissolve;
    if (setup.kind === 'features') {
      const s = 1 - t;
      const mid = setup.linesA.map((la, i) => {
        const lb = setup.linesB[i]!;
        return { p: [s * la.p[0] + t * lb.p[0], s * la.p[1] + t * lb.p[1]] as const, q: [s * la.q[0] + t * lb.q[0], s * la.q[1] + t * lb.q[1]] as const };
      });
      // a pair whose in-between has no length is left out at this t, as the engine does
      const keep = mid.map((l) => l.p[0] !== l.q[0] || l.p[1] !== l.q[1]);
      const pick = <T>(xs: readonly T[]) => xs.filter((_, i) => keep[i]);
      this.uniforms.count.value = packGpuLines(pick(mid), pick(setup.linesA), pick(setup.linesB), setup.p, this.uniforms.lines.value);
      this.uniforms.a.value = setup.a; this.uniforms.b.value = setup.b;
      this.object.geometry = this.quad;
      this.object.material = this.featureMaterial;
      return;
    }
    const [cols, rows] = setup.grid, W = this.width, H = this.height;
    const mid = setup.gridA.map((x, k) => (x === setup.gridB[k] ? x : (1 - t) * x + t * setup.gridB[k]!));
    const ca = meshPassCrossings(setup.gridA, mid, [cols, rows], W, H), cb = meshPassCrossings(setup.gridB, mid, [cols, rows], W, H);
    const sized = (texture: THREE.DataTexture | null, w: number, h: number) => {
      if (texture && texture.image.width === w && texture.image.height === h) return texture;
      texture?.dispose();
      return floatTexture(w, h);
    };
    this.crossX = sized(this.crossX, cols + 1, H);
    this.crossY = sized(this.crossY, rows + 1, W);
    fillCrossings(this.crossX, ca.x, cb.x);
    fillCrossings(this.crossY, ca.y, cb.y);
    if (this.middles.length === 0) {
      // float32 targets where the GPU draws into them (nearly every WebGL 2 one); else half floats (0.12 of a level at most)
      const type = this.renderer.extensions.has('EXT_color_buffer_float') ? THREE.FloatType : THREE.HalfFloatType;
      this.middles = [0, 1].map(() => new THREE.WebGLRenderTarget(W, H, {
        type, format: THREE.RGBAFormat, minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter, depthBuffer: false, generateMipmaps: false,
      }));
    }
    // pass 1 (x) of A and of B into the float targets
    const r = this.renderer, before = r.getRenderTarget();
    this.xUniforms.cross.value = this.crossX;
    this.xUniforms.curves.value = cols + 1;
    this.xUniforms.size.value.set(W, H);
    for (const side of [0, 1]) {
      this.xUniforms.image.value = side === 0 ? this.uniforms.imageA.value : this.uniforms.imageB.value;
      this.xUniforms.side.value = side;
      r.setRenderTarget(this.middles[side]!);
      r.render(this.xScene, this.xCamera);
    }
    r.setRenderTarget(before);
    // pass 2 (y) and the dissolve: the object's own shader
    this.uniforms.middleA.value = this.middles[0]!.texture;
    this.uniforms.middleB.value = this.middles[1]!.texture;
    this.uniforms.cross.value = this.crossY;
    this.uniforms.curves.value = rows + 1;
    this.object.geometry = this.quad;
    this.object.material = this.meshMaterial;
  }

  dispose(): void {
    for (const t of this.textures) t.dispose();
    for (const m of this.middles) m.dispose();
    this.crossX?.dispose();
    this.crossY?.dispose();
    this.quad.dispose();
    this.xPass.geometry.dispose();
    (this.xPass.material as THREE.Material).dispose();
    this.featureMaterial.dispose();
    this.meshMaterial.dispose();
  }
}

/**
 * The morph object drawn 1:1 into a render target of the image's size (pixel centres on
 * fragment centres) and read back: RGBA bytes, rows from the top, as the CPU's result is laid.
 */
export function readMorphPixels(renderer: THREE.WebGLRenderer, gpu: MorphGpu): Uint8Array {
  const W = gpu.width, H = gpu.height;
  const target = new THREE.WebGLRenderTarget(W, H, { minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter, depthBuffer: false });
  // the object draws at (x, -y): an orthographic camera over x in [0, W], y in [-H, 0]
  const camera = new THREE.OrthographicCamera(0, W, 0, -H, -1, 1);
  const scene = new THREE.Scene();
  const copy = new THREE.Mesh(gpu.object.geometry, gpu.object.material);
  copy.frustumCulled = false;
  scene.add(copy);
  const before = renderer.getRenderTarget(), clear = renderer.getClearColor(new THREE.Color()), alpha = renderer.getClearAlpha();
  renderer.setRenderTarget(target);
  renderer.setClearColor(0x000000, 0);
  renderer.clear();
  renderer.render(scene, camera);
  const raw = new Uint8Array(4 * W * H);
  renderer.readRenderTargetPixels(target, 0, 0, W, H, raw);
  renderer.setRenderTarget(before);
  renderer.setClearColor(clear, alpha);
  target.dispose();
  // read rows run from the bottom of the target, which is image row H - 1
  const out = new Uint8Array(4 * W * H);
  for (let r = 0; r < H; r++) out.set(raw.subarray(4 * W * r, 4 * W * (r + 1)), 4 * W * (H - 1 - r));
  return out;
}
