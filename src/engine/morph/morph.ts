/**
 * The morph of two images (the chapter's "Morphing": "the vertices of the source and
 * destination grids are interpolated to form an intermediate grid ... warped versions of
 * both ... are generated", then the colours blended). The features, grid points or line end
 * points, are interpolated linearly to t; A is warped from its features to those, B from its
 * own, and the two are cross-dissolved, (1 - t) A' + t B'. t = 0 gives A and t = 1 gives B
 * exactly (copied: the other image has no weight there).
 * Feature lines: Beier and Neely's weights depend on the interpolated lines only, so both
 * warps share them in one pass (features.ts, warpFeaturesInto). A pair whose interpolated
 * line has no length at this t (a line turned end for end, at its middle) is left out at that
 * t, so that scrubbing never fails. Meshes: Smythe's two-pass warp (mesh.ts) twice.
 */
import { InvalidInputError } from '../errors';
import { requireImage, requireOutImage, type Image2D } from '../image';
import {
  packSourceLines, packTargetLines, requireFeatureLines, requireFeatureOptions, warpFeaturesInto, type FeatureLine,
} from './features';
import { requireGridSize, requireMeshGrid, warpMeshRaw } from './mesh';

export interface MeshMorphSetup {
  kind: 'mesh';
  grid: [cols: number, rows: number];
  gridA: Float64Array;
  gridB: Float64Array;
}

export interface FeatureMorphSetup {
  kind: 'features';
  linesA: FeatureLine[];
  linesB: FeatureLine[];
  a: number;
  b: number;
  p: number;
}

export type MorphSetup = MeshMorphSetup | FeatureMorphSetup;

/** (1 - t) a + t b, and exactly a where a = b (so border points stay exactly on the border). */
export function interpolateGrid(a: Float64Array, b: Float64Array, t: number, out: Float64Array): Float64Array {
  for (let k = 0; k < a.length; k++) {
    const x = a[k]!, y = b[k]!;
    out[k] = x === y ? x : (1 - t) * x + t * y;
  }
  return out;
}

/** The lines (end points) interpolated linearly to t. */
export function interpolateLines(a: ReadonlyArray<FeatureLine>, b: ReadonlyArray<FeatureLine>, t: number): FeatureLine[] {
  const s = 1 - t;
  return a.map((la, i) => {
    const lb = b[i]!;
    return {
      p: [s * la.p[0] + t * lb.p[0], s * la.p[1] + t * lb.p[1]] as const,
      q: [s * la.q[0] + t * lb.q[0], s * la.q[1] + t * lb.q[1]] as const,
    };
  });
}

let dissolveScratch = new Float32Array(0);

/** morphImages' options: `dissolve`, the cross-dissolve's weight of b, in [0, 1]; default t. */
export interface MorphOptions {
  dissolve?: number;
}

/**
 * The in-between of images `a` and `b` (the same size) at t in [0, 1], written to `out` (the
 * same size; for feature lines neither input, for meshes either may be `out`). The features
 * are interpolated to t and the dissolve is (1 - d) A' + d B' with d = options.dissolve ?? t
 * (an animator's dissolve curve eases d apart from the warp's t).
 */
export function morphImages(a: Image2D, b: Image2D, setup: MorphSetup, t: number, out: Image2D, options: MorphOptions = {}): Image2D {
  requireImage(a, 'a');
  requireImage(b, 'b');
  const { width: W, height: H } = a;
  if (b.width !== W || b.height !== H) throw new InvalidInputError('b', `must be the size of a (${W} x ${H}), got ${b.width} x ${b.height}`);
  if (typeof t !== 'number' || !(t >= 0 && t <= 1)) {
    throw new InvalidInputError('t', `must lie in [0, 1], got ${String(t)}`, Number.isNaN(t) ? 'not-finite' : 'out-of-range', { min: 0, max: 1, value: String(t) });
  }
  const d = options.dissolve ?? t;
  if (typeof d !== 'number' || !(d >= 0 && d <= 1)) {
    throw new InvalidInputError('dissolve', `must lie in [0, 1], got ${String(d)}`, Number.isNaN(d) ? 'not-finite' : 'out-of-range', { min: 0, max: 1, value: String(d) });
  }
  requireOutImage(out, W, H);
  if (!setup || typeof setup !== 'object') throw new InvalidInputError('setup', "must be { kind: 'mesh', ... } or { kind: 'features', ... }");
  if (setup.kind === 'features') {
    requireFeatureLines(setup.linesA, 'linesA');
    requireFeatureLines(setup.linesB, 'linesB', setup.linesA.length);
    requireFeatureOptions(setup);
    if (out.data === a.data || out.data === b.data) throw new InvalidInputError('out', 'must not be a or b for feature lines (every pixel reads from anywhere)');
  } else if (setup.kind === 'mesh') {
    const grid = requireGridSize(setup.grid);
    requireMeshGrid(setup.gridA, grid, W, H, 'gridA');
    requireMeshGrid(setup.gridB, grid, W, H, 'gridB');
  } else {
    throw new InvalidInputError('setup.kind', `must be 'mesh' or 'features', got ${String((setup as { kind: unknown }).kind)}`);
  }
  if (t === 0 && d === 0) { out.data.set(a.data); return out; }
  if (t === 1 && d === 1) { out.data.set(b.data); return out; }

  if (setup.kind === 'features') {
    const mid = interpolateLines(setup.linesA, setup.linesB, t);
    const keep = mid.map((l) => l.p[0] !== l.q[0] || l.p[1] !== l.q[1]);
    const pick = <T>(xs: ReadonlyArray<T>) => xs.filter((_, i) => keep[i]);
    const target = pick(mid);
    return warpFeaturesInto(a, packSourceLines(pick(setup.linesA)), b, packSourceLines(pick(setup.linesB)),
      packTargetLines(target, setup.p), target.length, setup.a, setup.b, d, out);
  }

  const [cols, rows] = setup.grid;
  const mid = interpolateGrid(setup.gridA, setup.gridB, t, new Float64Array(setup.gridA.length));
  if (dissolveScratch.length < 4 * W * H) dissolveScratch = new Float32Array(4 * W * H);
  const warpedB: Image2D = { width: W, height: H, data: dissolveScratch.subarray(0, 4 * W * H) };
  // B first: out may be b, and A's warp (which may be in place) must not overwrite b before it is read
  warpMeshRaw(b, setup.gridB, mid, cols, rows, warpedB);
  warpMeshRaw(a, setup.gridA, mid, cols, rows, out);
  const o = out.data, e = warpedB.data, s = 1 - d;
  for (let k = 0; k < o.length; k++) o[k] = s * o[k]! + d * e[k]!;
  return out;
}
