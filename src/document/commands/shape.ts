import { nextId, type Id } from '../ids';
import { shapeSchema, type Project, type ShapeDoc } from '../schema/index';
import { updateRecord } from './records';

/** Two shape keys closer than this (seconds) are one: drawing again there replaces the outline. */
export const SHAPE_KEY_MERGE_SEC = 1e-6;

export type ShapeResult = { project: Project } | { refusal: string };

function checked(project: Project, shape: ShapeDoc): ShapeResult {
  const result = shapeSchema.safeParse(shape);
  if (!result.success) {
    const issue = result.error.issues[0]!;
    // named as the panel names it: key 2's time, key 3's outline
    const [list, index, field] = issue.path;
    const where = list === 'keys' && typeof index === 'number' ? `key ${index + 1}'s ${field === 'timeSec' ? 'time' : 'outline'}` : issue.path.map(String).join('.') || 'shape';
    return { refusal: `${where} ${issue.message}` };
  }
  return { project: { ...project, shapes: { ...project.shapes, [shape.id]: result.data } } };
}

/** A new shape with no keys yet; returns its id (h1, h2, ...). */
export function addShape(project: Project, name: string, closed = true): { project: Project; shapeId: Id } {
  const shapeId = nextId('h', Object.keys(project.shapes));
  return { project: { ...project, shapes: { ...project.shapes, [shapeId]: { id: shapeId, name, closed, temporal: 'linear', keys: [] } } }, shapeId };
}

/**
 * Keys the outline `points` (2 numbers a point, as drawn) at `timeSec`: a key already there
 * takes the new outline, else one is added in time order. Refused in words (a point that is
 * not a number, fewer than 3 points), the project kept.
 */
export function keyOutline(project: Project, shapeId: Id, timeSec: number, points: readonly number[]): ShapeResult {
  const shape = project.shapes[shapeId];
  if (!shape) return { refusal: `there is no shape "${shapeId}"` };
  if (!(timeSec >= 0)) return { refusal: 'the time must not be negative' };
  const round = (x: number) => Math.round(x * 1e5) / 1e5;
  const same = shape.keys.find((k) => Math.abs(k.timeSec - timeSec) <= SHAPE_KEY_MERGE_SEC);
  const key = { id: same?.id ?? nextId('k', shape.keys.map((k) => k.id)), timeSec: same?.timeSec ?? timeSec, points: points.map(round) };
  const keys = [...shape.keys.filter((k) => k !== same), key].sort((a, b) => a.timeSec - b.timeSec);
  return checked(project, { ...shape, keys });
}

/** Removes a key of a shape. */
export function removeShapeKey(project: Project, shapeId: Id, keyId: Id): Project {
  return updateRecord(project, 'shapes', shapeId, (s) => (s.keys.some((k) => k.id === keyId) ? { ...s, keys: s.keys.filter((k) => k.id !== keyId) } : s));
}

/** Moves a shape key to `timeSec` (typed), refused where it would not stay between its neighbours. */
export function setShapeKeyTime(project: Project, shapeId: Id, keyId: Id, timeSec: number): ShapeResult {
  const shape = project.shapes[shapeId];
  if (!shape) return { refusal: `there is no shape "${shapeId}"` };
  return checked(project, { ...shape, keys: shape.keys.map((k) => (k.id === keyId ? { ...k, timeSec } : k)) });
}

/** How the outlines move between keys, and whether they close. */
export function setShapeOptions(project: Project, shapeId: Id, change: Partial<Pick<ShapeDoc, 'temporal' | 'closed' | 'name'>>): Project {
  return updateRecord(project, 'shapes', shapeId, (s) => ({ ...s, ...change }));
}
