import { useCallback, useEffect, useMemo, useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';
import {
  HANDLE_TYPES, KEY_INTERPOLATIONS, moveGraphKey, setKeyHandle, setKeysHandleType, setKeysInterpolation, trackCurve,
  deleteKeys, type KeyRef, type Project, type TrackDoc,
} from '../../../document/index';
import { useEditor, usePlayhead, useProject, useSession, useViewSetting } from '../../kit/editorContext';
import { formatNumber, gridStep } from '../../kit/format';
import { timeAxis, TIME_MARGIN, zoomWindow } from '../../kit/timeAxis';
import { useElementSize } from '../../kit/useElementSize';
import { GraphKeys, keyNear, keySquares, keyTitle, valueOrigin, type KeyPress } from './GraphKeys';
import { keyIdsByRow, keysStillThere, plural } from './rows';

const COLOURS = ['#ff6b6b', '#4dabf7', '#69db7c', '#ffd43b', '#da77f2', '#ffa94d', '#63e6be', '#a9e34b'];
const MAX_CURVES = 16, TOP_PX = 18, BOTTOM_PX = 16;
const NO_KEYS: ReadonlySet<string> = new Set();
/** How far past the time axis's ends the plot shows: half a key and its edge. */
const PLOT_PAD_PX = 5;

/**
 * A curve as an SVG path in its own units (time, value from its first key's: valueOrigin),
 * exactly: each segment the engine's Bezier (segmentInto) as a C, a constant one held then
 * stepped, the first and last values held out to the shot's ends. Drawn in a group mapped to
 * pixels with a stroke that does not scale, it is made once a track: zooming and panning only
 * change the group's mapping.
 */
const curvePaths = new WeakMap<TrackDoc, { durationSec: number; d: string }>();
function curvePath(track: TrackDoc, durationSec: number): string {
  const kept = curvePaths.get(track);
  if (kept?.durationSec === durationSec) return kept.d;
  const curve = trackCurve(track), keys = track.keys, p = new Float64Array(8), v0 = valueOrigin(track);
  let d = `M${Math.min(0, keys[0]!.timeSec)} 0H${keys[0]!.timeSec}`;
  for (let k = 0; k + 1 < keys.length; k++) {
    curve.segmentInto(k, p);
    d += keys[k]!.interpolation === 'constant' ? `H${p[6]}V${keys[k + 1]!.value - v0}` : `C${p[2]} ${p[3] - v0} ${p[4]} ${p[5] - v0} ${p[6]} ${p[7] - v0}`;
  }
  d += `H${Math.max(durationSec, keys[keys.length - 1]!.timeSec)}`;
  curvePaths.set(track, { durationSec, d });
  return d;
}

/** A curve's keys in its own units (time, value less valueOrigin) and their ids, as the curve's data attributes: where tests and tools find a key. */
const keyData = new WeakMap<TrackDoc, { ids: string; keys: string }>();
function keysOf(track: TrackDoc): { ids: string; keys: string } {
  let made = keyData.get(track);
  if (!made) {
    const v0 = valueOrigin(track);
    keyData.set(track, (made = { ids: track.keys.map((k) => k.id).join(' '), keys: track.keys.map((k) => `${k.timeSec} ${k.value - v0}`).join(' ') }));
  }
  return made;
}

/** Each curve's own value range, for Normalize (each drawn in [-1, 1]) and for framing; kept a track (a zoom keeps every track). */
const rangeCache = new WeakMap<TrackDoc, { durationSec: number; range: [number, number] }>();
function rangeOf(track: TrackDoc, durationSec: number): [number, number] {
  const kept = rangeCache.get(track);
  if (kept?.durationSec === durationSec) return kept.range;
  const range = valueRange(track, durationSec);
  rangeCache.set(track, { durationSec, range });
  return range;
}

function valueRange(track: TrackDoc, durationSec: number): [number, number] {
  const curve = trackCurve(track);
  const times = Array.from({ length: 201 }, (_, i) => (durationSec * i) / 200);
  const values = curve.sampleInto(times, new Float64Array(201));
  let lo = Math.min(...values), hi = Math.max(...values);
  for (const k of curve.keys) { lo = Math.min(lo, k.value + k.inHandle[1], k.value + k.outHandle[1]); hi = Math.max(hi, k.value + k.inHandle[1], k.value + k.outHandle[1]); }
  return hi - lo > 1e-12 ? [lo, hi] : [lo - 1, hi + 1];
}

/**
 * The graph editor: the value curves of the selected record's tracks (every track when none
 * is selected) on the shot's time axis, as Blender's. Drag a key in time (snapped to frames)
 * and value; a selected Bezier key shows its handles: drag one and the key's type follows
 * Blender's rules (auto becomes aligned, vector free). Interpolation and handle type are set
 * for the selected keys; Normalize draws every curve in [-1, 1]; Frame all / Frame selected;
 * the wheel zooms the values about the pointer, Ctrl+wheel the time, Shift+wheel pans in time.
 */
export function GraphEditorPanel() {
  const { store, fieldLabel } = useEditor();
  const project = useProject();
  const selection = useSession().selection;
  const [holder, [width, height]] = useElementSize<HTMLDivElement>();
  const [normalize, setNormalize] = useViewSetting<boolean>('graph.normalize', false);
  const [picked, setPicked] = useState<KeyRef[]>([]);
  // the unselected key under the pointer, for its curve's tooltip (those keys have no element of their own)
  const [hover, setHover] = useState<KeyRef | null>(null);
  const [frame, setFrame] = useState<{ lo: number; hi: number } | null>(null);
  const [span, setSpan] = useState<readonly [number, number] | null>(null);
  const drag = useRef<{ kind: 'key' | 'in' | 'out'; ref: KeyRef; base: Project } | null>(null);
  // the selection a curve: a curve's keys are made again only when its own selection changes
  const pickedByTrack = useMemo(() => keyIdsByRow(picked, (r) => r.trackId, (r) => r.keyId), [picked]);
  const pressNow = useRef<KeyPress>(() => {});
  const pressKey = useCallback<KeyPress>((event, kind, ref) => pressNow.current(event, kind, ref), []);
  // the wheel: its own listener (React's is passive); the handler of the last render
  const wheelNow = useRef<(event: WheelEvent) => void>(() => {});
  useEffect(() => {
    const element = holder.current;
    if (!element) return;
    const listener = (event: WheelEvent) => wheelNow.current(event);
    element.addEventListener('wheel', listener, { passive: false });
    return () => element.removeEventListener('wheel', listener);
    // again only when the view's element is another (the panel showed its empty message in between)
  }, [holder.current]);
  // the selected record's curves (a deformer, a path, a camera), else every one
  const recordId = selection?.recordId ?? null;
  const all = Object.values(project.tracks);
  const candidates = recordId && all.some((t) => t.target.recordId === recordId) ? all.filter((t) => t.target.recordId === recordId) : all;
  const shown = candidates.slice(0, MAX_CURVES);
  if (shown.length === 0) {
    return <EmptyGraph />;
  }
  const { refs: live, keys: liveKeys } = keysStillThere(picked, (r) => r.trackId, (r) => r.keyId, (trackId) => project.tracks[trackId]?.keys);
  const isPicked = (trackId: string, keyId: string) => pickedByTrack.get(trackId)?.has(keyId) === true;
  const ranges = new Map(shown.map((t) => [t.id, rangeOf(t, project.durationSec)] as const));
  // the value axis: each curve in [-1, 1] when normalized, else all of them (or the framed range)
  const norm = (t: TrackDoc, v: number) => { const [lo, hi] = ranges.get(t.id)!; return normalize ? (2 * (v - lo)) / (hi - lo) - 1 : v; };
  const denorm = (t: TrackDoc, y: number) => { const [lo, hi] = ranges.get(t.id)!; return normalize ? lo + ((y + 1) * (hi - lo)) / 2 : y; };
  const allLo = normalize ? -1 : Math.min(...[...ranges.values()].map((r) => r[0])), allHi = normalize ? 1 : Math.max(...[...ranges.values()].map((r) => r[1]));
  const [lo, hi] = frame ? [frame.lo, frame.hi] : [allLo - 0.08 * (allHi - allLo), allHi + 0.08 * (allHi - allLo)];
  const shownSpan = span && span[1] <= project.durationSec ? span : ([0, project.durationSec] as const);
  const axis = timeAxis(project.durationSec, project.fps, TIME_MARGIN.left, Math.max(60, width - TIME_MARGIN.left - TIME_MARGIN.right), 'frames', shownSpan);
  const plotH = Math.max(40, height - TOP_PX - BOTTOM_PX);
  const yOf = (v: number) => TOP_PX + ((hi - v) / (hi - lo)) * plotH;
  const valueAt = (y: number) => hi - ((y - TOP_PX) / plotH) * (hi - lo);
  /** The key drawn under (x, y) in the view's px, within the plot as it is clipped. */
  const keyAt = (x: number, y: number) => (x >= axis.leftPx - PLOT_PAD_PX && x <= axis.leftPx + axis.widthPx + PLOT_PAD_PX
    ? keyNear(shown, axis.xOf, (t, v) => yOf(norm(t, v)), x, y) : null);
  const local = (e: PointerEvent) => { const r = (e.currentTarget as Element).closest('svg[data-testid=graph]')!.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top] as const; };

  const press = (event: PointerEvent, kind: 'key' | 'in' | 'out', ref: KeyRef) => {
    if (event.button !== 0) return;
    event.stopPropagation();
    if (kind === 'key') setPicked(event.shiftKey ? (isPicked(ref.trackId, ref.keyId) ? live.filter((r) => r.keyId !== ref.keyId || r.trackId !== ref.trackId) : [...live, ref]) : [ref]);
    (event.currentTarget as Element).closest('svg[data-testid=graph]')!.setPointerCapture(event.pointerId);
    store.beginGesture(kind === 'key' ? 'Move a key' : 'Drag a handle');
    drag.current = { kind, ref, base: store.project };
  };
  const move = (event: PointerEvent) => {
    const d = drag.current;
    const [x, y] = local(event);
    if (!d) {
      const near = keyAt(x, y);
      if (near?.keyId !== hover?.keyId || near?.trackId !== hover?.trackId) setHover(near);
      return;
    }
    const track = d.base.tracks[d.ref.trackId]!;
    const key = track.keys.find((k) => k.id === d.ref.keyId)!;
    const value = denorm(track, valueAt(y));
    if (d.kind === 'key') {
      const timeSec = Math.round(axis.timeAt(x) * project.fps) / project.fps;
      store.updateGesture(() => moveGraphKey(d.base, track.id, key.id, timeSec, value));
    } else {
      store.updateGesture(() => setKeyHandle(d.base, track.id, key.id, d.kind as 'in' | 'out', [axis.timeAt(x) - key.timeSec, value - key.value]));
    }
  };
  pressNow.current = press;
  const hoverTitle = (track: TrackDoc) => {
    const k = hover?.trackId === track.id ? track.keys.find((key) => key.id === hover.keyId) : undefined;
    return k ? keyTitle(fieldLabel(project, track.target), k, project.fps) : `${fieldLabel(project, track.target)}: keys`;
  };
  // a press on the view: the key under it (the unselected ones have no element of their own), else the selection emptied
  const pressView = (event: PointerEvent) => {
    const [x, y] = local(event);
    const hit = keyAt(x, y);
    if (hit) press(event, 'key', hit);
    else if (event.button === 0) setPicked([]);
  };
  const up = () => { if (drag.current) { store.endGesture(); drag.current = null; } };
  /** The wheel zooms the values about the pointer, Ctrl+wheel the time, Shift+wheel pans in time (Blender's graph editor, its Ctrl for time). */
  wheelNow.current = (event: WheelEvent) => {
    event.preventDefault();
    const rect = holder.current!.getBoundingClientRect();
    const x = event.clientX - rect.left, y = event.clientY - rect.top;
    const delta = event.deltaY || event.deltaX, factor = Math.exp(delta / 500);
    const minSec = Math.min(project.durationSec, 4 / project.fps);
    if (event.ctrlKey || event.metaKey) {
      const next = zoomWindow(shownSpan, project.durationSec, factor, axis.timeAt(x), 0, minSec);
      setSpan(next[0] <= 0 && next[1] >= project.durationSec ? null : next);
    } else if (event.shiftKey) {
      const next = zoomWindow(shownSpan, project.durationSec, 1, shownSpan[0], (delta / 500) * (shownSpan[1] - shownSpan[0]), minSec);
      setSpan(next[0] <= 0 && next[1] >= project.durationSec ? null : next);
    } else {
      const at = valueAt(y), range = Math.max(1e-9, (hi - lo) * factor);
      const below = (at - lo) / (hi - lo);
      setFrame({ lo: at - below * range, hi: at - below * range + range });
    }
  };
  const frameSelected = () => {
    const values = live.map((r, i) => norm(project.tracks[r.trackId]!, liveKeys[i]!.value));
    if (values.length === 0) return;
    const a = Math.min(...values), b = Math.max(...values), pad = Math.max(1e-3, 0.2 * (b - a || Math.abs(a) || 1));
    setFrame({ lo: a - pad, hi: b + pad });
  };
  const onKeys = (event: KeyboardEvent) => {
    const target = event.target as HTMLElement;
    if (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA') return;
    if (event.key === 'Delete' || event.key === 'Backspace') {
      if (live.length) store.apply(`Delete ${plural(live.length, 'key')}`, (p) => deleteKeys(p, live.map((r) => ({ laneId: r.trackId, keyId: r.keyId }))));
      setPicked([]);
    } else if ((event.ctrlKey || event.metaKey) && event.key.toLowerCase() === 'a') {
      setPicked(shown.flatMap((t) => t.keys.map((k) => ({ trackId: t.id, keyId: k.id }))));
    } else if (event.key === 'Home') {
      setFrame(null);
      setSpan(null);
    } else return;
    // the graph's keys, never the selected deformer (the shell's Delete)
    event.preventDefault();
    event.stopPropagation();
  };
  // what the selected keys share, for the selects (blank when they differ)
  const common = <F extends 'interpolation' | 'handleType'>(field: F) => {
    const values = new Set(liveKeys.map((k) => k[field]));
    return values.size === 1 ? [...values][0]! : '';
  };
  const step = gridStep(plotH / (hi - lo), 30);
  const gridValues: number[] = [];
  for (let v = Math.ceil(lo / step) * step, n = 0; v <= hi && n < 60; v += step, n++) gridValues.push(v);
  // a curve's (time, value - valueOrigin) to the view's pixels: x = x0 + pxPerSec t; y = yOf(norm(v)),
  // linear in v: y(v0) + (y(v0 + 1) - y(v0)) (v - v0), worked out here in double precision
  const unitsToPx = (track: TrackDoc) => {
    const v0 = valueOrigin(track), y0 = yOf(norm(track, v0)), y1 = yOf(norm(track, v0 + 1));
    return `matrix(${axis.xOf(1) - axis.xOf(0)} 0 0 ${y1 - y0} ${axis.xOf(0)} ${y0})`;
  };
  return (
    <section className="panel graph-panel" aria-label="Graph editor" onKeyDown={onKeys}>
      <header className="panel-header">
        <h2>Graph</h2>
        <span className="muted" data-testid="graph-count">{shown.length < candidates.length ? `the first ${shown.length} of ${candidates.length} curves` : plural(shown.length, 'curve')}{live.length ? `; ${plural(live.length, 'key')} selected` : ''}</span>
        <label>Interpolation{' '}
          <select data-testid="graph-interpolation" value={common('interpolation')} disabled={!live.length} onChange={(e) => e.target.value && store.apply('Set interpolation', (p) => setKeysInterpolation(p, live, e.target.value as (typeof KEY_INTERPOLATIONS)[number]))}>
            <option value="">…</option>{KEY_INTERPOLATIONS.map((k) => <option key={k} value={k}>{k}</option>)}
          </select>
        </label>
        <label>Handles{' '}
          <select data-testid="graph-handle-type" value={common('handleType')} disabled={!live.length} onChange={(e) => e.target.value && store.apply('Set handle type', (p) => setKeysHandleType(p, live, e.target.value as (typeof HANDLE_TYPES)[number]))}>
            <option value="">…</option>{HANDLE_TYPES.map((k) => <option key={k} value={k}>{k}</option>)}
          </select>
        </label>
        <label><input type="checkbox" data-testid="graph-normalize" checked={normalize} onChange={(e) => { setNormalize(e.target.checked); setFrame(null); }} /> normalize</label>
        <span className="spacer" />
        <button type="button" data-testid="graph-frame-all" title="Every curve's values and the whole shot (Home); the wheel zooms the values, Ctrl+wheel the time, Shift+wheel pans" onClick={() => { setFrame(null); setSpan(null); }}>Frame all</button>
        <button type="button" data-testid="graph-frame-selected" disabled={!live.length} onClick={frameSelected}>Frame selected</button>
      </header>
      <ul className="graph-legend" data-testid="graph-legend">
        {shown.map((track, c) => <li key={track.id}><span className="swatch" style={{ background: COLOURS[c % COLOURS.length] }} />{fieldLabel(project, track.target)}</li>)}
      </ul>
      <div className="graph-view" ref={holder}>
        {width > 0 && height > 0 && (
          <svg width={width} height={height} tabIndex={0} data-testid="graph" onPointerMove={move} onPointerUp={up} onPointerDown={pressView}>
            {gridValues.map((v) => (
              <g key={v}><line className="grid" x1={axis.leftPx} x2={axis.leftPx + axis.widthPx} y1={yOf(v)} y2={yOf(v)} />
                <text className="grid-label" x={4} y={yOf(v) + 3}>{formatNumber(v, Math.max(0, Math.ceil(-Math.log10(step))))}</text></g>
            ))}
            {axis.ticks.map((t) => <text key={t.timeSec} className="grid-label" x={t.xInPx + 2} y={height - 4}>{t.label}</text>)}
            <GraphPlayhead xOf={axis.xOf} heightPx={height} />
            {/* the plot: a viewport of its own clips the curves and keys to it (and half a key more, so a key at either end shows whole) */}
            <svg className="graph-plot" x={axis.leftPx - PLOT_PAD_PX} y={0} width={axis.widthPx + 2 * PLOT_PAD_PX} height={height}><g transform={`translate(${PLOT_PAD_PX - axis.leftPx} 0)`}>
            {/* every curve first, then every key and handle over them, so no curve hides a key */}
            {shown.map((track, c) => (
              <g key={track.id} transform={unitsToPx(track)}>
                <path className="graph-curve" d={curvePath(track, project.durationSec)} stroke={COLOURS[c % COLOURS.length]} data-testid={`graph-curve-${track.id}`}
                  data-key-ids={keysOf(track).ids} data-keys={keysOf(track).keys}><title>{fieldLabel(project, track.target)}</title></path>
              </g>
            ))}
            {/* the unselected keys, a path of squares a curve in pixels; the selected ones over them, elements in the curve's units (GraphKeys) */}
            {shown.map((track) => (
              <path key={track.id} className="graph-keys" data-testid={`graph-keys-${track.id}`}
                d={keySquares(track, pickedByTrack.get(track.id) ?? NO_KEYS, axis.xOf, (v) => yOf(norm(track, v)), axis.leftPx, axis.leftPx + axis.widthPx)}>
                <title>{hoverTitle(track)}</title>
              </path>
            ))}
            {shown.map((track) => (
              <g key={track.id} transform={unitsToPx(track)}>
                <GraphKeys track={track} picked={pickedByTrack.get(track.id)} label={fieldLabel(project, track.target)} fps={project.fps} onPress={pressKey} />
              </g>
            ))}
            </g></svg>
            {/* the selected Bezier keys' handles, over every key */}
            {shown.map((track) => {
              const ids = pickedByTrack.get(track.id);
              if (!ids) return null;
              const curve = trackCurve(track);
              return (
                <g key={track.id}>
                  {track.keys.map((k, i) => {
                    if (!ids.has(k.id) || k.interpolation !== 'bezier') return null;
                    const r = curve.keys[i]!, x = axis.xOf(k.timeSec), y = yOf(norm(track, k.value));
                    const ref = { trackId: track.id, keyId: k.id };
                    return (['in', 'out'] as const).map((side) => {
                      const h = side === 'in' ? r.inHandle : r.outHandle;
                      if ((side === 'in' && i === 0) || (side === 'out' && i === track.keys.length - 1)) return null;
                      const hx = axis.xOf(k.timeSec + h[0]), hy = yOf(norm(track, k.value + h[1]));
                      return (
                        <g key={`${k.id}-${side}`} className="graph-handle">
                          <line x1={x} y1={y} x2={hx} y2={hy} />
                          <circle cx={hx} cy={hy} r={4} data-testid={`graph-handle-${track.id}-${k.id}-${side}`} onPointerDown={(e) => press(e, side, ref)} />
                        </g>
                      );
                    });
                  })}
                </g>
              );
            })}
          </svg>
        )}
      </div>
    </section>
  );
}

/** The playhead's line: a component of its own, so playback moves a line and makes no curve again. */
function GraphPlayhead({ xOf, heightPx }: { xOf: (timeSec: number) => number; heightPx: number }) {
  const x = xOf(usePlayhead());
  return <line className="dope-playhead" x1={x} x2={x} y1={0} y2={heightPx} />;
}

function EmptyGraph() {
  return <section className="panel graph-panel" aria-label="Graph editor"><p className="muted hint panel-hint">Nothing is keyed yet: key a number (the diamond beside it, or I over it) and its curve shows here.</p></section>;
}
