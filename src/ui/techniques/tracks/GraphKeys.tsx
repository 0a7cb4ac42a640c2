import { memo, type PointerEvent } from 'react';
import type { KeyRef, TrackDoc } from '../../../document/index';
import { formatNumber } from '../../kit/format';

/** A press on a key: the graph editor's handler (kept in a ref, so the keys need not be made again for it). */
export type KeyPress = (event: PointerEvent, kind: 'key', ref: KeyRef) => void;

const NONE: ReadonlySet<string> = new Set();

/**
 * The value a curve's path and keys are drawn from (its first key's): they hold value -
 * valueOrigin, small numbers, since the browser keeps path numbers in single precision and
 * 100 000 +- 0.01 drawn as itself would be off by pixels.
 */
export const valueOrigin = (track: TrackDoc) => track.keys[0]!.value;

/**
 * One curve's keys, each at (its time, its value less valueOrigin) in the curve's own units:
 * the group around them maps those to the view's pixels (`matrix(px a second, px a value, ...)`), and a key is
 * a zero-length line with a square cap whose stroke does not scale (vector-effect), so it
 * stays an 8 px square at any zoom. Zooming and panning then change one attribute a curve,
 * and this list is made again only when the curve's keys or their selection change: 1 600
 * keys zoom as smoothly as 16.
 */
export const GraphKeys = memo(function GraphKeys({ track, picked = NONE, label, fps, onPress }: {
  track: TrackDoc; picked?: ReadonlySet<string>; label: string; fps: number; onPress: KeyPress;
}) {
  return (
    <>
      {track.keys.map((k) => (
        <path key={k.id} className={`graph-key${picked.has(k.id) ? ' selected' : ''}`} d={`M${k.timeSec} ${k.value - valueOrigin(track)}h0`}
          data-testid={`graph-key-${track.id}-${k.id}`} onPointerDown={(e) => onPress(e, 'key', { trackId: track.id, keyId: k.id })}>
          <title>{`${label}: ${formatNumber(k.value, 4)} at frame ${formatNumber(k.timeSec * fps, 1)} (${k.handleType}, ${k.interpolation})`}</title>
        </path>
      ))}
    </>
  );
});
