import type { Project, TrackDoc, TrackTarget } from '../../../document/index';

/** A row of the dope sheet: a record's heading, or one of its tracks. */
export type DopeRow =
  | { readonly kind: 'group'; readonly id: string; readonly label: string; readonly tracks: readonly TrackDoc[] }
  | { readonly kind: 'track'; readonly track: TrackDoc; readonly label: string };

/** What a group's record is, before its name: the family that owns it. */
const COLLECTION_LABELS: Record<TrackTarget['collection'], string> = { deformers: 'Deformer', paths: 'Path', cameras: 'Camera' };

/** The project's tracks grouped by the record they animate (records in id order, tracks in field order). */
export function trackRows(project: Project, fieldLabel: (project: Project, target: TrackTarget) => string): DopeRow[] {
  const groups = new Map<string, TrackDoc[]>();
  for (const track of Object.values(project.tracks)) {
    const key = `${track.target.collection}/${track.target.recordId}`;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key)!.push(track);
  }
  const rows: DopeRow[] = [];
  for (const [key, tracks] of [...groups].sort(([a], [b]) => a.localeCompare(b, 'en', { numeric: true }))) {
    const [collection, recordId] = key.split('/') as [keyof Project, string];
    const record = (project[collection] as Record<string, { name?: string }>)[recordId];
    rows.push({ kind: 'group', id: key, label: `${COLLECTION_LABELS[collection as TrackTarget['collection']] ?? collection}: ${record?.name ?? recordId}`, tracks });
    // points.2 before points.10, keys.k2 before keys.k10
    tracks.sort((a, b) => a.target.field.localeCompare(b.target.field, 'en', { numeric: true }));
    for (const track of tracks) rows.push({ kind: 'track', track, label: fieldLabel(project, track.target) });
  }
  return rows;
}

/** "1 key", "3 keys". */
export const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;
