import { createCurve, createPathMotion, easeSinePiecewise, quatFromAxisAngle, quatFromForwardUp, quatMultiply } from '../engine/index';
import { idsFor, type Id } from './ids';
import type { CameraDoc, ObjectDoc, PathDoc, PathKey, Project, Quat, RotationKey, TimingDoc, Vec3 } from './schema/index';
import { PROJECT_VERSION } from './schema/index';

/** The ids of the sample's records; a workspace's editor starts on these. */
export const SAMPLE_IDS = { object: 'plane', path: 'path', camera: 'camera' } as const;

export function pathKey(id: Id, position: Vec3): PathKey {
  return { id, position, tangent: null, tension: 0, continuity: 0, bias: 0, timeSec: null };
}

/** Path keys k1.. through `points`. */
export function pathKeys(points: readonly Vec3[]): PathKey[] {
  return idsFor('k', points.length).map((id, i) => pathKey(id, points[i]!));
}

const SAMPLE_POINTS: Vec3[] = [[-5, 0.5, 2], [-3, 2, -1.5], [-0.5, 1, -2.5], [0.5, 2.5, 0.5], [3, 1, 2.5], [5, 0.5, -0.5]];

/**
 * Orientation keys for the sample: nose along the path where each key falls, banked into
 * the turns (roll about the nose, degrees), computed by the engine from the sample path.
 */
function sampleRotationKeys(): RotationKey[] {
  const curve = createCurve({ kind: 'catmull-rom', points: SAMPLE_POINTS, parameterization: 'centripetal' });
  const motion = createPathMotion(curve, easeSinePiecewise(0.2, 0.8), { durationSec: 4 });
  const tangent = new Float64Array(3), aim = new Float64Array(4), roll = new Float64Array(4), q = new Float64Array(4);
  return ([[0, 0], [1.4, -40], [2.7, 35], [4, 0]] as const).map(([timeSec, bankDeg], i) => {
    curve.derivative(motion.parameterAt(timeSec), tangent);
    quatFromForwardUp(aim, tangent, [0, 1, 0]);
    quatMultiply(q, aim, quatFromAxisAngle(roll, [0, 0, 1], (bankDeg * Math.PI) / 180));
    return { id: `r${i + 1}`, timeSec, q: normalized(Array.from(q, (x) => Math.round(x * 1e9) / 1e9) as Quat), euler: null };
  });
}

function normalized(q: Quat): Quat {
  const n = Math.hypot(...q);
  return q.map((x) => x / n) as Quat;
}

/** The timing a new object starts with: the sample's ease, and keys to switch to. */
export function defaultTiming(): TimingDoc {
  return {
    mode: 'preset',
    preset: { kind: 'sine-piecewise', k1: 0.2, k2: 0.8, t1: 0.25, t2: 0.75 },
    distanceKeys: [{ id: 'd1', t: 0, s: 0 }, { id: 'd2', t: 0.3, s: 0.15 }, { id: 'd3', t: 0.7, s: 0.85 }, { id: 'd4', t: 1, s: 1 }],
    distanceSlopes: { interior: 'harmonic', start: null, end: null },
    velocityKeys: [{ id: 'v1', t: 0, v: 0 }, { id: 'v2', t: 0.25, v: 1 }, { id: 'v3', t: 0.75, v: 1 }, { id: 'v4', t: 1, v: 0 }],
  };
}

/**
 * The camera a project starts with, riding `rides`: rotation-minimizing frames (they never
 * flip), looking along the path, head up from +y, no banking, a 50-degree lens.
 */
export function defaultCamera(rides: Id = SAMPLE_IDS.object): CameraDoc {
  return {
    id: SAMPLE_IDS.camera, name: 'Camera', rides,
    orientation: 'rotation-minimizing',
    lookAt: {
      kind: 'along-path', point: [0, 0, 0], distance: 3,
      path: [{ id: 't1', position: [-4, 0, -3] }, { id: 't2', position: [0, 1, -4] }, { id: 't3', position: [4, 0, -3] }],
    },
    up: [0, 1, 0],
    bank: { scale: 0, limitDeg: 30, smoothing: 1 },
    fovDeg: 50,
  };
}

/**
 * A project of one plane flying one path with one camera riding it: the shape of the
 * path workspace's projects (the sample, New, the camera demos).
 */
export function flightProject(options: { name: string; path: Omit<PathDoc, 'id' | 'name'>; durationSec: number; timing?: TimingDoc;
  rotationKeys?: RotationKey[]; camera?: Partial<CameraDoc>; fps?: number }): Project {
  const { object: objectId, path: pathId, camera: cameraId } = SAMPLE_IDS;
  const object: ObjectDoc = {
    id: objectId, name: 'Plane', kind: 'plane', pathId,
    timing: options.timing ?? defaultTiming(),
    rotation: { method: 'bezier', eulerOrder: 'YXZ', timing: 'keys', keys: options.rotationKeys ?? [] },
  };
  return {
    version: PROJECT_VERSION,
    name: options.name,
    fps: options.fps ?? 24,
    durationSec: options.durationSec,
    objects: { [objectId]: object },
    paths: { [pathId]: { id: pathId, name: 'Path', ...options.path } },
    cameras: { [cameraId]: { ...defaultCamera(objectId), ...options.camera, id: cameraId, rides: objectId } },
    meshes: {}, deformers: {}, tracks: {}, strokes: {}, shapes: {}, lattices: {}, morphs: {}, solids: {},
  };
}

/** The project the editor opens with: a winding 3D path flown by a banking plane with a piecewise-sine ease. */
export function sampleProject(): Project {
  return flightProject({
    name: 'Sample flight',
    durationSec: 4,
    path: { kind: 'catmull-rom', parameterization: 'centripetal', closed: false, keys: pathKeys(SAMPLE_POINTS) },
    rotationKeys: sampleRotationKeys(),
  });
}

/**
 * A blank project to start from: no path keys (click in a view to add them), an ease in and
 * out over 4 s, no orientation keys, the default camera.
 */
export function emptyProject(): Project {
  const timing = defaultTiming();
  return flightProject({
    name: 'Untitled',
    durationSec: 4,
    path: { kind: 'catmull-rom', parameterization: 'centripetal', closed: false, keys: [] },
    timing: { ...timing, preset: { ...timing.preset, kind: 'sine' } },
  });
}
