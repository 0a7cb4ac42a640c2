import { memo, useMemo, useRef, type PointerEvent } from 'react';
import type { Id, PathDoc } from '../../../document/index';
import { useEvaluatedValue } from '../../kit/editorContext';
import { formatNumber } from '../../kit/format';
import { setChanged, setTextChanged, useLiveDraw } from '../../kit/liveDraw';
import { worldToPx, type ViewAxes, type ViewTransform } from '../../kit/orthoView';

/** Between key ids in KeyMarks' one string of them (ids are letters, digits, '-' and '_'). */
const ID_SEPARATOR = '\u0000';

/**
 * Every key of the path in a view: its dot, its number and its coordinates as a tooltip. React
 * makes the marks (one per key, the selected one larger) and makes them again only when the
 * keys are others or the selection changes; where each sits is drawn outside React
 * (useLiveDraw), so a step of a key's drag sets one attribute of the moved key's mark (where
 * its group is) and renders nothing; its tooltip follows when the drag ends (issue 16, defect 10).
 */
export const KeyMarks = memo(function KeyMarks({ pathId, view, selectedKey, onDown }: {
  pathId: Id; view: ViewTransform; selectedKey: Id | null; onDown: (event: PointerEvent, keyId: Id, index: number) => void;
}) {
  // which keys there are, in order, as one string: the same while a drag moves them
  const ids = useEvaluatedValue((evaluated) => keyIdsOf(evaluated.paths[pathId]?.path.keys ?? null));
  const keyIds = useMemo(() => (ids === '' ? [] : ids.split(ID_SEPARATOR)), [ids]);
  const marks = useRef<SVGGElement>(null);
  useLiveDraw((evaluated, settled) => {
    const keys = evaluated.paths[pathId]?.path.keys;
    const shown = marks.current?.children;
    // keys added or taken away: React makes their marks first, then they are drawn
    if (!keys || !shown || shown.length !== keys.length) return;
    for (let i = 0; i < keys.length; i++) drawMark(shown[i]!, keys[i]!, i, view, settled);
  }, [pathId, view, keyIds]);
  return (
    <g ref={marks}>
      {keyIds.map((keyId, i) => <KeyMark key={keyId} index={i} keyId={keyId} axes={view.axes} selected={keyId === selectedKey} onDown={onDown} />)}
    </g>
  );
});

let lastKeys: PathDoc['keys'] | null = null;
let lastIds = '';

/** The keys' ids in order as one string; made again only when they are other keys than the last asked (not when keys move). */
function keyIdsOf(keys: PathDoc['keys'] | null): string {
  if (!keys) return '';
  if (keys !== lastKeys) {
    const before = lastKeys;
    if (!before || before.length !== keys.length || keys.some((k, i) => k.id !== before[i]!.id)) lastIds = keys.map((k) => k.id).join(ID_SEPARATOR);
    lastKeys = keys;
  }
  return lastIds;
}

/** The key each mark last showed, so a step of a drag writes only the marks of the keys it moved. */
const drawnKey = new WeakMap<Element, { key: PathDoc['keys'][number]; index: number; view: ViewTransform; titled: boolean }>();

/**
 * Puts a key's mark where the key is (its group moved: the dot and its number with it) and,
 * `settled`, its coordinates in the tooltip; mid-drag the tooltip waits (nothing shows it then).
 */
function drawMark(mark: Element, key: PathDoc['keys'][number], index: number, view: ViewTransform, settled: boolean): void {
  const drawn = drawnKey.get(mark);
  const same = drawn !== undefined && drawn.key === key && drawn.index === index && drawn.view === view;
  if (same && (drawn.titled || !settled)) return;
  const dot = mark.firstElementChild;
  // not yet this key's mark (a list of other keys as long): React is about to make it so
  if (!dot || dot.getAttribute('data-key-id') !== key.id) return;
  const [x, y] = worldToPx(view, key.position);
  setChanged(mark, 'transform', `translate(${x} ${y})`);
  const title = dot.firstElementChild;
  const titled = settled || !title?.textContent;
  if (titled) setTextChanged(title, `Key ${index + 1}: (${key.position.map((c) => formatNumber(c, 2)).join(', ')})`);
  drawnKey.set(mark, { key, index, view, titled });
}

/** One key's mark as React makes it, about its own place: what it is (which key, selected or not), not where (drawMark). */
const KeyMark = memo(function KeyMark({ index, keyId, axes, selected, onDown }: {
  index: number; keyId: Id; axes: ViewAxes; selected: boolean; onDown: (event: PointerEvent, keyId: Id, index: number) => void;
}) {
  return (
    <g className={`key${selected ? ' selected' : ''}`}>
      <circle r={selected ? 7 : 6} data-testid={`key-${axes}-${index}`} data-key-id={keyId} onPointerDown={(e) => onDown(e, keyId, index)}>
        <title />
      </circle>
      <text x={9} y={-8}>{index + 1}</text>
    </g>
  );
});
