import { laneOf, rotationLaneId, shapeLaneId, type Lane, type Project, type TrackDoc, type TrackTarget } from '../../../document/index';

/** A row of the dope sheet: a record's heading (its summary), or one lane of keys (a track, orientation keys, outlines). */
export type DopeRow =
  | { readonly kind: 'group'; readonly id: string; readonly label: string; readonly lanes: readonly Lane[] }
  | { readonly kind: 'lane'; readonly lane: Lane; readonly label: string };

/** What a group's record is, before its name: the family that owns it. */
const COLLECTION_LABELS: Record<string, string> = { deformers: 'Deformer', paths: 'Path', cameras: 'Camera', objects: 'Object', shapes: 'Shape', morphs: 'Morph', solids: 'Solid' };

/** points.2 before points.10, keys.k2 before keys.k10: one collator (localeCompare with options makes one a call). */
const NUMERIC = new Intl.Collator('en', { numeric: true });

/**
 * The project's lanes grouped by the record they animate, records in collection and id
 * order: each record's tracks (in field order), an object's orientation keys, a shape's
 * outlines.
 */
export function trackRows(project: Project, fieldLabel: (project: Project, target: TrackTarget) => string): DopeRow[] {
  const groups = new Map<string, Array<{ lane: Lane; label: string; order: string }>>();
  const add = (key: string, lane: Lane | null, label: string, order: string) => {
    if (!lane) return;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key)!.push({ lane, label, order });
  };
  for (const track of Object.values(project.tracks) as TrackDoc[]) {
    add(`${track.target.collection}/${track.target.recordId}`, laneOf(project, track.id), fieldLabel(project, track.target), track.target.field);
  }
  for (const id of Object.keys(project.objects)) add(`objects/${id}`, laneOf(project, rotationLaneId(id)), 'orientation', '~');
  for (const id of Object.keys(project.shapes)) add(`shapes/${id}`, laneOf(project, shapeLaneId(id)), 'outline', '~');
  const rows: DopeRow[] = [];
  for (const [key, lanes] of [...groups].sort(([a], [b]) => NUMERIC.compare(a, b))) {
    const [collection, recordId] = key.split('/') as [keyof Project, string];
    const record = (project[collection] as Record<string, { name?: string }>)[recordId];
    lanes.sort((a, b) => NUMERIC.compare(a.order, b.order));
    rows.push({ kind: 'group', id: key, label: `${COLLECTION_LABELS[collection] ?? collection}: ${record?.name ?? recordId}`, lanes: lanes.map((l) => l.lane) });
    for (const { lane, label } of lanes) rows.push({ kind: 'lane', lane, label });
  }
  return rows;
}

/** "1 key", "3 keys". */
export const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

/** Selected keys as a set of key ids a row (a track, a lane): a lookup in O(1) for 10 000 keys. */
export function keyIdsByRow<R>(refs: readonly R[], row: (ref: R) => string, key: (ref: R) => string): Map<string, Set<string>> {
  const byRow = new Map<string, Set<string>>();
  for (const ref of refs) {
    let ids = byRow.get(row(ref));
    if (!ids) byRow.set(row(ref), (ids = new Set()));
    ids.add(key(ref));
  }
  return byRow;
}

/**
 * The refs whose key is still in its row (an undo or a delete may have taken it), and those
 * keys, in the refs' order: each row's keys indexed by id once, so O(refs + the keys of their
 * rows), not O(refs x keys). `refs` is the refs themselves when all are there.
 */
export function keysStillThere<R, K extends { readonly id: string }>(refs: readonly R[], row: (ref: R) => string,
  key: (ref: R) => string, keysOf: (row: string) => ReadonlyArray<K> | undefined): { refs: readonly R[]; keys: K[] } {
  const byRow = new Map<string, Map<string, K> | null>();
  const kept: R[] = [], keys: K[] = [];
  for (const ref of refs) {
    const id = row(ref);
    let byId = byRow.get(id);
    if (byId === undefined) {
      const all = keysOf(id);
      byRow.set(id, (byId = all ? new Map(all.map((k) => [k.id, k])) : null));
    }
    const found = byId?.get(key(ref));
    if (found) {
      kept.push(ref);
      keys.push(found);
    }
  }
  return { refs: kept.length === refs.length ? refs : kept, keys };
}
