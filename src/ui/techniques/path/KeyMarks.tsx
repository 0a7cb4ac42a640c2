import { memo, type PointerEvent } from 'react';
import type { Id, PathDoc, Vec3 } from '../../../document/index';
import { formatNumber } from '../../kit/format';
import { worldToPx, type ViewAxes, type ViewTransform } from '../../kit/orthoView';
import { usePathKeys } from './PathViewParts';

/** The key marks in groups [start, end): about the square root of the count a group, at least 8. */
export function keyGroups(count: number): [number, number][] {
  const size = Math.max(8, Math.ceil(Math.sqrt(count)));
  const groups: [number, number][] = [];
  for (let start = 0; start < count; start += size) groups.push([start, Math.min(count, start + size)]);
  return groups;
}

/**
 * Every key of the path in a view, in groups: it reads the keys itself, so a step of a key's
 * drag draws this, the one group holding the key, and its mark again (not the view).
 */
export const KeyMarks = memo(function KeyMarks({ pathId, view, selectedKey, onDown }: {
  pathId: Id; view: ViewTransform; selectedKey: Id | null; onDown: KeyMarkGroupProps['onDown'];
}) {
  const keys = usePathKeys(pathId);
  return (
    <>
      {keyGroups(keys.length).map(([start, end]) => (
        <KeyMarkGroup key={start} keys={keys} start={start} end={end} view={view} axes={view.axes} selectedKey={selectedKey} onDown={onDown} />
      ))}
    </>
  );
});

interface KeyMarkGroupProps {
  keys: PathDoc['keys'];
  start: number;
  end: number;
  view: ViewTransform;
  axes: ViewAxes;
  selectedKey: Id | null;
  onDown: (event: PointerEvent, keyId: Id, index: number) => void;
}

/**
 * The marks of keys start to end, drawn again only when one of those keys changes (a drag
 * edits one key and copies only it): React then compares a group's marks, not every key's
 * mark in both views on every move (with 400 keys, 800 of them; issue 16, defect 10).
 */
const KeyMarkGroup = memo(function KeyMarkGroup({ keys, start, end, view, axes, selectedKey, onDown }: KeyMarkGroupProps) {
  const marks = [];
  for (let i = start; i < end; i++) {
    const key = keys[i]!;
    const [x, y] = worldToPx(view, key.position);
    marks.push(<KeyMark key={key.id} x={x} y={y} index={i} keyId={key.id} position={key.position} axes={axes} selected={key.id === selectedKey} onDown={onDown} />);
  }
  return <>{marks}</>;
}, (before, after) => {
  if (before.start !== after.start || before.end !== after.end || before.view !== after.view || before.axes !== after.axes
    || before.selectedKey !== after.selectedKey || before.onDown !== after.onDown || before.keys.length !== after.keys.length) return false;
  for (let i = after.start; i < after.end; i++) if (before.keys[i] !== after.keys[i]) return false;
  return true;
});

/** One key in a view: its dot, its number and its coordinates as a tooltip; drawn again only when it changes. */
const KeyMark = memo(function KeyMark({ x, y, index, keyId, position, axes, selected, onDown }: {
  x: number; y: number; index: number; keyId: Id; position: Vec3; axes: ViewAxes; selected: boolean;
  onDown: (event: PointerEvent, keyId: Id, index: number) => void;
}) {
  return (
    <g className={`key${selected ? ' selected' : ''}`}>
      <circle cx={x} cy={y} r={selected ? 7 : 6} data-testid={`key-${axes}-${index}`} data-key-id={keyId} onPointerDown={(e) => onDown(e, keyId, index)}>
        <title>{`Key ${index + 1}: (${position.map((c) => formatNumber(c, 2)).join(', ')})`}</title>
      </circle>
      <text x={x + 9} y={y - 8}>{index + 1}</text>
    </g>
  );
});
