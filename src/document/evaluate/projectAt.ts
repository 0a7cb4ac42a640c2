import { withFieldValues } from '../schema/fields';
import { SELF_APPLIED_COLLECTIONS, type Project, type TrackDoc, type TrackTarget } from '../schema/index';
import { memoize } from './memo';
import { trackCurve } from './track';

/** The collections whose records `projectAt` sets from their tracks (the others apply their own: SELF_APPLIED_COLLECTIONS). */
type SelfApplied = (typeof SELF_APPLIED_COLLECTIONS)[number];
type RecordCollection = Exclude<TrackTarget['collection'], SelfApplied>;
const appliesItself = (collection: TrackTarget['collection']): collection is SelfApplied => (SELF_APPLIED_COLLECTIONS as readonly string[]).includes(collection);

/** The tracks that animate whole records, by collection and record id; memoized on the project's tracks. */
const recordTracks = memoize((tracks: Project['tracks']): ReadonlyMap<RecordCollection, ReadonlyMap<string, TrackDoc[]>> => {
  const byCollection = new Map<RecordCollection, Map<string, TrackDoc[]>>();
  for (const track of Object.values(tracks)) {
    const { collection, recordId } = track.target;
    if (appliesItself(collection)) continue;
    let records = byCollection.get(collection);
    if (!records) byCollection.set(collection, (records = new Map()));
    let list = records.get(recordId);
    if (!list) records.set(recordId, (list = []));
    list.push(track);
  }
  return byCollection;
});

/** Whether any path or camera has an animated number (whether `projectAt` can differ from the project). */
export function animatesRecords(project: Project): boolean {
  return recordTracks(project.tracks).size > 0;
}

let last: { project: Project; timeSec: number; at: Project } | null = null;

/**
 * The project as it is at `timeSec`: every animated number of a path or a camera set
 * to its track's value then (Blender's evaluated depsgraph at a frame), everything else
 * shared. The same project where nothing is animated, or where every animated number already
 * holds its value then, so evaluating it again is free; the last answer is kept, so the
 * panels and the preview asking for the playhead share one.
 */
export function projectAt(project: Project, timeSec: number): Project {
  const byCollection = recordTracks(project.tracks);
  if (byCollection.size === 0) return project;
  if (last && last.project === project && Object.is(last.timeSec, timeSec)) return last.at;
  let at = project;
  for (const [collection, records] of byCollection) {
    const source = project[collection] as Record<string, object>;
    let changed: Record<string, object> | null = null;
    for (const [recordId, tracks] of records) {
      const record = source[recordId];
      if (!record) continue;
      const next = withFieldValues(record, tracks.map((t) => [t.target.field, trackCurve(t).evaluate(timeSec)] as const));
      if (next !== record) (changed ??= { ...source })[recordId] = next;
    }
    if (changed) at = { ...at, [collection]: changed };
  }
  last = { project, timeSec, at };
  return at;
}
