import type { Id } from '../ids';
import type { Project } from '../schema/index';
import { evaluateCamera, type EvaluatedCamera } from './camera';
import { evaluateMesh, type EvaluatedMesh } from './mesh';
import { evaluateObject, type EvaluatedObject } from './object';
import { evaluatePath, type EvaluatedPath } from './path';
import { projectAt } from './projectAt';

/** What one object looks like at one time. */
export interface ObjectSample {
  readonly position: [number, number, number] | null;
  readonly orientation: [number, number, number, number] | null;
}
/** What one camera sees from at one time: its world matrix (column-major, as gluLookAt builds it). */
export interface CameraSample {
  readonly pose: number[] | null;
}

/**
 * The project as the engine sees it: every path built and measured, every object's motion
 * and orientation, every camera's move; React-free, so it runs in Node, a worker or a test.
 * Evaluating again after an edit recomputes only what depends on the records it changed.
 */
export interface EvaluatedProject {
  readonly project: Project;
  readonly paths: Readonly<Record<Id, EvaluatedPath>>;
  readonly objects: Readonly<Record<Id, EvaluatedObject>>;
  readonly cameras: Readonly<Record<Id, EvaluatedCamera>>;
  /** Every mesh with its deformer stack (deformedAt(timeSec) gives its vertices then). */
  readonly meshes: Readonly<Record<Id, EvaluatedMesh>>;
  /** Every object and camera at timeSec (clamped to [0, durationSec]), as plain arrays; animated paths and cameras as they are then. */
  sampleAt(timeSec: number): { objects: Record<Id, ObjectSample>; cameras: Record<Id, CameraSample> };
}

const cache = new WeakMap<Project, EvaluatedProject>();

/** Evaluates `project` (see EvaluatedProject); the same project gives the same object. */
export function evaluateProject(project: Project): EvaluatedProject {
  const cached = cache.get(project);
  if (cached) return cached;
  const paths: Record<Id, EvaluatedPath> = {};
  for (const [id, path] of Object.entries(project.paths)) paths[id] = evaluatePath(path);
  const objects: Record<Id, EvaluatedObject> = {};
  for (const [id, object] of Object.entries(project.objects)) {
    objects[id] = evaluateObject(object, object.pathId === null ? null : project.paths[object.pathId] ?? null, project.durationSec);
  }
  const cameras: Record<Id, EvaluatedCamera> = {};
  for (const [id, camera] of Object.entries(project.cameras)) cameras[id] = evaluateCamera(camera, objects[camera.rides] ?? null, project.fps);
  const meshes: Record<Id, EvaluatedMesh> = {};
  for (const [id, mesh] of Object.entries(project.meshes)) meshes[id] = evaluateMesh(project, mesh);
  const evaluated: EvaluatedProject = {
    project, paths, objects, cameras, meshes,
    sampleAt(timeSec) {
      const t = Math.min(project.durationSec, Math.max(0, timeSec));
      const then = projectAt(project, t);
      if (then !== project) return evaluateProject(then).sampleAt(t);
      const objectSamples: Record<Id, ObjectSample> = {};
      for (const [id, object] of Object.entries(objects)) {
        const position = object.positionAt(t);
        const orientation = object.orientationAt(t);
        objectSamples[id] = {
          position: position ? [position[0]!, position[1]!, position[2]!] : null,
          orientation: orientation ? [orientation[0]!, orientation[1]!, orientation[2]!, orientation[3]!] : null,
        };
      }
      const cameraSamples: Record<Id, CameraSample> = {};
      for (const [id, camera] of Object.entries(cameras)) {
        cameraSamples[id] = { pose: camera.path ? Array.from(camera.path.poseAt(Math.min(camera.path.durationSec, t), new Float64Array(16))) : null };
      }
      return { objects: objectSamples, cameras: cameraSamples };
    },
  };
  cache.set(project, evaluated);
  return evaluated;
}
