import type { PointerEvent } from 'react';
import { keyDistances, type Id } from '../../../document/index';
import { useEvaluatedValue } from '../../kit/editorContext';
import { formatNumber } from '../../kit/format';

/** Label spacing: a key's number is shown only this far (px) below or above the last one shown. */
const KEY_LABEL_GAP_PX = 10;
/** More path keys than this are not marked: their lines would fill the plot. */
const MOST_MARKED = 60;

/** Where the keys of the object's path fall along it, as fractions of its length; null while it cannot be measured. */
function useKeysAlong(objectId: Id): readonly number[] | null {
  // memoized on the evaluated path: the same array until the path changes
  return useEvaluatedValue((evaluated) => {
    const path = evaluated.objects[objectId]?.path;
    return path ? keyDistances(path) : null;
  });
}

/**
 * Where the path's keys fall along the distance: one dashed path of lines across the plot
 * (one attribute to update while a key is dragged) and the keys' numbers on the right,
 * those that would overlap the one before left out. It reads the path itself, so a drag of a
 * path key draws this again and not the graph around it.
 */
export function PathKeyMarks({ objectId, yOf, left, width }: { objectId: Id; yOf: (s: number) => number; left: number; width: number }) {
  const along = useKeysAlong(objectId);
  if (!along || along.length > MOST_MARKED) return null;
  let lines = '';
  const labels: Array<{ index: number; y: number }> = [];
  let lastLabelY = -Infinity;
  for (let i = 0; i < along.length; i++) {
    const y = yOf(along[i]!);
    lines += `M${left},${y.toFixed(1)}h${width}`;
    if (Math.abs(y - lastLabelY) >= KEY_LABEL_GAP_PX) {
      labels.push({ index: i, y });
      lastLabelY = y;
    }
  }
  return (
    <g className="path-key-mark" data-testid="path-key-marks" data-count={along.length}>
      <path d={lines} />
      {labels.map(({ index, y }) => <text key={index} x={left + width + 2} y={y + 3}>{index + 1}</text>)}
    </g>
  );
}

/** The path keys with a time (key-times timing), as diamonds at (time, distance) to drag sideways. */
export function TimedPathKeys({ objectId, xOf, yOf, duration, fps, onDown }: {
  objectId: Id; xOf: (t: number) => number; yOf: (s: number) => number; duration: number; fps: number;
  onDown: (event: PointerEvent, keyId: Id, index: number) => void;
}) {
  const along = useKeysAlong(objectId);
  const keys = useEvaluatedValue((evaluated) => evaluated.objects[objectId]?.path?.path.keys ?? null);
  if (!along || !keys) return null;
  return (
    <>
      {keys.map((key, i) => key.timeSec === null ? null : (
        <path key={key.id} className="timed-key" data-testid={`timed-key-${i}`} onPointerDown={(e) => onDown(e, key.id, i)}
          d={`M${xOf(key.timeSec / duration)},${yOf(along[i]!) - 7}l7,7l-7,7l-7,-7z`}>
          <title>{`Key ${i + 1} at frame ${formatNumber(key.timeSec * fps, 2)} (${formatNumber(key.timeSec, 3)} s); drag to retime`}</title>
        </path>
      ))}
    </>
  );
}
