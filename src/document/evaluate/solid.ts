import {
  axialResample, blendShapes, createShapeSequence, findKernelPoint, interpolateVertices, InvalidInputError, mergeBySheets, mergeOnSphere,
  radialResample, sphericalEmbedding, type ShapeSequence, type TriangleMesh,
} from '../../engine/index';
import { SHAPE_SAMPLE_LABELS, shapeSample } from '../meshes/shapeSamples';
import { withFieldValues } from '../schema/fields';
import { resolveKeyTimes, type Project, type SolidDoc, type SolidMethod, type SolidShapeDoc, type SolidSource, type SolidTemporal } from '../schema/index';
import { memoize } from './memo';
import { trackCurve, tracksOfRecord } from './track';

export const SOLID_METHOD_LABELS: Record<SolidMethod, string> = {
  blend: 'Blend shapes', radial: 'Radial rays', axial: 'Axial slices', sphere: 'Sphere merge', sheets: 'Recursive sheets',
};

/** A shape's mesh as it is loaded, with what the methods need from it. */
export interface SolidShapeMesh {
  readonly label: string;
  readonly mesh: TriangleMesh;
  /** The sample's kernel point, or one found (findKernelPoint); null where the shape has none. */
  readonly kernel: Float64Array | null;
  /** The sample's axis polyline (absent for most shapes: the methods then take a vertical one through the middle). */
  readonly axis: ReadonlyArray<readonly [number, number, number]> | null;
  readonly targets: ReadonlyArray<{ readonly name: string; readonly positions: Float64Array }>;
}

/** The mesh of a source, built once per source record. */
export const solidSourceMesh = memoize((source: SolidSource): SolidShapeMesh => {
  if (source.kind === 'sample') {
    const made = shapeSample(source.sample, source.detail);
    const kernel = made.center ? Float64Array.from(made.center) : findKernelPoint(made.mesh);
    return { label: SHAPE_SAMPLE_LABELS[source.sample].replace(/ \(.*$/, ''), mesh: made.mesh, kernel, axis: made.axis ?? null, targets: made.targets ?? [] };
  }
  const mesh = { positions: Float64Array.from(source.positions), indices: Uint32Array.from(source.indices) };
  return { label: source.fileName, mesh, kernel: findKernelPoint(mesh), axis: null, targets: [] };
});

/** The blend-shape target names of a source (the face sample's smile, brows, jaw), for the weights. */
export const solidTargetNames = (source: SolidSource): string[] => solidSourceMesh(source).targets.map((t) => t.name);

/** Shapes given one topology by the solid's method: what the preview draws and the counters count. */
export interface SolidCorrespondence {
  readonly method: SolidMethod;
  /** Positions of every shape, one topology (3 numbers a vertex). */
  readonly keys: readonly Float64Array[];
  readonly indices: Uint32Array;
  /** The shapes as loaded. */
  readonly originals: readonly SolidShapeMesh[];
  /** Vertices from this index on are new to the first shape (the sphere merge and sheets); null where every vertex is a sample. */
  readonly firstNew: number | null;
  /**
   * Vertices none of the originals has (the true count of new ones): every vertex for radial and
   * axial (samples, no original vertex kept), the crossings of the sphere merge, the vertices on
   * an edge or face of both for sheets, none for blend shapes.
   */
  readonly created: number;
  /** Vertices each shape gains (the merged count less its own; sphere merge and sheets), else null. */
  readonly addedTo: readonly number[] | null;
  /** The sphere merge's union on the unit sphere (3 numbers a vertex), else null. */
  readonly sphere: Float64Array | null;
  /** The kernel point each shape's rays start from (radial), the axis each is sliced along (axial). */
  readonly centers: ReadonlyArray<Float64Array | null>;
  readonly axes: ReadonlyArray<ReadonlyArray<readonly [number, number, number]> | null>;
  /** Each shape's orientation vector for axial slices as given (null: the default direction). */
  readonly orientations: ReadonlyArray<readonly [number, number, number] | null>;
  /** The first shape's blend-shape targets, moved by the weights (blend only). */
  readonly targets: readonly Float64Array[];
  /** How long making it took (milliseconds, for the counter; never compared in a test). */
  readonly ms: number;
}

export type SolidResult = { readonly ok: true; readonly value: SolidCorrespondence } | { readonly ok: false; readonly refusal: string };

const shapeName = (k: number, shape: SolidShapeMesh) => `shape ${k + 1} (${shape.label})`;

/** A vertical axis through the middle of the mesh's bounds, inset 2% from its ends (for shapes without an axis of their own). */
function middleAxis(mesh: TriangleMesh): Array<[number, number, number]> {
  const p = mesh.positions, lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i++) { lo[i % 3] = Math.min(lo[i % 3]!, p[i]!); hi[i % 3] = Math.max(hi[i % 3]!, p[i]!); }
  const x = (lo[0]! + hi[0]!) / 2, z = (lo[2]! + hi[2]!) / 2, h = hi[1]! - lo[1]!;
  return [[x, lo[1]! + 0.02 * h, z], [x, hi[1]! - 0.02 * h, z]];
}

/** The center radial rays and the sphere merge use when the shape has none of its own: the sample's, or a kernel point found (null: none). */
export const solidAutoCenter = (source: SolidSource): Float64Array | null => solidSourceMesh(source).kernel;

/** The axis axial slices take when the shape has none of its own: the sample's, else a vertical one through the middle. */
export const solidAutoAxis = (source: SolidSource): ReadonlyArray<readonly [number, number, number]> => {
  const made = solidSourceMesh(source);
  return made.axis ?? middleAxis(made.mesh);
};

/** fn's refusal said of shape k (field shapes.k, its name first). */
function ofShape<T>(k: number, shape: SolidShapeMesh, fn: () => T): T {
  try {
    return fn();
  } catch (error) {
    if (error instanceof InvalidInputError) throw new InvalidInputError(`shapes.${k}`, `${shapeName(k, shape)}: ${error.message}`);
    throw error;
  }
}

/**
 * How far making a correspondence is: what it does now ('embedding shape 2 on the sphere') and
 * the fraction of the whole job done, in [0, 1] (each stage an equal share, within it the
 * engine's own count: faces walked, sweeps, sheets reduced, shapes sampled).
 */
export type SolidProgress = (stage: string, fraction: number) => void;

/** The engine's (done, total) of stage i of `count` as the job's fraction. */
const stageOf = (progress: SolidProgress | undefined, stage: string, i: number, count: number) =>
  progress && ((done: number, total: number) => progress(stage, (i + (total > 0 ? Math.min(1, done / total) : 1)) / count));

function correspond(shapes: readonly SolidShapeDoc[], method: SolidMethod, latitudes: number, longitudes: number, slices: number, rays: number,
  progress?: SolidProgress): SolidCorrespondence {
  const originals = shapes.map((s) => solidSourceMesh(s.source));
  const sampled = (k: number) => { progress?.(`sampling shape ${k + 1} of ${shapes.length}`, (k + 1) / shapes.length); };
  const centers = shapes.map((s, k) => (s.center ? Float64Array.from(s.center) : originals[k]!.kernel));
  const base = { ms: 0, method, originals, firstNew: null, created: 0, addedTo: null, sphere: null, centers, axes: shapes.map(() => null), orientations: shapes.map(() => null), targets: [] as Float64Array[] };
  const keysOf = (meshes: TriangleMesh[]): SolidCorrespondence => {
    const keys = meshes.map((m) => m.positions);
    return { ...base, keys, indices: meshes[0]!.indices, created: method === 'blend' ? 0 : keys[0]!.length / 3 };
  };
  switch (method) {
    case 'blend': {
      const first = originals[0]!.mesh;
      originals.forEach((o, k) => {
        const same = o.mesh.positions.length === first.positions.length && o.mesh.indices.length === first.indices.length && o.mesh.indices.every((v, i) => v === first.indices[i]);
        if (!same) throw new InvalidInputError(`shapes.${k}`, `${shapeName(k, o)} has ${o.mesh.positions.length / 3} vertices and ${o.mesh.indices.length / 3} triangles, ${shapeName(0, originals[0]!)} ${first.positions.length / 3} and ${first.indices.length / 3}: blend shapes need one topology (pick radial, axial, sphere or sheets)`);
      });
      return { ...keysOf(originals.map((o) => o.mesh)), targets: originals[0]!.targets.map((t) => t.positions) };
    }
    case 'radial':
      return keysOf(originals.map((o, k) => {
        const c = centers[k];
        if (!c) throw new InvalidInputError(`shapes.${k}.center`, `${shapeName(k, o)} has no kernel point (no center sees its whole surface), so rays from a center cannot sample it: pick the sphere merge (it embeds the shape by relaxation) or sheets`);
        const made = ofShape(k, o, () => radialResample(o.mesh, c, { latitudes, longitudes }));
        sampled(k);
        return made;
      }));
    case 'axial': {
      const axes = shapes.map((s) => s.axis ?? solidAutoAxis(s.source));
      return {
        ...keysOf(originals.map((o, k) => {
          const made = ofShape(k, o, () => axialResample(o.mesh, { axis: axes[k]!, slices, rays, ...(shapes[k]!.orientation ? { orientation: shapes[k]!.orientation! } : {}) }));
          sampled(k);
          return made;
        })),
        axes, orientations: shapes.map((s) => s.orientation),
      };
    }
    case 'sphere': {
      const [a, b] = originals as [SolidShapeMesh, SolidShapeMesh];
      // stages: the embedding of each shape without a kernel point, then the merge
      const embedded = ([0, 1] as const).filter((k) => !centers[k]), count = embedded.length + 1;
      const side = (k: 0 | 1) => (centers[k] ? { [k ? 'centerB' : 'centerA']: centers[k]! } : {
        [k ? 'sphereB' : 'sphereA']: sphericalEmbedding(originals[k]!.mesh, { onProgress: stageOf(progress, `embedding shape ${k + 1} on the sphere`, embedded.indexOf(k), count) }),
      });
      const merge = mergeOnSphere(a.mesh, b.mesh, { ...side(0), ...side(1), onProgress: stageOf(progress, 'merging on the sphere', count - 1, count) });
      return { ...keysOf([merge.a, merge.b]), firstNew: merge.aVertices, sphere: merge.sphere, created: merge.crossings, addedTo: [merge.bVertices + merge.crossings, merge.aVertices + merge.crossings] };
    }
    case 'sheets': {
      const [a, b] = originals as [SolidShapeMesh, SolidShapeMesh];
      const merge = mergeBySheets(a.mesh, b.mesh, { up: [0, 1, 0], right: [1, 0, 0], onProgress: stageOf(progress, 'dividing the sheets', 0, 1) });
      return { ...keysOf([merge.a, merge.b]), firstNew: a.mesh.positions.length / 3, created: merge.created, addedTo: [merge.addedToA, merge.addedToB] };
    }
  }
}

/** The correspondence made here, or the method's refusal in words. */
function compute(shapes: readonly SolidShapeDoc[], method: SolidMethod, latitudes: number, longitudes: number, slices: number, rays: number,
  progress?: SolidProgress): SolidResult {
  try {
    const start = performance.now();
    const value = correspond(shapes, method, latitudes, longitudes, slices, rays, progress);
    return { ok: true, value: { ...value, ms: performance.now() - start } };
  } catch (error) {
    if (!(error instanceof InvalidInputError)) throw error;
    // the shape the engine names: shapes.k (ours), centerA / sphereB / a (the pair's)
    const pair = /^(?:center|sphere)?([AB])$/i.exec(error.field)?.[1];
    const k = pair ? (pair.toUpperCase() === 'A' ? 0 : 1) : Number(/^shapes\.(\d+)/.exec(error.field)?.[1] ?? NaN);
    const shape = shapes[k];
    const who = shape && !error.field.startsWith('shapes.') ? `${shapeName(k, solidSourceMesh(shape.source))}: ` : '';
    const text = error.field.startsWith('shapes.') ? error.message.replace(/^\S+\s*/, '') : error.message;
    return { ok: false, refusal: `${SOLID_METHOD_LABELS[method]} refused: ${who}${text}` };
  }
}

/** compute once per shapes list and numbers. */
const made = memoize((shapes: readonly SolidShapeDoc[], method: SolidMethod, latitudes: number, longitudes: number, slices: number, rays: number): SolidResult =>
  compute(shapes, method, latitudes, longitudes, slices, rays));

/** Correspondences made so far, here or elsewhere (a worker), by shapes list and the method's numbers. */
const primed = new WeakMap<readonly SolidShapeDoc[], Map<string, SolidResult>>();
const keyOf = (method: SolidMethod, latitudes: number, longitudes: number, slices: number, rays: number) => `${method} ${latitudes} ${longitudes} ${slices} ${rays}`;
const remember = (shapes: readonly SolidShapeDoc[], key: string, result: SolidResult): SolidResult => {
  let byKey = primed.get(shapes);
  if (!byKey) primed.set(shapes, (byKey = new Map()));
  byKey.set(key, result);
  return result;
};
/** Who wants to know when a worker's correspondence arrives (the preview: it draws it then). */
const arrivals = new Set<() => void>();

/** Calls `listener` whenever primeSolidCorrespondence takes one; returns the unsubscribe. */
export function onSolidCorrespondence(listener: () => void): () => void {
  arrivals.add(listener);
  return () => { arrivals.delete(listener); };
}

/** The solid's correspondence when it has been made (here or by a worker), else undefined: for views that must not make it themselves. */
export function solidResultIfMade(solid: SolidDoc): SolidResult | undefined {
  return primed.get(solid.shapes)?.get(keyOf(solid.method, solid.latitudes, solid.longitudes, solid.slices, solid.rays));
}

/**
 * The solid's correspondence, or the reason in words its method refuses these shapes;
 * memoized on the shapes list (kept by edits of t, the weights and the name) and the method's
 * numbers, so scrubbing t never computes it again. One a worker made is taken as it is.
 * `progress` hears how far it is while it is made (SolidProgress).
 */
export function solidCorrespondence(shapes: readonly SolidShapeDoc[], method: SolidMethod, latitudes: number, longitudes: number, slices: number, rays: number,
  progress?: SolidProgress): SolidResult {
  const key = keyOf(method, latitudes, longitudes, slices, rays);
  const known = primed.get(shapes)?.get(key);
  if (known) return known;
  // with a progress callback (a worker's job): made here and remembered, not through the memo (its key has no callback)
  return remember(shapes, key, progress ? compute(shapes, method, latitudes, longitudes, slices, rays, progress) : made(shapes, method, latitudes, longitudes, slices, rays));
}

/** What a worker sends back of a correspondence: its arrays (transferable), no meshes of the originals. */
export type SolidTransfer = { ok: false; refusal: string }
  | { ok: true; keys: Float64Array[]; indices: Uint32Array; firstNew: number | null; created: number; addedTo: readonly number[] | null; sphere: Float64Array | null; centers: Array<Float64Array | null>;
    axes: SolidCorrespondence['axes']; orientations: SolidCorrespondence['orientations']; targets: Float64Array[]; ms: number };

/** A correspondence as a worker sends it (see solidFromTransfer for the way back). */
export function solidToTransfer(result: SolidResult): SolidTransfer {
  if (!result.ok) return result;
  const c = result.value;
  return { ok: true, keys: [...c.keys], indices: c.indices, firstNew: c.firstNew, created: c.created, addedTo: c.addedTo, sphere: c.sphere, centers: [...c.centers], axes: c.axes, orientations: c.orientations, targets: [...c.targets], ms: c.ms };
}

/** Takes a correspondence a worker made of these shapes: solidCorrespondence gives it from now on. */
export function primeSolidCorrespondence(shapes: readonly SolidShapeDoc[], method: SolidMethod, latitudes: number, longitudes: number, slices: number, rays: number,
  sent: SolidTransfer): SolidResult {
  const result: SolidResult = !sent.ok ? sent : {
    ok: true,
    value: {
      method, originals: shapes.map((s) => solidSourceMesh(s.source)), keys: sent.keys, indices: sent.indices, firstNew: sent.firstNew, created: sent.created, addedTo: sent.addedTo, sphere: sent.sphere,
      centers: sent.centers, axes: sent.axes, orientations: sent.orientations, targets: sent.targets, ms: sent.ms,
    },
  };
  remember(shapes, keyOf(method, latitudes, longitudes, slices, rays), result);
  for (const listener of arrivals) listener();
  return result;
}

/** The correspondence of a solid record (see solidCorrespondence). */
export const solidResultOf = (solid: SolidDoc): SolidResult =>
  solidCorrespondence(solid.shapes, solid.method, solid.latitudes, solid.longitudes, solid.slices, solid.rays);

/** The solid at `timeSec`: t and every weight as their tracks have them then (kept in [0, 1]). */
export function solidAt(project: Project, solid: SolidDoc, timeSec: number): SolidDoc {
  const tracks = tracksOfRecord(project.tracks, 'solids', solid.id);
  if (tracks.size === 0) return solid;
  const keyed = withFieldValues(solid, [...tracks].map(([field, track]) => [field, trackCurve(track).evaluate(timeSec)] as const));
  const clamp = (x: number) => Math.min(1, Math.max(0, x));
  return { ...keyed, t: clamp(keyed.t), weights: keyed.weights.map(clamp) };
}

let scratch = new Float64Array(0);

/** Where the keys sit along t and the curve through them (the solid's keyTimes resolved, its temporal). */
export interface SolidTiming { readonly times: readonly number[]; readonly temporal: SolidTemporal }

/** The timing of a solid record: its key times resolved (even by default), its curve. */
export const solidTiming = (solid: SolidDoc): SolidTiming => ({ times: resolveKeyTimes(solid.keyTimes, solid.shapes.length), temporal: solid.temporal });

/** The sequence last made of a correspondence and its timing (one: a drag of a key time makes one a step and keeps none of the old). */
const sequences = new WeakMap<SolidCorrespondence, { key: string; sequence: ShapeSequence }>();
function sequenceOf(c: SolidCorrespondence, timing: SolidTiming): ShapeSequence {
  const key = `${timing.temporal} ${timing.times.join(' ')}`;
  const last = sequences.get(c);
  if (last?.key === key) return last.sequence;
  const sequence = createShapeSequence(c.keys, timing.times, { temporal: timing.temporal });
  sequences.set(c, { key, sequence });
  return sequence;
}

/**
 * The in-between at t with the weights of the first shape's targets, into out (3 numbers a
 * vertex of the correspondence): the keys at `timing`'s times along t (default: even, the
 * first at 0 and the last at 1, Catmull-Rom through three or more), before the first key
 * the first shape, after the last the last.
 */
export function solidPositionsAt(c: SolidCorrespondence, t: number, weights: readonly number[], out: Float64Array, timing?: SolidTiming): Float64Array {
  const times = timing?.times;
  const even = !times || times.every((time, k) => time === k / (times.length - 1));
  // two keys at 0 and 1 are a straight line whatever the curve: vertex by vertex
  if (c.keys.length === 1) out.set(c.keys[0]!);
  else if (c.keys.length === 2 && even) interpolateVertices(c.keys[0]!, c.keys[1]!, t, out);
  else sequenceOf(c, timing && times && times.length === c.keys.length ? timing : { times: c.keys.map((_, k) => k / (c.keys.length - 1)), temporal: 'catmull-rom' }).at(t, out);
  if (c.targets.length === 0) return out;
  // the targets' offsets from the first shape, added to wherever t has taken it
  if (scratch.length !== out.length) scratch = new Float64Array(out.length);
  const w = c.targets.map((_, i) => weights[i] ?? 0);
  blendShapes(c.keys[0]!, c.targets, w, scratch);
  const k0 = c.keys[0]!;
  for (let i = 0; i < out.length; i++) out[i] += scratch[i]! - k0[i]!;
  return out;
}

/** The first solid of the project (the workspace edits one), or undefined. */
export function firstSolid(project: Project): SolidDoc | undefined {
  return Object.values(project.solids)[0];
}
