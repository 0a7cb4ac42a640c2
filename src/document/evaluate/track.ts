import { createTrack, type ScalarKey, type Track } from '../../engine/index';
import type { Project, TrackDoc, TrackTarget } from '../schema/index';
import { memoize } from './memo';

/** The engine's track for a document track (built once per track record). */
export const trackCurve = memoize((track: TrackDoc): Track => createTrack(track.keys.map((k): ScalarKey => ({
  time: k.timeSec, value: k.value, interpolation: k.interpolation, handleType: k.handleType,
  ...(k.inHandle ? { inHandle: k.inHandle } : {}), ...(k.outHandle ? { outHandle: k.outHandle } : {}),
}))));

/** The tracks of one record, by field (the record's avars); memoized on the project's tracks. */
export const tracksOfRecord = memoize((tracks: Project['tracks'], collection: TrackTarget['collection'], recordId: string): ReadonlyMap<string, TrackDoc> => {
  const byField = new Map<string, TrackDoc>();
  for (const track of Object.values(tracks)) {
    if (track.target.collection === collection && track.target.recordId === recordId) byField.set(track.target.field, track);
  }
  return byField;
});
