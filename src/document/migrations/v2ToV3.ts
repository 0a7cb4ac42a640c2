/**
 * 3 added the camera flying the path; a version-2 project gets the camera version 3 opened
 * with (written out here, not taken from today's defaults, so this step never changes).
 */
export function v2ToV3(project: Record<string, unknown>): Record<string, unknown> {
  return {
    ...project,
    camera: {
      orientation: 'rotation-minimizing',
      lookAt: { kind: 'along-path', point: [0, 0, 0], distance: 3, path: [[-4, 0, -3], [0, 1, -4], [4, 0, -3]] },
      up: [0, 1, 0],
      bank: { scale: 0, limitDeg: 30, smoothing: 1 },
      fovDeg: 50,
    },
  };
}
