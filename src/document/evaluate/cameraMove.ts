import type { Track } from '../../engine/index';
import type { Id } from '../ids';
import type { Project } from '../schema/index';
import { evaluateProject } from './project';
import { projectAt } from './projectAt';
import { trackCurve } from './track';

/**
 * A camera's whole move as exports sample it: its pose and field of view at any time, each
 * from the camera as it is then (its keyed numbers set from their tracks: a look-at point or a
 * bank that changes over the shot), and the FOV's track where it is keyed (exported key for key).
 */
export interface CameraMove {
  readonly durationSec: number;
  positionAt(timeSec: number, out: Float64Array): Float64Array;
  orientationAt(timeSec: number, out: Float64Array): Float64Array;
  fovDegAt(timeSec: number): number;
  readonly fovTrack: Track | null;
}

/** Camera `cameraId`'s move, or null where it has none (no working path or speed). */
export function cameraMoveOf(project: Project, cameraId: Id): CameraMove | null {
  const still = evaluateProject(project).cameras[cameraId];
  if (!still?.path) return null;
  const animated = Object.values(project.tracks).filter((t) => t.target.collection === 'cameras' && t.target.recordId === cameraId);
  const fov = animated.find((t) => t.target.field === 'fovDeg');
  const fovTrack = fov ? trackCurve(fov) : null;
  const durationSec = still.path.durationSec;
  // a camera none of whose pose numbers are keyed flies one move; else the move of the camera as it is at each time
  const moving = animated.some((t) => t.target.field !== 'fovDeg');
  const pathAt = (timeSec: number) => (moving ? evaluateProject(projectAt(project, timeSec)).cameras[cameraId]?.path ?? still.path! : still.path!);
  const clamp = (t: number) => Math.min(durationSec, Math.max(0, t));
  return {
    durationSec,
    positionAt: (timeSec, out) => pathAt(clamp(timeSec)).positionAt(clamp(timeSec), out),
    orientationAt: (timeSec, out) => pathAt(clamp(timeSec)).orientationAt(clamp(timeSec), out),
    fovDegAt: (timeSec) => (fovTrack ? fovTrack.evaluate(clamp(timeSec)) : project.cameras[cameraId]!.fovDeg),
    fovTrack,
  };
}
