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

/** A key in words: its curve, value, frame, handle type and interpolation (a key's tooltip). */
export const keyTitle = (label: string, k: TrackDoc['keys'][number], fps: number) =>
  `${label}: ${formatNumber(k.value, 4)} at frame ${formatNumber(k.timeSec * fps, 1)} (${k.handleType}, ${k.interpolation})`;

/** Half a key's square, in px. */
const HALF_PX = 4;

/**
 * A curve's unselected keys as one path of 8 px squares in the view's pixels (`xOf` a time,
 * `yOf` a value), those outside [leftPx, rightPx] left out: one element a curve, filled, not
 * an element a key (1 600 elements cost the browser 10 ms a zoom frame to lay out, hit-test
 * and paint, and their strokes as much again to raster). Presses find their key by
 * keyNear.
 */
export function keySquares(track: TrackDoc, picked: ReadonlySet<string>, xOf: (timeSec: number) => number, yOf: (value: number) => number, leftPx: number, rightPx: number): string {
  let d = '';
  for (const k of track.keys) {
    if (picked.has(k.id)) continue;
    const x = Math.round(xOf(k.timeSec));
    if (x < leftPx - HALF_PX || x > rightPx + HALF_PX) continue;
    d += `M${x - HALF_PX} ${Math.round(yOf(k.value)) - HALF_PX}h${2 * HALF_PX}v${2 * HALF_PX}h${-2 * HALF_PX}z`;
  }
  return d;
}

/** The key whose square holds (xPx, yPx), the last curve's first (it is drawn on top), or null. */
export function keyNear(tracks: readonly TrackDoc[], xOf: (timeSec: number) => number, yOf: (track: TrackDoc, value: number) => number, xPx: number, yPx: number): KeyRef | null {
  for (let c = tracks.length - 1; c >= 0; c--) {
    const track = tracks[c]!;
    for (const k of track.keys) {
      if (Math.abs(xOf(k.timeSec) - xPx) <= HALF_PX + 1 && Math.abs(yOf(track, k.value) - yPx) <= HALF_PX + 1) return { trackId: track.id, keyId: k.id };
    }
  }
  return null;
}

/**
 * One curve's selected keys, each at (its time, its value less valueOrigin) in the curve's
 * own units: the group around them maps those to the view's pixels (`matrix(px a second, px
 * a value, ...)`), and a key is a zero-length line with a square cap whose stroke does not
 * scale (vector-effect), so it stays an 8 px square at any zoom. Elements of their own (a
 * title, a test id), made again only when the curve's keys or their selection change.
 */
export const GraphKeys = memo(function GraphKeys({ track, picked = NONE, label, fps, onPress }: {
  track: TrackDoc; picked?: ReadonlySet<string>; label: string; fps: number; onPress: KeyPress;
}) {
  return (
    <>
      {track.keys.map((k) => (picked.has(k.id) && (
        <path key={k.id} className="graph-key selected" d={`M${k.timeSec} ${k.value - valueOrigin(track)}h0`}
          data-testid={`graph-key-${track.id}-${k.id}`} onPointerDown={(e) => onPress(e, 'key', { trackId: track.id, keyId: k.id })}>
          <title>{keyTitle(label, k, fps)}</title>
        </path>
      )))}
    </>
  );
});
