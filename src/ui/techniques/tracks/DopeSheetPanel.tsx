import { memo, useCallback, useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';
import {
  copyKeys, deleteKeys, pasteKeys, scaleKeys, shiftKeys,
  type CopiedKey, type KeyRef, type Project, type TrackDoc,
} from '../../../document/index';
import { useEditor, usePlayhead, useProject, useViewSetting } from '../../kit/editorContext';
import { NumberField } from '../../kit/NumberField';
import { timeAxis, TIME_MARGIN } from '../../kit/timeAxis';
import { useElementSize } from '../../kit/useElementSize';
import { plural, trackRows, type DopeRow } from './rows';
import { TrackExport } from './TrackExport';

const ROW_PX = 18, LABEL_PX = 190, RULER_PX = 20;

/**
 * The dope sheet: a row per track, grouped by the record it animates, its keys as diamonds on
 * the shot's time axis. Click a key (Shift+click adds or drops it, a drag on empty space
 * box-selects), drag the selection in time (snapped to frames, one undo step, Escape puts it
 * back), scale it about the playhead, Delete, Ctrl+C and Ctrl+V at the playhead, Ctrl+A all.
 * The selection is the panel's, not the project's.
 */
export function DopeSheetPanel() {
  const { store, notify, fieldLabel } = useEditor();
  const project = useProject();
  const playhead = usePlayhead();
  const [holder, [width]] = useElementSize<HTMLDivElement>();
  const [picked, setPicked] = useState<KeyRef[]>([]);
  const [box, setBox] = useState<{ x0: number; y0: number; x1: number; y1: number } | null>(null);
  const [factor, setFactor] = useViewSetting<number>('dopesheet.scale', 2);
  const [clipboard, setClipboard] = useState<CopiedKey[]>([]);
  const drag = useRef<{ x0: number; base: Project; refs: KeyRef[]; moved: boolean } | null>(null);
  const keyDownNow = useRef<(event: PointerEvent, track: TrackDoc, keyId: string) => void>(() => {});
  const stableKeyDown = useCallback((event: PointerEvent, track: TrackDoc, keyId: string) => keyDownNow.current(event, track, keyId), []);
  const rows = trackRows(project, fieldLabel);
  const tracks = rows.filter((r): r is Extract<DopeRow, { kind: 'track' }> => r.kind === 'track');
  // keys gone with an undo are no longer selected; a set, so 10 000 keys look up in O(1)
  const keyIds = keyIdsOf(project.tracks);
  const live = picked.filter((r) => keyIds.get(r.trackId)?.has(r.keyId));
  const pickedSet = new Set(live.map((r) => `${r.trackId}/${r.keyId}`));
  const isPicked = (trackId: string, keyId: string) => pickedSet.has(`${trackId}/${keyId}`);
  const axis = timeAxis(project.durationSec, project.fps, LABEL_PX + 8, Math.max(60, width - LABEL_PX - 8 - TIME_MARGIN.right));
  const height = RULER_PX + rows.length * ROW_PX + 4;
  const rowY = (i: number) => RULER_PX + i * ROW_PX + ROW_PX / 2;
  const localPx = (event: PointerEvent) => {
    const rect = (event.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top] as const;
  };
  const all = (): KeyRef[] => tracks.flatMap(({ track }) => track.keys.map((k) => ({ trackId: track.id, keyId: k.id })));
  const apply = (label: string, change: (p: Project) => Project) => store.apply(label, change);

  const onKeyDown = (event: PointerEvent, track: TrackDoc, keyId: string) => onKeysDown(event, [{ trackId: track.id, keyId }]);
  // the same function every render, so a row whose track did not change is not drawn again
  keyDownNow.current = onKeyDown;
  /** A press on a key (or a summary's keys): picks them (Shift adds or drops them) and starts dragging the selection. */
  const onKeysDown = (event: PointerEvent, pressed: KeyRef[]) => {
    if (event.button !== 0) return;
    event.stopPropagation();
    const on = pressed.every((r) => isPicked(r.trackId, r.keyId));
    const without = live.filter((r) => !pressed.some((p) => p.trackId === r.trackId && p.keyId === r.keyId));
    let refs = live;
    if (event.shiftKey) refs = on ? without : [...without, ...pressed];
    else if (!on) refs = pressed;
    setPicked(refs);
    if (event.shiftKey || refs.length === 0) return;
    (event.currentTarget as Element).closest('svg')!.setPointerCapture(event.pointerId);
    store.beginGesture(refs.length === 1 ? 'Move a key' : `Move ${refs.length} keys`);
    drag.current = { x0: localPx(event)[0], base: store.project, refs, moved: false };
  };
  const onMove = (event: PointerEvent) => {
    const [x, y] = localPx(event);
    if (drag.current) {
      const d = drag.current;
      const deltaSec = axis.timeAt(x) - axis.timeAt(d.x0);
      d.moved = true;
      store.updateGesture(() => shiftKeys(d.base, d.refs, deltaSec, project.fps));
    } else if (box) setBox({ ...box, x1: x, y1: y });
  };
  const onUp = (event: PointerEvent) => {
    if (drag.current) {
      store.endGesture();
      drag.current = null;
      return;
    }
    if (!box) return;
    setBox(null);
    const [x0, x1] = [Math.min(box.x0, box.x1), Math.max(box.x0, box.x1)], [y0, y1] = [Math.min(box.y0, box.y1), Math.max(box.y0, box.y1)];
    if (x1 - x0 < 3 && y1 - y0 < 3) {
      if (!event.shiftKey) setPicked([]);
      return;
    }
    const inside: KeyRef[] = [];
    rows.forEach((row, i) => {
      if (row.kind !== 'track' || rowY(i) < y0 || rowY(i) > y1) return;
      for (const k of row.track.keys) if (axis.xOf(k.timeSec) >= x0 && axis.xOf(k.timeSec) <= x1) inside.push({ trackId: row.track.id, keyId: k.id });
    });
    setPicked(event.shiftKey ? [...live, ...inside.filter((r) => !isPicked(r.trackId, r.keyId))] : inside);
  };
  const onBackgroundDown = (event: PointerEvent) => {
    if (event.button !== 0) return;
    const [x, y] = localPx(event);
    (event.currentTarget as Element).setPointerCapture(event.pointerId);
    setBox({ x0: x, y0: y, x1: x, y1: y });
  };
  const remove = () => { if (live.length) { apply(`Delete ${plural(live.length, 'key')}`, (p) => deleteKeys(p, live)); setPicked([]); } };
  const copy = () => { const copied = copyKeys(store.project, live); setClipboard(copied); notify({ kind: 'info', text: `Copied ${plural(copied.length, 'key')}: Ctrl+V pastes them at the playhead.` }); };
  const paste = () => {
    if (clipboard.length === 0) { notify({ kind: 'info', text: 'Nothing copied yet: select keys and Ctrl+C first.' }); return; }
    const result = pasteKeys(store.project, clipboard, playhead, project.fps);
    apply(`Paste ${result.refs.length} keys`, () => result.project);
    setPicked(result.refs);
  };
  const scale = () => {
    if (live.length === 0) return;
    const next = scaleKeys(store.project, live, factor, playhead, project.fps);
    if (next === store.project) notify({ kind: 'info', text: `Not scaled by ${factor}: two keys of a track would land on one frame. Try a factor further from 1, or fewer keys.` });
    else apply(`Scale ${plural(live.length, 'key')} by ${factor}`, () => next);
  };
  const onKeys = (event: KeyboardEvent) => {
    const target = event.target as HTMLElement;
    if (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA') return;
    const mod = event.ctrlKey || event.metaKey;
    if (event.key === 'Delete' || event.key === 'Backspace') remove();
    else if (mod && event.key.toLowerCase() === 'c') copy();
    else if (mod && event.key.toLowerCase() === 'v') paste();
    else if (mod && event.key.toLowerCase() === 'a') setPicked(all());
    else return;
    event.preventDefault();
    event.stopPropagation();
  };
  const keyCount = tracks.reduce((n, r) => n + r.track.keys.length, 0);
  return (
    <section className="panel dopesheet-panel" aria-label="Dope sheet" onKeyDown={onKeys}>
      <header className="panel-header">
        <h2>Dope sheet</h2>
        <span className="muted" data-testid="dopesheet-count">{plural(tracks.length, 'track')}, {plural(keyCount, 'key')}{live.length ? `; ${live.length} selected` : ''}</span>
        <span className="spacer" />
        <button type="button" data-testid="dopesheet-delete" disabled={!live.length} onClick={remove} title="Delete the selected keys (Delete)">Delete</button>
        <button type="button" data-testid="dopesheet-copy" disabled={!live.length} onClick={copy} title="Copy the selected keys (Ctrl+C)">Copy</button>
        <button type="button" data-testid="dopesheet-paste" disabled={clipboard.length === 0} onClick={paste} title="Paste the copied keys at the playhead (Ctrl+V)">Paste</button>
        <NumberField label="scale ×" value={factor} step={0.1} digits={2} testId="dopesheet-factor"
          onChange={(v) => (v > 0 && v <= 1000 ? setFactor(v) : 'the factor must be a positive number, at most 1000')} />
        <button type="button" data-testid="dopesheet-scale" disabled={!live.length} onClick={scale} title="Scale the selected keys in time about the playhead">Scale about playhead</button>
        <TrackExport project={project} />
      </header>
      {tracks.length === 0 && <p className="muted hint panel-hint" data-testid="dopesheet-empty">Nothing is keyed yet: the diamond beside a number (or I over it) keys it at the playhead, and its track shows here.</p>}
      <div className="dopesheet" ref={holder} hidden={tracks.length === 0}>
        {width > 0 && tracks.length > 0 && (
          <svg width={width} height={height} tabIndex={0} data-testid="dopesheet"
            onPointerDown={onBackgroundDown} onPointerMove={onMove} onPointerUp={onUp}>
            {axis.ticks.map((t) => (
              <g key={t.timeSec}>
                <line className="grid" x1={t.xInPx} x2={t.xInPx} y1={RULER_PX - 4} y2={height} />
                <text className="grid-label" x={t.xInPx + 2} y={12}>{t.label}</text>
              </g>
            ))}
            {rows.map((row, i) => (row.kind === 'group'
              ? (
                <g key={row.id}>
                  <text className="dope-group" x={6} y={rowY(i) + 4}>{row.label}</text>
                  {/* the group's summary: a diamond wherever any of its tracks has a key; a click takes them all */}
                  {[...summaryOf(row.tracks)].map(([timeSec, refs]) => {
                    const x = axis.xOf(timeSec), y = rowY(i);
                    const all = refs.every((r) => isPicked(r.trackId, r.keyId));
                    return (
                      <path key={timeSec} className={`dope-key summary${all ? ' selected' : ''}`} d={`M${x} ${y - 6}L${x + 6} ${y}L${x} ${y + 6}L${x - 6} ${y}Z`}
                        data-testid={`dope-summary-${row.id}-${Math.round(timeSec * project.fps)}`} onPointerDown={(e) => onKeysDown(e, refs)} />
                    );
                  })}
                </g>
              )
              : (
                <TrackRow key={row.track.id} track={row.track} label={row.label} y={rowY(i)} x0={axis.xOf(0)} pxPerSec={axis.xOf(1) - axis.xOf(0)}
                  xEnd={axis.xOf(project.durationSec)} picked={row.track.keys.filter((k) => isPicked(row.track.id, k.id)).map((k) => k.id).join(' ')}
                  onKeyDown={stableKeyDown} />
              )))}
            <line className="dope-playhead" x1={axis.xOf(playhead)} x2={axis.xOf(playhead)} y1={0} y2={height} />
            {box && <rect className="box-select-rect" x={Math.min(box.x0, box.x1)} y={Math.min(box.y0, box.y1)} width={Math.abs(box.x1 - box.x0)} height={Math.abs(box.y1 - box.y0)} />}
          </svg>
        )}
      </div>
    </section>
  );
}

const diamond = (x: number, y: number, r: number) => `M${x.toFixed(1)} ${y - r}L${(x + r).toFixed(1)} ${y}L${x.toFixed(1)} ${y + r}L${(x - r).toFixed(1)} ${y}Z`;

/**
 * One track's row: its keys as one path (and the selected ones as another), so 10 000 keys
 * are a few hundred elements; a press finds the key under it (within 7 px) by its x. Drawn
 * again only when its track, place or selection changes.
 */
const TrackRow = memo(function TrackRow({ track, label, y, x0, pxPerSec, xEnd, picked, onKeyDown }: {
  track: TrackDoc; label: string; y: number; x0: number; pxPerSec: number; xEnd: number; picked: string;
  onKeyDown: (event: PointerEvent, track: TrackDoc, keyId: string) => void;
}) {
  const chosen = new Set(picked ? picked.split(' ') : []);
  let plain = '', selected = '';
  for (const k of track.keys) {
    const d = diamond(x0 + k.timeSec * pxPerSec, y, 5);
    if (chosen.has(k.id)) selected += d;
    else plain += d;
  }
  const press = (event: PointerEvent) => {
    const rect = (event.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    const x = event.clientX - rect.left;
    let best: string | null = null, bestPx = 7;
    for (const k of track.keys) {
      const d = Math.abs(x0 + k.timeSec * pxPerSec - x);
      if (d <= bestPx) { bestPx = d; best = k.id; }
    }
    // between keys the press is the sheet's (a box select)
    if (best !== null) onKeyDown(event, track, best);
  };
  return (
    <g data-testid={`dope-row-${track.id}`} data-key-frames={track.keys.map((k) => k.timeSec).join(' ')}>
      <text className="dope-label" x={16} y={y + 4}>{label}</text>
      <line className="dope-line" x1={x0} x2={xEnd} y1={y} y2={y} />
      <rect className="dope-hit" x={x0 - 8} y={y - 8} width={xEnd - x0 + 16} height={16} onPointerDown={press} />
      <path className="dope-key" d={plain} />
      {selected && <path className="dope-key selected" d={selected} data-testid={`dope-selected-${track.id}`} />}
    </g>
  );
});

/** Each track's key ids as a set, once per tracks record (the selection's check after an edit, in O(1) a key). */
const keyIdsCache = new WeakMap<object, Map<string, Set<string>>>();
function keyIdsOf(tracks: Project['tracks']): Map<string, Set<string>> {
  let ids = keyIdsCache.get(tracks);
  if (!ids) {
    ids = new Map(Object.values(tracks).map((t) => [t.id, new Set(t.keys.map((k) => k.id))]));
    keyIdsCache.set(tracks, ids);
  }
  return ids;
}

/** A group's summary: every time any of its tracks has a key, and those keys (one pass over the keys). */
function summaryOf(tracks: readonly TrackDoc[]): Map<number, KeyRef[]> {
  const out = new Map<number, KeyRef[]>();
  for (const t of tracks) {
    for (const k of t.keys) {
      let refs = out.get(k.timeSec);
      if (!refs) out.set(k.timeSec, (refs = []));
      refs.push({ trackId: t.id, keyId: k.id });
    }
  }
  return out;
}
