import { nextId, type Id } from '../ids';
import { fieldValue, withFieldValues } from '../schema/fields';
import { morphSchema, type MorphDoc, type Project, type TrackDoc, type TrackKeyDoc } from '../schema/index';
import { morphAt } from '../evaluate/morph';
import { clampMorphGridPoint, moveMorphGridPoint, moveMorphLineEnd } from './morph';
import { TRACK_KEY_MERGE_SEC } from './track';

/**
 * Grid sequences (the chapter's "Morphing": "By specifying grid sequences for both the source
 * and the destination images, animations can be generated"): a morph's grids, or its feature
 * lines, keyed as a whole at several times, so that the warp at any time follows the curve
 * through the keyed grids. The keys are the project's keyframe tracks, one a number (the
 * `gridA.12` of a point's x, the `lines.l2.b.0.1` of a line end's y), all keyed at the same
 * times: 'auto' handles at the inner keys, Catmull-Rom's slope (v_next - v_prev) / (t_next -
 * t_prev), and 'vector' ones at the first and last, the chord to the neighbouring key, which is
 * Catmull-Rom's slope with the end key reflected (2 P_0 - P_1); every handle a third of its
 * interval long. So between evenly spaced keys each number runs on the uniform Catmull-Rom
 * curve through its keyed values, exactly as the engine's gridAtTime has it (two keys: the
 * straight line). A border coordinate that cannot move (x on the left
 * and right border, y on the top and bottom) is not keyed, so it stays exactly on the border.
 * morphAt (evaluate/morph.ts) applies the tracks as it does t's.
 */

/** What is keyed as a whole: both grids, or every line pair's both lines. */
export type MorphFeatures = 'grid' | 'lines';

/** The numbers of `features` that a key holds: the fields of the grid points' free coordinates or of every line end. */
export function morphFeatureFields(m: MorphDoc, features: MorphFeatures): string[] {
  const out: string[] = [];
  if (features === 'lines') {
    for (const l of m.lines) for (const side of ['a', 'b']) for (const end of [0, 1]) for (const c of [0, 1]) out.push(`lines.${l.id}.${side}.${end}.${c}`);
    return out;
  }
  for (const name of ['gridA', 'gridB']) {
    for (let j = 0; j <= m.rows; j++) {
      for (let i = 0; i <= m.cols; i++) {
        const k = 2 * (j * (m.cols + 1) + i);
        if (i > 0 && i < m.cols) out.push(`${name}.${k}`);
        if (j > 0 && j < m.rows) out.push(`${name}.${k + 1}`);
      }
    }
  }
  return out;
}

const isFeatureField = (field: string, features: MorphFeatures) => (features === 'grid' ? /^grid[AB]\./.test(field) : field.startsWith('lines.'));

/** The tracks of a morph's grids or lines. */
export function morphFeatureTracks(project: Project, morphId: Id, features: MorphFeatures): TrackDoc[] {
  return Object.values(project.tracks).filter((t) => t.target.collection === 'morphs' && t.target.recordId === morphId && isFeatureField(t.target.field, features));
}

/** The times (seconds, in order) at which a morph's grids or lines are keyed. */
export function morphFeatureKeyTimes(project: Project, morphId: Id, features: MorphFeatures): number[] {
  const times: number[] = [];
  for (const track of morphFeatureTracks(project, morphId, features)) {
    for (const key of track.keys) if (!times.some((t) => Math.abs(t - key.timeSec) <= TRACK_KEY_MERGE_SEC)) times.push(key.timeSec);
  }
  return times.sort((a, b) => a - b);
}

const autoKey = (id: Id, timeSec: number, value: number): TrackKeyDoc => ({ id, timeSec, value, interpolation: 'bezier', handleType: 'auto', inHandle: null, outHandle: null });

/** A sequence's keys with their handles as the module's comment has them: 'vector' at the ends, 'auto' between. */
function sequenceHandles(keys: TrackKeyDoc[]): TrackKeyDoc[] {
  return keys.map((k, n) => {
    const handleType = n === 0 || n === keys.length - 1 ? 'vector' : 'auto';
    return k.handleType === handleType && k.interpolation === 'bezier' ? k : { ...k, handleType, interpolation: 'bezier', inHandle: null, outHandle: null };
  });
}

/**
 * Keys the morph's grids or lines as a whole at `timeSec`: every number of morphFeatureFields
 * with its value then (the tracks applied), a key changed where one is there, else added in
 * time order; `values` overrides some of them (a drag's new point). The record's own fields
 * get the values too (what stays when the keys are taken away).
 */
export function keyMorphFeatures(project: Project, morphId: Id, features: MorphFeatures, timeSec: number, values: ReadonlyMap<string, number> = new Map()): Project {
  const m = project.morphs[morphId];
  if (!m || !(timeSec >= 0) || !Number.isFinite(timeSec)) return project;
  const now = morphAt(project, m, timeSec);
  const fields = morphFeatureFields(m, features);
  const byField = new Map(morphFeatureTracks(project, morphId, features).map((t) => [t.target.field, t]));
  const tracks = { ...project.tracks };
  const changes: Array<[string, number]> = [];
  let trackIds = Object.keys(tracks), changed = false;
  for (const field of fields) {
    const value = values.get(field) ?? fieldValue(now, field)!;
    changes.push([field, value]);
    const track = byField.get(field);
    if (!track) {
      const id = nextId('a', trackIds);
      trackIds = [...trackIds, id];
      tracks[id] = { id, target: { collection: 'morphs', recordId: morphId, field }, keys: sequenceHandles([autoKey('a1', timeSec, value)]) };
      changed = true;
      continue;
    }
    const at = track.keys.findIndex((k) => Math.abs(k.timeSec - timeSec) <= TRACK_KEY_MERGE_SEC);
    if (at >= 0 && track.keys[at]!.value === value) continue;
    changed = true;
    const keys = at >= 0 ? track.keys.map((k, n) => (n === at ? { ...k, value } : k))
      : [...track.keys, autoKey(nextId('a', track.keys), timeSec, value)].sort((a, b) => a.timeSec - b.timeSec);
    tracks[track.id] = { ...track, keys: sequenceHandles(keys) };
  }
  // the keyed grid must be one the warp takes (a curve between keys can cross a point over its neighbour: not keyed then)
  const next = withFieldValues(m, changes);
  if (!changed || !morphSchema.safeParse(next).success) return project;
  return { ...project, tracks, morphs: { ...project.morphs, [morphId]: next } };
}

/**
 * Takes the morph's grid or line keys at `timeSec` away. A track left without keys goes and
 * its number keeps the value it had there, so the grid looks as it did at that time.
 */
export function unkeyMorphFeatures(project: Project, morphId: Id, features: MorphFeatures, timeSec: number): Project {
  const m = project.morphs[morphId];
  if (!m) return project;
  const tracks = { ...project.tracks }, kept: Array<[string, number]> = [];
  for (const track of morphFeatureTracks(project, morphId, features)) {
    const keys = track.keys.filter((k) => Math.abs(k.timeSec - timeSec) > TRACK_KEY_MERGE_SEC);
    if (keys.length === track.keys.length) continue;
    if (keys.length > 0) { tracks[track.id] = { ...track, keys: sequenceHandles(keys) }; continue; }
    delete tracks[track.id];
    kept.push([track.target.field, track.keys[0]!.value]);
  }
  return { ...project, tracks, morphs: { ...project.morphs, [morphId]: withFieldValues(m, kept) } };
}

/** Stops animating the grids or the lines: their tracks go, the numbers keep their values at `timeSec`. */
export function stopAnimatingMorphFeatures(project: Project, morphId: Id, features: MorphFeatures, timeSec: number): Project {
  const m = project.morphs[morphId];
  const gone = morphFeatureTracks(project, morphId, features);
  if (!m || gone.length === 0) return project;
  const now = morphAt(project, m, timeSec), tracks = { ...project.tracks }, kept: Array<[string, number]> = [];
  for (const t of gone) {
    delete tracks[t.id];
    const value = fieldValue(now, t.target.field);
    if (value !== undefined) kept.push([t.target.field, value]);
  }
  return { ...project, tracks, morphs: { ...project.morphs, [morphId]: withFieldValues(m, kept) } };
}

/**
 * Grid point (i, j) of `side` moved towards (x, y) at `timeSec`: as moveMorphGridPoint (along
 * its border, inside its neighbours as they are then); where the grids are keyed, the move
 * is keyed there, the whole grid with it (a new key of the sequence if there was none then).
 */
export function moveMorphGridPointAt(project: Project, morphId: Id, side: 'a' | 'b', i: number, j: number, x: number, y: number, timeSec: number): Project {
  const m = project.morphs[morphId];
  if (!m || morphFeatureTracks(project, morphId, 'grid').length === 0) return moveMorphGridPoint(project, morphId, side, i, j, x, y);
  const now = morphAt(project, m, timeSec), name = side === 'a' ? 'gridA' : 'gridB';
  const moved = clampMorphGridPoint(now, side, i, j, x, y);
  if (!moved) return project;
  const k = 2 * (j * (m.cols + 1) + i);
  return keyMorphFeatures(project, morphId, 'grid', timeSec, new Map([[`${name}.${k}`, moved[0]], [`${name}.${k + 1}`, moved[1]]]));
}

/** A line end moved at `timeSec`: as moveMorphLineEnd; where the lines are keyed, keyed there with every line. */
export function moveMorphLineEndAt(project: Project, morphId: Id, lineId: Id, side: 'a' | 'b', end: 0 | 1, point: readonly [number, number], timeSec: number): Project {
  const m = project.morphs[morphId];
  const keyed = m ? morphFeatureTracks(project, morphId, 'lines').filter((t) => t.target.field.startsWith(`lines.${lineId}.`)) : [];
  if (!m || keyed.length === 0) return moveMorphLineEnd(project, morphId, lineId, side, end, point);
  const now = morphAt(project, m, timeSec);
  const after = moveMorphLineEnd({ ...project, morphs: { ...project.morphs, [morphId]: now } }, morphId, lineId, side, end, point).morphs[morphId]!;
  if (after === now) return project;
  const line = after.lines.find((l) => l.id === lineId)!, base = `lines.${lineId}.${side}.${end}`;
  return keyMorphFeatures(project, morphId, 'lines', timeSec, new Map([[`${base}.0`, line[side][end][0]], [`${base}.1`, line[side][end][1]]]));
}
