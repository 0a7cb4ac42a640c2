import { nextId, type Id } from '../ids';
import { solidResultOf, solidTargetNames } from '../evaluate/solid';
import { solidSchema, type Project, type SolidDoc, type SolidMethod, type SolidShapeDoc, type SolidSource } from '../schema/index';
import { editChecked, type CheckedEdit } from './records';

/**
 * Edits of 3D shape interpolations (solids). Every edit is checked by the schema; a refused
 * one is said in words naming the field and leaves the project as it was.
 */
export type SolidEdit = CheckedEdit;

function checked(project: Project, solid: SolidDoc): SolidEdit {
  const result = solidSchema.safeParse(solid);
  if (!result.success) {
    const issue = result.error.issues[0]!;
    const [first, index, ...rest] = issue.path;
    const where = first === 'shapes' && typeof index === 'number' ? [`shape ${index + 1}`, ...rest.map(String)].join(' ')
      : first === 'weights' && typeof index === 'number' ? `weight ${index + 1}`
      : first === 'keyTimes' && typeof index === 'number' ? `shape ${index + 1}'s key time` : issue.path.map(String).join('.') || 'solid';
    return { refusal: `${where} ${issue.message}` };
  }
  // the record itself, not zod's copy: its shapes stay the same object, and so does its memoized correspondence
  return { project: { ...project, solids: { ...project.solids, [solid.id]: solid } } };
}

const edit = (project: Project, id: Id, change: (s: SolidDoc) => SolidDoc): SolidEdit => editChecked(project, 'solids', id, 'solid', change, checked);

/**
 * The edit's result when its solid's method accepts its shapes, else the method's reason in
 * words (radial rays on the mug: no kernel point): for edits of the shapes and the method,
 * which the editor refuses rather than keep a solid it cannot show. Runs the correspondence
 * (memoized: the evaluation after it finds it done).
 */
export function withCorrespondence(result: SolidEdit, id: Id): SolidEdit {
  if ('refusal' in result) return result;
  const solid = result.project.solids[id];
  const made = solid ? solidResultOf(solid) : null;
  return made && !made.ok ? { refusal: made.refusal } : result;
}

/** A shape from `source`, its center, axis and orientation automatic. */
const freshShape = (source: SolidSource): SolidShapeDoc => ({ source, center: null, axis: null, orientation: null });

export interface NewSolid {
  name: string;
  sources: SolidSource[];
  method: SolidMethod;
  /** Key t from 0 at the start to 1 at the end (an interpolation that plays); else t stays at 1/2. */
  keyT: boolean;
}

/** Adds a solid (ids s1, s2, ...) with the rays and slices the workspace starts with; with keyT, a track keys t 0 -> 1 over the duration. */
export function addSolid(project: Project, spec: NewSolid): { project: Project; solidId: Id } {
  const solidId = nextId('s', Object.keys(project.solids));
  const solid: SolidDoc = {
    id: solidId, name: spec.name, shapes: spec.sources.map((source) => (freshShape(source))), method: spec.method,
    latitudes: 24, longitudes: 48, slices: 32, rays: 48, t: 0.5, weights: spec.sources[0] ? solidTargetNames(spec.sources[0]).map(() => 0) : [],
    keyTimes: [], temporal: 'catmull-rom',
  };
  const result = checked(project, solid);
  if ('refusal' in result) throw new Error(`addSolid: ${result.refusal}`);
  let next = result.project;
  if (spec.keyT) {
    const trackId = nextId('a', Object.keys(next.tracks));
    const key = (kid: string, timeSec: number, value: number) => ({ id: kid, timeSec, value, interpolation: 'linear' as const, handleType: 'vector' as const, inHandle: null, outHandle: null });
    next = { ...next, tracks: { ...next.tracks, [trackId]: { id: trackId, target: { collection: 'solids', recordId: solidId, field: 't' }, keys: [key('a1', 0, 0), key('a2', next.durationSec, 1)] } } };
  }
  return { project: next, solidId };
}

/**
 * The solid with `shapes` and `keyTimes` in place of its own: a first shape of another source
 * brings its blend-shape targets, one weight each at 0, and the tracks of weights it no longer
 * has go; a first shape of the same source keeps the weights and their tracks.
 */
function withShapes(project: Project, id: Id, shapes: SolidShapeDoc[], keyTimes: Array<number | null>): SolidEdit {
  const solid = project.solids[id];
  if (!solid) return { refusal: `there is no solid "${id}"` };
  const sameFirst = solid.shapes[0]?.source === shapes[0]?.source;
  const weights = sameFirst ? solid.weights : shapes[0] ? solidTargetNames(shapes[0].source).map(() => 0) : [];
  const result = edit(project, id, (s) => ({ ...s, shapes, weights, keyTimes }));
  if ('refusal' in result || sameFirst) return result;
  const tracks = Object.fromEntries(Object.entries(result.project.tracks).filter(([, t]) => {
    const w = /^weights\.(\d+)$/.exec(t.target.field);
    return !(t.target.collection === 'solids' && t.target.recordId === id && w && Number(w[1]) >= weights.length);
  }));
  return { project: { ...result.project, tracks } };
}

/** Shape k from `source` (its center and axis automatic again; k = the count appends one, see addSolidShape). */
export function setSolidShape(project: Project, id: Id, k: number, source: SolidSource): SolidEdit {
  const solid = project.solids[id];
  if (!solid) return { refusal: `there is no solid "${id}"` };
  if (!Number.isInteger(k) || k < 0 || k > solid.shapes.length) return { refusal: `shape ${k + 1} is not there (the solid has ${solid.shapes.length})` };
  if (k === solid.shapes.length) return addSolidShape(project, id, source);
  const shapes = solid.shapes.slice();
  shapes[k] = freshShape(source);
  return withShapes(project, id, shapes, solid.keyTimes);
}

/**
 * A shape appended from `source`, the last key; every key time automatic again (even along t:
 * a set time of the old last key would otherwise sit where the new one goes).
 */
export function addSolidShape(project: Project, id: Id, source: SolidSource): SolidEdit {
  const solid = project.solids[id];
  if (!solid) return { refusal: `there is no solid "${id}"` };
  return withShapes(project, id, [...solid.shapes, freshShape(source)], []);
}

/** Removes shape k and its key time (a solid keeps at least one; the method may then refuse). */
export function removeSolidShape(project: Project, id: Id, k: number): SolidEdit {
  const solid = project.solids[id];
  if (!solid) return { refusal: `there is no solid "${id}"` };
  if (!Number.isInteger(k) || k < 0 || k >= solid.shapes.length) return { refusal: `shape ${k + 1} is not there (the solid has ${solid.shapes.length})` };
  return withShapes(project, id, solid.shapes.filter((_, j) => j !== k), solid.keyTimes.filter((_, j) => j !== k));
}

/** Removes the last shape (removeSolidShape). */
export function removeLastSolidShape(project: Project, id: Id): SolidEdit {
  const solid = project.solids[id];
  return removeSolidShape(project, id, solid ? solid.shapes.length - 1 : 0);
}

/** Shape k moved to place `to` in the sequence; the key times stay with the places (the k-th key is at the k-th time). */
export function moveSolidShape(project: Project, id: Id, k: number, to: number): SolidEdit {
  const solid = project.solids[id];
  if (!solid) return { refusal: `there is no solid "${id}"` };
  const n = solid.shapes.length;
  if (!Number.isInteger(k) || k < 0 || k >= n) return { refusal: `shape ${k + 1} is not there (the solid has ${n})` };
  if (!Number.isInteger(to) || to < 0 || to >= n) return { refusal: `place ${to + 1} is not in the sequence (1 to ${n})` };
  const shapes = solid.shapes.slice();
  shapes.splice(to, 0, ...shapes.splice(k, 1));
  return withShapes(project, id, shapes, solid.keyTimes);
}

/** Shape k's key time along t (null: automatic); refused in words when out of [0, 1] or out of order. */
export function setSolidKeyTime(project: Project, id: Id, k: number, time: number | null): SolidEdit {
  const solid = project.solids[id];
  if (!solid) return { refusal: `there is no solid "${id}"` };
  if (!Number.isInteger(k) || k < 0 || k >= solid.shapes.length) return { refusal: `shape ${k + 1} is not there (the solid has ${solid.shapes.length})` };
  const keyTimes = Array.from({ length: Math.max(solid.keyTimes.length, k + 1) }, (_, j) => (j === k ? time : solid.keyTimes[j] ?? null));
  // trailing automatic entries say nothing: dropped, so all-automatic is [] as a new solid's
  while (keyTimes.length > 0 && keyTimes[keyTimes.length - 1] === null) keyTimes.pop();
  return edit(project, id, (s) => ({ ...s, keyTimes }));
}

/** Shape k's own fields changed (its center, axis, orientation): a new shapes list, so the correspondence is made again. */
function setShapeFields(project: Project, id: Id, k: number, change: Partial<Omit<SolidShapeDoc, 'source'>>): SolidEdit {
  const solid = project.solids[id];
  if (!solid) return { refusal: `there is no solid "${id}"` };
  if (!Number.isInteger(k) || k < 0 || k >= solid.shapes.length) return { refusal: `shape ${k + 1} is not there (the solid has ${solid.shapes.length})` };
  return edit(project, id, (s) => ({ ...s, shapes: s.shapes.map((shape, j) => (j === k ? { ...shape, ...change } : shape)) }));
}

/**
 * Shape k's center for radial rays and the sphere merge (null: automatic, the sample's or a
 * kernel point found). The schema checks the numbers; a center from which the shape is not
 * star-shaped is the method's refusal (withCorrespondence), naming the ray.
 */
export function setSolidCenter(project: Project, id: Id, k: number, center: [number, number, number] | null): SolidEdit {
  return setShapeFields(project, id, k, { center });
}

/**
 * Shape k's axis for axial slices, its start and end (null: automatic, the sample's polyline or
 * a vertical one through the middle), and its orientation vector (null: the default direction;
 * left out: as it was). A slice that is not star-shaped from its axis point is the method's refusal.
 */
export function setSolidAxis(project: Project, id: Id, k: number, axis: Array<[number, number, number]> | null,
  orientation?: [number, number, number] | null): SolidEdit {
  if (axis && axis.length >= 2 && axis.every((p, i) => i === 0 || p.every((x, d) => x === axis[i - 1]![d]))) {
    return { refusal: `shape ${k + 1} axis must not start where it ends` };
  }
  return setShapeFields(project, id, k, orientation === undefined ? { axis } : { axis, orientation });
}

/** The method that gives the shapes one topology. */
export function setSolidMethod(project: Project, id: Id, method: SolidMethod): SolidEdit {
  return edit(project, id, (s) => (s.method === method ? s : { ...s, method }));
}

/** Rays, slices, t, the curve through the keys, the name; refused in words when out of range. */
export function setSolidOptions(project: Project, id: Id, change: Partial<Pick<SolidDoc, 'latitudes' | 'longitudes' | 'slices' | 'rays' | 't' | 'temporal' | 'name'>>): SolidEdit {
  return edit(project, id, (s) => ({ ...s, ...change }));
}

/** Weight i of the first shape's blend-shape targets. */
export function setSolidWeight(project: Project, id: Id, i: number, value: number): SolidEdit {
  const solid = project.solids[id];
  if (solid && !(Number.isInteger(i) && i >= 0 && i < solid.weights.length)) return { refusal: `weight ${i + 1} is not there (the first shape has ${solid.weights.length} blend-shape targets)` };
  return edit(project, id, (s) => ({ ...s, weights: s.weights.map((w, j) => (j === i ? value : w)) }));
}

/**
 * The edit `before` -> `after` of solid `id` replayed on `current`, the project as it is now:
 * for an edit whose correspondence a worker made while the user went on (t, a weight, a key
 * typed meanwhile). Only the solid's fields the edit changed are taken from `after`, and only
 * the tracks it removed go; everything else is `current`'s. Null when the solid is no longer
 * in `current` (the job then has nothing to apply to).
 */
export function replaySolidEdit(current: Project, before: Project, after: Project, id: Id): Project | null {
  const now = current.solids[id], was = before.solids[id], made = after.solids[id];
  if (!now || !was || !made) return null;
  const changed = (Object.keys(made) as Array<keyof SolidDoc>).filter((key) => made[key] !== was[key]);
  if (changed.length === 0) return current;
  const solid = { ...now, ...Object.fromEntries(changed.map((key) => [key, made[key]])) } as SolidDoc;
  const dropped = Object.keys(before.tracks).filter((tid) => !after.tracks[tid] && current.tracks[tid]);
  const tracks = dropped.length === 0 ? current.tracks : Object.fromEntries(Object.entries(current.tracks).filter(([tid]) => !dropped.includes(tid)));
  return { ...current, solids: { ...current.solids, [id]: solid }, tracks };
}
