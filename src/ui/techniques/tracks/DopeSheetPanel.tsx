import { memo, useDeferredValue, useEffect, useLayoutEffect, useMemo, useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';
import {
  copyKeys, deleteKeys, pasteKeys, scaleKeys, shiftKeys,
  type CopiedKey, type Lane, type LaneKeyRef, type Project,
} from '../../../document/index';
import { playheadOf, useEditor, usePlayhead, useProject, useViewSetting } from '../../kit/editorContext';
import { formatNumber } from '../../kit/format';
import { NumberField } from '../../kit/NumberField';
import { timeAxis, TIME_MARGIN, zoomWindow } from '../../kit/timeAxis';
import { useElementSize } from '../../kit/useElementSize';
import {
  dopeColours, drawDopeSheet, drawPickedKeys, keysAt, LABEL_PX, rowAt, rowY, ROW_PX, RULER_PX, summaryOf, type DopeLayout, type DopeScene,
} from './dopeCanvas';
import { keyIdsByRow, plural, trackRows, type DopeRow } from './rows';
import { TrackExport } from './TrackExport';

/** The shortest span a zoom in time shows, in frames. */
const MIN_SPAN_FRAMES = 4;

/**
 * The dope sheet: a row per track, grouped by the record it animates, its keys as diamonds on
 * the shot's time axis. Click a key (Shift+click adds or drops it, a drag on empty space
 * box-selects), drag the selection in time (snapped to frames, one undo step, Escape puts it
 * back), scale it about the playhead, Delete, Ctrl+C and Ctrl+V at the playhead, Ctrl+A all.
 * The wheel scrolls the rows, Ctrl+wheel zooms in time about the pointer, Shift+wheel pans
 * in time, Home shows the whole shot. Drawn on a canvas, the rows on show only, so 10 000
 * keys scroll and drag as smoothly as a hundred. The selection and the view are the panel's,
 * not the project's.
 */
export function DopeSheetPanel() {
  const { store, session, notify, fieldLabel } = useEditor();
  const project = useProject();
  const [holder, [width, boxHeight]] = useElementSize<HTMLDivElement>();
  const canvas = useRef<HTMLCanvasElement>(null);
  const [picked, setPicked] = useState<LaneKeyRef[]>([]);
  const [box, setBox] = useState<{ x0: number; y0: number; x1: number; y1: number } | null>(null);
  const [span, setSpan] = useState<readonly [number, number] | null>(null);
  const [factor, setFactor] = useViewSetting<number>('dopesheet.scale', 2);
  const [clipboard, setClipboard] = useState<CopiedKey[]>([]);
  const drag = useRef<KeyDrag | null>(null);
  const slider = useRef<HTMLCanvasElement>(null);
  const rows = useMemo(() => trackRows(project, fieldLabel), [project, fieldLabel]);
  // the rows in words follow at a lower priority, and a drag's only at its end: its steps draw the canvas first
  const [heldRows, setHeldRows] = useState<readonly DopeRow[] | null>(null);
  const listRows = useDeferredValue(heldRows ?? rows);
  const lanes = useMemo(() => rows.filter((r): r is Extract<DopeRow, { kind: 'lane' }> => r.kind === 'lane'), [rows]);
  // keys gone with an undo are no longer selected; a set a lane, so 10 000 keys look up in O(1),
  // kept while a lane's keys keep their ids (a drag moves keys in time, every step)
  const idSets = useRef(new Map<string, { keys: readonly { id: string }[]; ids: Set<string> }>());
  const keyIds = useMemo(() => {
    const out = new Map<string, Set<string>>(), kept = new Map<string, { keys: readonly { id: string }[]; ids: Set<string> }>();
    for (const { lane } of lanes) {
      const last = idSets.current.get(lane.id);
      const same = last && (last.keys === lane.keys || (last.keys.length === lane.keys.length && lane.keys.every((k) => last.ids.has(k.id))));
      const ids = same ? last.ids : new Set(lane.keys.map((k) => k.id));
      kept.set(lane.id, { keys: lane.keys, ids });
      out.set(lane.id, ids);
    }
    // lanes gone (a track removed) are not kept
    idSets.current = kept;
    return out;
  }, [lanes]);
  const live = useMemo(() => {
    const there = (r: LaneKeyRef) => keyIds.get(r.laneId)?.has(r.keyId) === true;
    return picked.every(there) ? picked : picked.filter(there);
  }, [picked, keyIds]);
  const pickedByTrack = useMemo(() => keyIdsByRow(live, (r) => r.laneId, (r) => r.keyId), [live]);
  const isPicked = (laneId: string, keyId: string) => pickedByTrack.get(laneId)?.has(keyId) === true;
  // a group's summary made when first drawn or pressed (groups scrolled out of view cost nothing), once a selection
  const summary = useMemo(() => {
    const byGroup = new Map<string, Map<number, number>>();
    const on = (laneId: string, keyId: string) => pickedByTrack.get(laneId)?.has(keyId) === true;
    return (row: Extract<DopeRow, { kind: 'group' }>) => {
      let made = byGroup.get(row.id);
      if (!made) byGroup.set(row.id, (made = summaryOf(row.lanes, on)));
      return made;
    };
  }, [rows, pickedByTrack]);
  const shownSpan = span && span[1] <= project.durationSec ? span : ([0, project.durationSec] as const);
  const axis = timeAxis(project.durationSec, project.fps, LABEL_PX + 8, Math.max(60, width - LABEL_PX - 8 - TIME_MARGIN.right), 'frames', shownSpan);
  const contentPx = RULER_PX + rows.length * ROW_PX + 4;
  const canvasPx = Math.max(0, Math.min(boxHeight, contentPx));
  const layoutNow = (): DopeLayout => ({ widthPx: width, heightPx: canvasPx, scrollTopPx: holder.current?.scrollTop ?? 0, axis });
  const scene: DopeScene = { rows, summary, isPicked, box };
  // what a scroll redraws with, without React: the scene of the last render
  const drawn = useRef<() => void>(() => {});
  drawn.current = () => {
    const element = canvas.current, layer = slider.current;
    const ctx = element && context2d(element, width, canvasPx);
    if (!element || !layer || !ctx || width === 0) return;
    const layout = layoutNow(), d = drag.current;
    const pxPerFrame = (axis.xOf(1) - axis.xOf(0)) / project.fps;
    // a drag of whole frames that no key has stopped at 0 slides the selected keys' layer: no drawing a step
    if (d && store.inGesture && d.shown !== 0 && d.earliestSec + d.shown / project.fps >= 0) {
      const view = `${layout.scrollTopPx}|${width}|${canvasPx}|${axis.xOf(0)}|${pxPerFrame}|${rows.length}`;
      const slidPx = d.layer ? (d.shown - d.layer.frames) * pxPerFrame : 0;
      if (d.layer?.view === view && Math.abs(slidPx) <= width) {
        layer.style.transform = `translateX(${slidPx - width}px)`;
        return;
      }
      // drawn anew (the first step, a scroll or zoom, or slid past the layer's margin): the sheet without the selection, and the selection
      const colours = dopeColours(element), layerWidthPx = 3 * width - LABEL_PX;
      drawDopeSheet(ctx, layout, scene, colours, true);
      drawPickedKeys(context2d(layer, layerWidthPx, canvasPx - RULER_PX)!, layout, scene, colours, LABEL_PX - width, layerWidthPx);
      layer.style.transform = `translateX(${-width}px)`;
      layer.style.display = 'block';
      d.layer = { view, frames: d.shown };
      return;
    }
    if (d?.layer) d.layer = null;
    layer.style.display = 'none';
    drawDopeSheet(ctx, layout, scene, dopeColours(element));
  };
  useLayoutEffect(() => drawn.current());

  const localPx = (event: { clientX: number; clientY: number }) => {
    const rect = canvas.current!.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top] as const;
  };
  const all = (): LaneKeyRef[] => lanes.flatMap(({ lane }) => lane.keys.map((k) => ({ laneId: lane.id, keyId: k.id })));
  const apply = (label: string, change: (p: Project) => Project) => store.apply(label, change);

  const onDown = (event: PointerEvent<HTMLCanvasElement>) => {
    if (event.button !== 0) return;
    const [x, y] = localPx(event);
    const layout = layoutNow();
    const index = rowAt(layout, y, rows.length);
    const pressed = index >= 0 && x >= LABEL_PX ? keysAt(layout, rows[index]!, x, summary) : [];
    event.currentTarget.setPointerCapture(event.pointerId);
    // between keys the press is a box select
    if (pressed.length === 0) { setBox({ x0: x, y0: y, x1: x, y1: y }); return; }
    const on = pressed.every((r) => isPicked(r.laneId, r.keyId));
    const without = live.filter((r) => !pressed.some((p) => p.laneId === r.laneId && p.keyId === r.keyId));
    let refs = live;
    if (event.shiftKey) refs = on ? without : [...without, ...pressed];
    else if (!on) refs = pressed;
    setPicked(refs);
    if (event.shiftKey || refs.length === 0) return;
    store.beginGesture(refs.length === 1 ? 'Move a key' : `Move ${refs.length} keys`);
    drag.current = { x0: x, base: store.project, refs, frames: 0, shown: 0, earliestSec: earliest(lanes, refs), layer: null };
    setHeldRows(rows);
  };
  const onMove = (event: PointerEvent<HTMLCanvasElement>) => {
    const [x, y] = localPx(event);
    const d = drag.current;
    if (d) {
      if (!store.inGesture) { drag.current = null; return; }
      // the move in whole frames: a pointer move within the same frame changes nothing, and costs nothing
      const frames = Math.round((axis.timeAt(x) - axis.timeAt(d.x0)) * project.fps);
      if (frames === d.frames) return;
      d.frames = frames;
      const next = shiftKeys(d.base, d.refs, frames / project.fps, project.fps);
      // two keys of a track on one frame: the keys stay where the last step put them
      if (next === d.base && frames !== 0) return;
      d.shown = frames;
      store.updateGesture(() => next);
    } else if (box) setBox({ ...box, x1: x, y1: y });
  };
  const onUp = (event: PointerEvent<HTMLCanvasElement>) => {
    if (drag.current) {
      if (store.inGesture) store.endGesture();
      drag.current = null;
      // the sheet drawn whole again, and the rows in words brought up to the drag's end
      setHeldRows(null);
      drawn.current();
      return;
    }
    if (!box) return;
    setBox(null);
    const [x0, x1] = [Math.min(box.x0, box.x1), Math.max(box.x0, box.x1)], [y0, y1] = [Math.min(box.y0, box.y1), Math.max(box.y0, box.y1)];
    if (x1 - x0 < 3 && y1 - y0 < 3) {
      if (!event.shiftKey) setPicked([]);
      return;
    }
    const layout = layoutNow();
    const inside: LaneKeyRef[] = [];
    rows.forEach((row, i) => {
      if (row.kind !== 'lane' || rowY(layout, i) < y0 || rowY(layout, i) > y1) return;
      for (const k of row.lane.keys) if (axis.xOf(k.timeSec) >= x0 && axis.xOf(k.timeSec) <= x1) inside.push({ laneId: row.lane.id, keyId: k.id });
    });
    setPicked(event.shiftKey ? [...live, ...inside.filter((r) => !isPicked(r.laneId, r.keyId))] : inside);
  };
  /** Ctrl+wheel zooms in time about the pointer, Shift+wheel pans; the plain wheel scrolls the rows (the browser's). */
  const onWheel = (event: globalThis.WheelEvent) => {
    const zoom = event.ctrlKey || event.metaKey;
    if (!zoom && !event.shiftKey) return;
    event.preventDefault();
    const delta = event.deltaY || event.deltaX, length = shownSpan[1] - shownSpan[0];
    const next = zoom
      ? zoomWindow(shownSpan, project.durationSec, Math.exp(delta / 500), axis.timeAt(localPx(event)[0]), 0, MIN_SPAN_FRAMES / project.fps)
      : zoomWindow(shownSpan, project.durationSec, 1, shownSpan[0], (delta / 500) * length, MIN_SPAN_FRAMES / project.fps);
    setSpan(next[0] <= 0 && next[1] >= project.durationSec ? null : next);
  };
  // a listener of its own, not React's (passive, so the page would zoom instead)
  const wheelNow = useRef(onWheel);
  wheelNow.current = onWheel;
  useEffect(() => {
    const element = holder.current;
    if (!element) return;
    const listener = (event: globalThis.WheelEvent) => wheelNow.current(event);
    element.addEventListener('wheel', listener, { passive: false });
    return () => element.removeEventListener('wheel', listener);
  }, [holder]);
  const remove = () => { if (live.length) { apply(`Delete ${plural(live.length, 'key')}`, (p) => deleteKeys(p, live)); setPicked([]); } };
  const copy = () => { const copied = copyKeys(store.project, live); setClipboard(copied); notify({ kind: 'info', text: `Copied ${plural(copied.length, 'key')}: Ctrl+V pastes them at the playhead.` }); };
  const paste = () => {
    if (clipboard.length === 0) { notify({ kind: 'info', text: 'Nothing copied yet: select keys and Ctrl+C first.' }); return; }
    const result = pasteKeys(store.project, clipboard, playheadOf(store, session), project.fps);
    apply(`Paste ${result.refs.length} keys`, () => result.project);
    setPicked(result.refs);
  };
  const scale = () => {
    if (live.length === 0) return;
    const next = scaleKeys(store.project, live, factor, playheadOf(store, session), project.fps);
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
    else if (event.key === 'Home' && !mod) setSpan(null);
    else return;
    event.preventDefault();
    event.stopPropagation();
  };
  const keyCount = lanes.reduce((n, r) => n + r.lane.keys.length, 0);
  return (
    <section className="panel dopesheet-panel" aria-label="Dope sheet" onKeyDown={onKeys}>
      <header className="panel-header">
        <h2>Dope sheet</h2>
        <span className="muted" data-testid="dopesheet-count">{plural(lanes.length, 'row')}, {plural(keyCount, 'key')}{live.length ? `; ${live.length} selected` : ''}</span>
        <span className="spacer" />
        <button type="button" data-testid="dopesheet-delete" disabled={!live.length} onClick={remove} title="Delete the selected keys (Delete)">Delete</button>
        <button type="button" data-testid="dopesheet-copy" disabled={!live.length} onClick={copy} title="Copy the selected keys (Ctrl+C)">Copy</button>
        <button type="button" data-testid="dopesheet-paste" disabled={clipboard.length === 0} onClick={paste} title="Paste the copied keys at the playhead (Ctrl+V)">Paste</button>
        <NumberField label="scale ×" value={factor} step={0.1} digits={2} testId="dopesheet-factor"
          onChange={(v) => (v > 0 && v <= 1000 ? setFactor(v) : 'the factor must be a positive number, at most 1000')} />
        <button type="button" data-testid="dopesheet-scale" disabled={!live.length} onClick={scale} title="Scale the selected keys in time about the playhead">Scale about playhead</button>
        <TrackExport project={project} />
      </header>
      {lanes.length === 0 && <p className="muted hint panel-hint" data-testid="dopesheet-empty">Nothing is keyed yet: the diamond beside a number (or I over it) keys it at the playhead, and its track shows here.</p>}
      <div className="dopesheet" ref={holder} hidden={lanes.length === 0} onScroll={() => drawn.current()}>
        <div className="dope-stage" style={{ height: canvasPx }}>
          <canvas ref={canvas} tabIndex={0} data-testid="dopesheet" style={{ width, height: canvasPx }}
            aria-label={`Dope sheet: ${plural(lanes.length, 'row')}, ${plural(keyCount, 'key')}`}
            data-x0={axis.xOf(0)} data-px-per-sec={axis.xOf(1) - axis.xOf(0)} data-fps={project.fps} data-row-px={ROW_PX} data-ruler-px={RULER_PX}
            onPointerDown={onDown} onPointerMove={onMove} onPointerUp={onUp} onPointerCancel={onUp} />
          <div className="dope-slide" style={{ left: LABEL_PX - 6, top: RULER_PX, width: Math.max(0, width - LABEL_PX + 6), height: Math.max(0, canvasPx - RULER_PX) }}>
            <canvas ref={slider} data-testid="dopesheet-slide" style={{ display: 'none', left: 6, width: Math.max(0, 3 * width - LABEL_PX), height: Math.max(0, canvasPx - RULER_PX) }} />
          </div>
          <DopePlayhead xOf={axis.xOf} heightPx={canvasPx} />
        </div>
        <div style={{ height: Math.max(0, contentPx - canvasPx) }} />
        <DopeRowList rows={listRows} fps={project.fps} />
      </div>
    </section>
  );
}

/**
 * The playhead's line over the sheet: an element of its own that follows the playhead, so
 * playback moves a line and draws no sheet (10 000 keys drawn a frame cost 16 ms).
 */
function DopePlayhead({ xOf, heightPx }: { xOf: (timeSec: number) => number; heightPx: number }) {
  const x = Math.round(xOf(usePlayhead()));
  return <div className="dope-playhead" data-testid="dopesheet-playhead" style={{ height: heightPx, transform: `translateX(${x}px)`, display: x >= LABEL_PX - 1 ? 'block' : 'none' }} />;
}

/** A drag of keys in time: where it started, the whole frames moved so far and shown, and the layer that slides them. */
interface KeyDrag {
  readonly x0: number;
  readonly base: Project;
  readonly refs: LaneKeyRef[];
  /** The pointer's move in frames, and the move the project took (a move that puts two keys of a track on one frame is not taken). */
  frames: number;
  shown: number;
  /** The earliest selected key's time: a move that puts it before 0 stops it there, and the sheet is drawn whole. */
  readonly earliestSec: number;
  /** The selected keys' layer: the view it was drawn for, and the move then. */
  layer: { view: string; frames: number } | null;
}

/** The earliest time among the keys `refs` names. */
function earliest(lanes: readonly Extract<DopeRow, { kind: 'lane' }>[], refs: readonly LaneKeyRef[]): number {
  const ids = keyIdsByRow(refs, (r) => r.laneId, (r) => r.keyId);
  let out = Infinity;
  for (const { lane } of lanes) {
    const picked = ids.get(lane.id);
    if (picked) for (const k of lane.keys) if (picked.has(k.id) && k.timeSec < out) out = k.timeSec;
  }
  return out;
}

/** A canvas's 2D context sized to its CSS box at the screen's pixel ratio, drawing in CSS pixels; kept on the CPU (it is read back to stamp). */
function context2d(element: HTMLCanvasElement, widthPx: number, heightPx: number): CanvasRenderingContext2D | null {
  const ctx = element.getContext('2d', { willReadFrequently: true });
  if (!ctx) return null;
  const dpr = window.devicePixelRatio || 1;
  if (element.width !== Math.round(widthPx * dpr) || element.height !== Math.round(heightPx * dpr)) {
    element.width = Math.round(widthPx * dpr);
    element.height = Math.round(heightPx * dpr);
  }
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return ctx;
}

/**
 * The rows in words, for screen readers and tests (the canvas has no elements): each row's
 * label, its key count and (a dozen or fewer) frames, its key times as data-key-frames, in
 * the canvas's order. Not drawn; a text that changes with every key moved of 10 000 would
 * cost a layout a drag step.
 */
const DopeRowList = memo(function DopeRowList({ rows, fps }: { rows: readonly DopeRow[]; fps: number }) {
  return (
    <ol className="visually-hidden" data-testid="dope-rows">
      {rows.map((row) => (row.kind === 'group'
        ? <li key={row.id} data-testid={`dope-group-${row.id}`}>{row.label}</li>
        : <DopeRowItem key={row.lane.id} laneId={row.lane.id} label={row.label} keys={row.lane.keys} fps={fps} />))}
    </ol>
  );
});

/** One lane's line, made again only when its keys change (a drag of a few rows leaves the rest). */
const DopeRowItem = memo(function DopeRowItem({ laneId, label, keys, fps }: { laneId: string; label: string; keys: Lane['keys']; fps: number }) {
  return (
    <li data-testid={`dope-row-${laneId}`} data-key-frames={keys.map((k) => k.timeSec).join(' ')}>
      {label}: {plural(keys.length, 'key')}{keys.length <= 12 ? ` at frames ${keys.map((k) => formatNumber(k.timeSec * fps, 1)).join(', ')}` : ''}
    </li>
  );
});
