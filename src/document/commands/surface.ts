import { fitPathKeys, quatFromForwardUp, type FitPathKeysOptions, type PathFitKind } from '../../engine/index';
import { idsFor, type Id } from '../ids';
import { pathKey } from '../sample';
import type { PathDoc, Project, Quat, RotationKey, Vec3 } from '../schema/index';
import { evaluateObject } from '../evaluate/object';
import { keyParameter } from '../evaluate/path';
import { surfaceNormalAt, surfaceOf } from '../evaluate/surface';
import { ROTATION_KEY_MERGE_SEC } from './rotation';

/** The path kinds whose fitted keys the document keeps exactly (fitPathKeys makes them; a Bezier key here has one tangent, the fit's handles two). */
const KEPT_KINDS: readonly PathFitKind[] = ['polyline', 'catmull-rom', 'kochanek-bartels'];

export interface RideSurfaceOptions {
  readonly objectId: Id;
  /** The mesh the points lie on (its rest shape: see surfaceOf). */
  readonly meshId: Id;
  /** The path on the surface, flat xyz (a surfacePath or downhillPath result). */
  readonly points: ArrayLike<number>;
  /** The largest distance allowed from a point to the fitted path, in world units; > 0. */
  readonly toleranceM: number;
  /** How far above the surface the object rides, along the surface normal (default 0: on it). */
  readonly liftM?: number;
}

export interface RideSurfaceResult {
  readonly project: Project;
  readonly kind: PathFitKind;
  readonly keyCount: number;
  readonly rotationKeyCount: number;
  /** The fit's largest distance from a (lifted) point to the path; <= toleranceM. */
  readonly maxErrorM: number;
}

/**
 * Makes `points` (a path on mesh `meshId`) object `objectId`'s motion path, riding the surface:
 * the points lifted liftM along the surface normal, fitted to a few keys within toleranceM
 * (fitPathKeys, of the path's kind when the document keeps that kind's fit exactly, else
 * Catmull-Rom with the path's spacing), the path's keys replaced by them (open), and the
 * orientation keys replaced by one at each key's time (when the motion's distance reaches
 * the key) with the nose along the path's tangent and the head up along the surface normal
 * under the key (quatFromForwardUp: up made perpendicular to the nose). The object's timing is
 * kept, so its speed control carries it along the new path. Refused in words, the project
 * untouched: no such object, path or mesh, too few or bad points, a bad tolerance or lift, a
 * fit or a motion the engine refuses.
 */
export function rideSurfacePath(project: Project, options: RideSurfaceOptions): RideSurfaceResult | { refusal: string } {
  const object = project.objects[options.objectId];
  if (!object) return { refusal: `there is no object ${options.objectId} to ride the path` };
  const path = object.pathId ? project.paths[object.pathId] : undefined;
  if (!path) return { refusal: `${object.name} has no motion path to replace` };
  const mesh = project.meshes[options.meshId];
  if (!mesh) return { refusal: `there is no surface ${options.meshId} under the path` };
  const p = options.points;
  if (!p || p.length % 3 !== 0 || p.length < 6) return { refusal: 'the path on the surface needs at least two points (3 numbers each)' };
  for (let i = 0; i < p.length; i++) if (!Number.isFinite(p[i])) return { refusal: `point ${Math.floor(i / 3) + 1} of the path is not a finite position` };
  if (!(Number.isFinite(options.toleranceM) && options.toleranceM > 0)) return { refusal: `the tolerance must be a distance above 0 (got ${options.toleranceM})` };
  const liftM = options.liftM ?? 0;
  if (!(Number.isFinite(liftM) && liftM >= 0)) return { refusal: `the height above the surface must be 0 or more (got ${liftM})` };

  // the points lifted along the surface normal under each, and those normals kept for the keys' up
  const surface = surfaceOf(mesh.source);
  const count = p.length / 3;
  const normals: Float64Array[] = [];
  const lifted: Vec3[] = [];
  for (let i = 0; i < count; i++) {
    const n = surfaceNormalAt(surface, [p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!]);
    normals.push(n);
    lifted.push([p[3 * i]! + liftM * n[0]!, p[3 * i + 1]! + liftM * n[1]!, p[3 * i + 2]! + liftM * n[2]!]);
  }

  const kind: PathFitKind = KEPT_KINDS.includes(path.kind as PathFitKind) ? (path.kind as PathFitKind) : 'catmull-rom';
  const fitOptions: FitPathKeysOptions = { kind, tolerance: options.toleranceM, parameterization: path.parameterization };
  let fit;
  try {
    fit = fitPathKeys(lifted, fitOptions);
  } catch (error) {
    if ((error as Error).name !== 'InvalidInputError') throw error;
    return { refusal: `the path could not be fitted with keys: ${(error as Error).message}` };
  }
  const ids = idsFor('k', fit.keys.length);
  const newPath: PathDoc = {
    ...path, kind, closed: false,
    keys: fit.keys.map((key, j) => pathKey(ids[j]!, [round(key[0]!), round(key[1]!), round(key[2]!)])),
  };

  // the time the object reaches each key: its motion's distance there, found by bisection (distance never falls over time)
  const evaluated = evaluateObject(object, newPath, project.durationSec);
  const motion = evaluated.motion.motion, curve = evaluated.path?.curve;
  if (!motion || !curve) return { refusal: `${object.name} cannot move along the fitted path: ${evaluated.path?.error?.message ?? evaluated.motion.easeError?.message ?? 'its speed control gives no motion'}` };
  const forward = new Float64Array(3), q = new Float64Array(4);
  const keys: Array<Omit<RotationKey, 'id'>> = [];
  newPath.keys.forEach((_, j) => {
    const u = keyParameter(newPath, j);
    const timeSec = timeAtDistance(motion.distanceAt, motion.parameterization.distanceAt(u), project.durationSec);
    if (keys.length > 0 && timeSec - keys[keys.length - 1]!.timeSec < ROTATION_KEY_MERGE_SEC) return;
    curve.derivative(u, forward);
    try {
      quatFromForwardUp(q, forward, normals[fit.sampleIndices[j]!]!);
    } catch (error) {
      // nose along the normal (never on a surface path) or standing still: no key there
      if ((error as Error).name === 'InvalidInputError') return;
      throw error;
    }
    keys.push({ timeSec: round(timeSec), q: Array.from(q, round) as Quat, euler: null });
  });
  const rotationIds = idsFor('r', keys.length);
  const rotationKeys: RotationKey[] = keys.map((k, i) => ({ ...k, id: rotationIds[i]!, q: unit(k.q) }));
  const next: Project = {
    ...project,
    paths: { ...project.paths, [path.id]: newPath },
    objects: { ...project.objects, [object.id]: { ...object, rotation: { ...object.rotation, timing: 'keys', keys: rotationKeys } } },
  };
  return { project: next, kind, keyCount: newPath.keys.length, rotationKeyCount: rotationKeys.length, maxErrorM: fit.maxError };
}

/** The earliest time in [0, durationSec] at which distanceAt reaches `distance` (to 1e-9 s), distanceAt non-decreasing. */
function timeAtDistance(distanceAt: (timeSec: number) => number, distance: number, durationSec: number): number {
  let low = 0, high = durationSec;
  if (distanceAt(low) >= distance) return low;
  for (let step = 0; step < 60 && high - low > 1e-9; step++) {
    const mid = (low + high) / 2;
    if (distanceAt(mid) >= distance) high = mid; else low = mid;
  }
  return high;
}

/** To 1e-9: what the file keeps (as the sample's keys are). */
const round = (x: number): number => Math.round(x * 1e9) / 1e9;

function unit(q: Quat): Quat {
  const n = Math.hypot(...q);
  return q.map((x) => x / n) as Quat;
}
