import { PROJECT_VERSION, type PathKey, type Project, type Vec3 } from './schema';

export function pathKey(position: Vec3): PathKey {
  return { position, tangent: null, tension: 0, continuity: 0, bias: 0 };
}

/** The project the editor opens with: a winding 3D path travelled with a piecewise-sine ease. */
export function sampleProject(): Project {
  return {
    version: PROJECT_VERSION,
    name: 'Sample flight',
    fps: 24,
    path: {
      kind: 'catmull-rom',
      parameterization: 'centripetal',
      closed: false,
      keys: ([
        [-5, 0.5, 2], [-3, 2, -1.5], [-0.5, 1, -2.5], [0.5, 2.5, 0.5], [3, 1, 2.5], [5, 0.5, -0.5],
      ] as Vec3[]).map(pathKey),
    },
    timing: {
      durationSec: 4,
      mode: 'preset',
      preset: { kind: 'sine-piecewise', k1: 0.2, k2: 0.8, t1: 0.25, t2: 0.75 },
      distanceKeys: [[0, 0], [0.3, 0.15], [0.7, 0.85], [1, 1]],
      velocityKeys: [[0, 0], [0.25, 1], [0.75, 1], [1, 0]],
    },
  };
}
