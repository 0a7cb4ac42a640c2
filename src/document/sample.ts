import { createCurve, createPathMotion, easeSinePiecewise, quatFromAxisAngle, quatFromForwardUp, quatMultiply } from '../engine/index';
import { defaultCamera } from './camera';
import { PROJECT_VERSION, type PathKey, type Project, type Quat, type RotationKey, type Vec3 } from './schema';

export function pathKey(position: Vec3): PathKey {
  return { position, tangent: null, tension: 0, continuity: 0, bias: 0 };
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
  return ([[0, 0], [1.4, -40], [2.7, 35], [4, 0]] as const).map(([timeSec, bankDeg]) => {
    curve.derivative(motion.parameterAt(timeSec), tangent);
    quatFromForwardUp(aim, tangent, [0, 1, 0]);
    quatMultiply(q, aim, quatFromAxisAngle(roll, [0, 0, 1], (bankDeg * Math.PI) / 180));
    return { timeSec, q: Array.from(q, (x) => Math.round(x * 1e9) / 1e9) as Quat };
  }).map((key) => ({ ...key, q: normalized(key.q) }));
}

function normalized(q: Quat): Quat {
  const n = Math.hypot(...q);
  return q.map((x) => x / n) as Quat;
}

/** The project the editor opens with: a winding 3D path flown by a banking plane with a piecewise-sine ease. */
export function sampleProject(): Project {
  return {
    version: PROJECT_VERSION,
    name: 'Sample flight',
    fps: 24,
    path: {
      kind: 'catmull-rom',
      parameterization: 'centripetal',
      closed: false,
      keys: SAMPLE_POINTS.map(pathKey),
    },
    timing: {
      durationSec: 4,
      mode: 'preset',
      preset: { kind: 'sine-piecewise', k1: 0.2, k2: 0.8, t1: 0.25, t2: 0.75 },
      distanceKeys: [[0, 0], [0.3, 0.15], [0.7, 0.85], [1, 1]],
      velocityKeys: [[0, 0], [0.25, 1], [0.75, 1], [1, 0]],
    },
    rotation: { method: 'bezier', timing: 'keys', keys: sampleRotationKeys() },
    camera: defaultCamera(),
  };
}

/**
 * A blank project to start from: no path keys (click in a view to add them), an ease in and
 * out over 4 s, no orientation keys, the default camera.
 */
export function emptyProject(): Project {
  const sample = sampleProject();
  return {
    ...sample,
    name: 'Untitled',
    path: { ...sample.path, keys: [] },
    timing: { ...sample.timing, mode: 'preset', preset: { ...sample.timing.preset, kind: 'sine' } },
    rotation: { ...sample.rotation, keys: [] },
  };
}
