import { useRef, type PointerEvent } from 'react';
import { keyDistances, type EvaluatedProject, type Id } from '../../../document/index';
import { useEvaluatedValue, useSettledValue } from '../../kit/editorContext';
import { formatNumber } from '../../kit/format';
import { setChanged, useLiveDraw } from '../../kit/liveDraw';

/** Label spacing: a key's number is shown only this far (px) below or above the last one shown. */
const KEY_LABEL_GAP_PX = 10;
/** More path keys than this are not marked: their lines would fill the plot. */
const MOST_MARKED = 60;

/** Where the keys of the object's path fall along it, as fractions of its length; null while it cannot be measured. */
function useKeysAlong(objectId: Id): readonly number[] | null {
  // memoized on the evaluated path: the same array until the path changes
  return useEvaluatedValue((evaluated) => keysAlong(evaluated, objectId));
}

function keysAlong(evaluated: EvaluatedProject, objectId: Id): readonly number[] | null {
  const path = evaluated.objects[objectId]?.path;
  return path ? keyDistances(path) : null;
}

/**
 * Where the path's keys fall along the distance: one dashed path of lines across the plot,
 * drawn outside React (useLiveDraw: one attribute a step of a path key's drag, no render),
 * and the keys' numbers on the right, those that would overlap the one before left out: they
 * name the lines and follow a drag when it rests or ends (issue 16, defect 10).
 */
export function PathKeyMarks({ objectId, yOf, left, width }: { objectId: Id; yOf: (s: number) => number; left: number; width: number }) {
  // how many keys (null while the path cannot be measured), without measuring where they fall
  const count = useEvaluatedValue((evaluated) => {
    const path = evaluated.objects[objectId]?.path;
    return path?.arcLength ? path.path.keys.length : null;
  });
  const marked = count !== null && count <= MOST_MARKED;
  const settled = useSettledValue((evaluated) => (marked ? keysAlong(evaluated, objectId) : null));
  const lines = useRef<SVGPathElement>(null);
  useLiveDraw((evaluated) => {
    const along = marked ? keysAlong(evaluated, objectId) : null;
    if (!along) return;
    let d = '';
    for (let i = 0; i < along.length; i++) d += `M${left},${yOf(along[i]!).toFixed(1)}h${width}`;
    setChanged(lines.current, 'd', d);
  }, [objectId, yOf, left, width, count]);
  if (!marked) return null;
  const labels: Array<{ index: number; y: number }> = [];
  let lastLabelY = -Infinity;
  for (let i = 0; settled && i < settled.length; i++) {
    const y = yOf(settled[i]!);
    if (Math.abs(y - lastLabelY) < KEY_LABEL_GAP_PX) continue;
    labels.push({ index: i, y });
    lastLabelY = y;
  }
  return (
    <g className="path-key-mark" data-testid="path-key-marks" data-count={count}>
      <path ref={lines} />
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
