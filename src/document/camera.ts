import type { CameraDoc } from './schema';

/**
 * The camera a project starts with: rotation-minimizing frames (they never flip), looking
 * along the path, head up from +y, no banking, a 50-degree lens.
 */
export function defaultCamera(): CameraDoc {
  return {
    orientation: 'rotation-minimizing',
    lookAt: { kind: 'along-path', point: [0, 0, 0], distance: 3, path: [[-4, 0, -3], [0, 1, -4], [4, 0, -3]] },
    up: [0, 1, 0],
    bank: { scale: 0, limitDeg: 30, smoothing: 1 },
    fovDeg: 50,
  };
}
