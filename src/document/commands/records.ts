import type { Id } from '../ids';
import type { CameraDoc, DeformerDoc, MeshDoc, MorphDoc, ObjectDoc, PathDoc, Project, ShapeDoc, SolidDoc, StrokeDoc, TrackDoc } from '../schema/index';

/**
 * Edits of the project are pure functions returning a new project that shares every part
 * they did not change (so the history's diff is small and undo is exact). They name records
 * and keys by id; an id that is not there leaves the project as it was (the same object),
 * so a stale selection can never edit the wrong key.
 */
type Collections = { objects: ObjectDoc; paths: PathDoc; cameras: CameraDoc; meshes: MeshDoc; deformers: DeformerDoc; tracks: TrackDoc; strokes: StrokeDoc; shapes: ShapeDoc; morphs: MorphDoc; solids: SolidDoc };

export function updateRecord<C extends keyof Collections>(project: Project, collection: C, id: Id, edit: (record: Collections[C]) => Collections[C]): Project {
  const records = project[collection] as Record<Id, Collections[C]>;
  const record = records[id];
  if (!record) return project;
  const next = edit(record);
  return next === record ? project : { ...project, [collection]: { ...records, [id]: next } };
}

/** An edit a record's own checks may refuse: the new project, or why not in words. */
export type CheckedEdit = { project: Project } | { refusal: string };

/** The project after a checked edit, or as it was when the edit was refused (for drags, where a refused step is simply not taken). */
export const orKeep = (project: Project, result: CheckedEdit): Project => ('project' in result ? result.project : project);

/**
 * Record `id` of `collection` changed by `change`, then put back through `check` (the
 * family's schema and refusals); the same project when `change` returns the record, a
 * refusal naming it (`there is no <noun> "id"`) when it is not there.
 */
export function editChecked<C extends keyof Collections>(project: Project, collection: C, id: Id, noun: string,
  change: (record: Collections[C]) => Collections[C], check: (project: Project, record: Collections[C]) => CheckedEdit): CheckedEdit {
  const record = (project[collection] as Record<Id, Collections[C]>)[id];
  if (!record) return { refusal: `there is no ${noun} "${id}"` };
  const next = change(record);
  return next === record ? { project } : check(project, next);
}

/** The list with the item of id `id` replaced by edit(item); the same list when it is not there. */
export function updateItem<T extends { id: Id }>(list: readonly T[], id: Id, edit: (item: T) => T): T[] {
  const index = list.findIndex((item) => item.id === id);
  if (index < 0) return list as T[];
  const next = list.slice();
  next[index] = edit(list[index]!);
  return next;
}

/** The index of the item of id `id`, or -1. */
export function indexOfId(list: readonly { id: Id }[], id: Id | null | undefined): number {
  return id == null ? -1 : list.findIndex((item) => item.id === id);
}
