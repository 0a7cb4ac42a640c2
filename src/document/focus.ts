import type { Id } from './ids';
import type { Project } from './schema/index';

/**
 * The records the path workspace edits: the first plane, the path it flies and the camera
 * riding it. Panels and preview layers edit these by id; a project without one gives null.
 */
export interface Focus {
  readonly objectId: Id | null;
  readonly pathId: Id | null;
  readonly cameraId: Id | null;
}

export function focusOf(project: Project): Focus {
  const object = Object.values(project.objects).find((o) => o.kind === 'plane') ?? null;
  const camera = object ? Object.values(project.cameras).find((c) => c.rides === object.id) ?? null : null;
  return { objectId: object?.id ?? null, pathId: object?.pathId ?? null, cameraId: camera?.id ?? null };
}

/** The mesh the deform workspace edits: the first mesh of the project, or null. */
export function meshFocusOf(project: Project): Id | null {
  return Object.keys(project.meshes)[0] ?? null;
}
