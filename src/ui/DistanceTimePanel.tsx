import { useMemo, useRef, useState, type PointerEvent } from 'react';
import {
  EASE_PRESETS, insertTimingKey, moveTimingKey, setDuration, setFps, setPreset, setTimingMode, timingKeyBounds, timingKeysFromPreset,
  type EasePreset, type ProjectStore, type TimingDoc, type TimingKeyList,
} from '../document/index';
import type { SpeedCurve } from '../engine/index';
import { releaseFocus } from './focus';
import { useElementSize } from './useElementSize';
import { NumberField, RangeField } from './NumberField';
import { formatNumber, gridStep } from './viewMath';

export type TimingSelection = { list: TimingKeyList; index: number } | null;

export interface DistanceTimePanelProps {
  store: ProjectStore;
  timing: TimingDoc;
  fps: number;
  ease: SpeedCurve | null;
  easeError: string | null;
  /** Path length, to label distance in scene units; null when there is no path. */
  length: number | null;
  timeSec: number;
  onScrub: (timeSec: number) => void;
  selected: TimingSelection;
  onSelect: (selection: TimingSelection) => void;
}

const PRESET_LABELS: Record<EasePreset, string> = {
  linear: 'Linear (constant speed)',
  sine: 'Sine ease-in/ease-out',
  'sine-piecewise': 'Sine with constant-speed middle',
  cubic: 'Single cubic',
  'constant-acceleration': 'Constant acceleration',
};
const MODES: { mode: TimingDoc['mode']; label: string; hint: string }[] = [
  { mode: 'preset', label: 'Ease', hint: 'One of the chapter\'s eases, shaped by its parameters' },
  { mode: 'distance-time', label: 'Distance keys', hint: 'Drag (t, s) keys; click the graph to add one; the curve through them never runs backwards' },
  { mode: 'velocity-time', label: 'Velocity keys', hint: 'Draw the speed over time; it is scaled so the whole path is covered in the duration' },
];

const MARGIN = { left: 52, right: 14, top: 22, gap: 26 };
const DISTANCE_HEIGHT = 150;
const VELOCITY_HEIGHT = 80;
const SAMPLES = 300;

/** A key being dragged: where the pointer and the key started, so the key moves by the pointer's motion, not to it. */
interface Drag { list: TimingKeyList; index: number; velocityScale: number; startPx: [number, number]; startKey: [number, number] }

/**
 * Speed control: the distance-time graph s(t), and under it the velocity v(t) = ds/dt,
 * both over the motion's duration. An ease preset with its parameters, (t, s) keys to
 * drag, or (t, v) keys to draw speed directly. Where a drag asks for distance to go back
 * or speed below zero, the key stops and the graph marks the interval in red.
 */
export function DistanceTimePanel(props: DistanceTimePanelProps) {
  const { store, timing, fps, ease, easeError, length, timeSec, onScrub, selected, onSelect } = props;
  const [container, [width]] = useElementSize<HTMLDivElement>();
  const drag = useRef<Drag | null>(null);
  const scrubbing = useRef(false);
  const [blocked, setBlocked] = useState<{ list: TimingKeyList; index: number; message: string } | null>(null);


  const duration = timing.durationSec;
  const distanceScale = length ?? 1;
  const plotWidth = Math.max(50, width - MARGIN.left - MARGIN.right);
  const velocityTop = MARGIN.top + DISTANCE_HEIGHT + MARGIN.gap;
  const height = velocityTop + VELOCITY_HEIGHT + 22;

  const curve = useMemo(() => {
    if (!ease) return null;
    const s = new Float64Array(SAMPLES + 1), v = new Float64Array(SAMPLES + 1);
    for (let i = 0; i <= SAMPLES; i++) {
      s[i] = ease(i / SAMPLES);
      v[i] = ease.velocity(i / SAMPLES);
    }
    return { s, v, vMax: Math.max(...v) };
  }, [ease]);

  // In velocity mode the strip shows the drawn (relative) speed, so a key stays under the pointer
  const velocityMode = timing.mode === 'velocity-time';
  const relativeMax = Math.max(1e-6, ...timing.velocityKeys.map((k) => k[1])) * 1.25;
  const actualMax = curve ? Math.max(1e-9, curve.vMax) * 1.15 : 1;
  const frozenScale = drag.current?.list === 'velocityKeys' ? drag.current.velocityScale : null;
  const velocityAxisMax = velocityMode ? (frozenScale ?? relativeMax) : actualMax;

  const xOf = (t: number) => MARGIN.left + t * plotWidth;
  const tOf = (x: number) => (x - MARGIN.left) / plotWidth;
  const sY = (s: number) => MARGIN.top + (1 - s) * DISTANCE_HEIGHT;
  const sOf = (y: number) => 1 - (y - MARGIN.top) / DISTANCE_HEIGHT;
  const vY = (v: number) => velocityTop + (1 - v / velocityAxisMax) * VELOCITY_HEIGHT;
  const vOf = (y: number) => (1 - (y - velocityTop) / VELOCITY_HEIGHT) * velocityAxisMax;

  const local = (event: PointerEvent): [number, number] => {
    const box = (event.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };

  const onKeyDown = (event: PointerEvent, list: TimingKeyList, index: number) => {
    releaseFocus();
    if (event.button !== 0) return;
    event.stopPropagation();
    (event.currentTarget as Element).closest('svg')!.setPointerCapture(event.pointerId);
    const key = timing[list][index]!;
    drag.current = { list, index, velocityScale: relativeMax, startPx: local(event), startKey: [key[0], key[1]] };
    onSelect({ list, index });
    store.beginGesture(list === 'distanceKeys' ? `Move distance key ${index + 1}` : `Move velocity key ${index + 1}`);
  };

  const onDown = (event: PointerEvent<SVGSVGElement>) => {
    releaseFocus();
    if (event.button !== 0) return;
    const [x, y] = local(event);
    const t = tOf(x);
    if (y < MARGIN.top || t < 0 || t > 1 || timing.mode === 'preset') {
      // the ruler (and the whole graph in preset mode) scrubs time
      scrubbing.current = true;
      event.currentTarget.setPointerCapture(event.pointerId);
      onScrub(Math.min(1, Math.max(0, t)) * duration);
      return;
    }
    const list: TimingKeyList = timing.mode === 'distance-time' ? 'distanceKeys' : 'velocityKeys';
    const inDistance = y <= MARGIN.top + DISTANCE_HEIGHT;
    if ((list === 'distanceKeys') !== inDistance) return;
    const value = list === 'distanceKeys' ? sOf(y) : vOf(y);
    const result = insertTimingKey(store.project, list, t, value);
    if (result.index < 0) return;
    store.apply(list === 'distanceKeys' ? 'Add distance key' : 'Add velocity key', () => result.project);
    onSelect({ list, index: result.index });
    if (result.project.timing[list][result.index]![1] !== value) {
      // the key went in at the nearest value that keeps the speed non-negative: say so
      setBlocked({ list, index: result.index, message: list === 'distanceKeys' ? 'Placed at the limit: distance cannot go back, that would need negative speed' : 'Speed cannot go below zero' });
      window.setTimeout(() => setBlocked(null), 1500);
    }
  };

  const onMove = (event: PointerEvent<SVGSVGElement>) => {
    const [x, y] = local(event);
    if (scrubbing.current) {
      onScrub(Math.min(1, Math.max(0, tOf(x))) * duration);
      return;
    }
    const d = drag.current;
    if (!d) return;
    // an undo or an edit in the middle of the drag ended its gesture: the drag ends with it
    if (!store.inGesture) {
      drag.current = null;
      setBlocked(null);
      return;
    }
    // Shift keeps the key on the axis the pointer has moved along most (time or value)
    let dx = x - d.startPx[0], dy = y - d.startPx[1];
    if (event.shiftKey) {
      if (Math.abs(dx) > Math.abs(dy)) dy = 0;
      else dx = 0;
    }
    const t = d.startKey[0] + dx / plotWidth;
    const value = d.startKey[1] - (dy / (d.list === 'distanceKeys' ? DISTANCE_HEIGHT : VELOCITY_HEIGHT)) * (d.list === 'distanceKeys' ? 1 : d.velocityScale);
    const bounds = timingKeyBounds(store.project.timing, d.list, d.index);
    if (value < bounds.yMin - 1e-9 || value > bounds.yMax + 1e-9) {
      setBlocked({
        list: d.list, index: d.index,
        message: d.list === 'distanceKeys'
          ? 'Distance cannot go back here: that would need negative speed'
          : 'Speed cannot go below zero',
      });
    } else {
      setBlocked(null);
    }
    store.updateGesture((project) => moveTimingKey(project, d.list, d.index, t, value));
  };

  const onUp = () => {
    if (drag.current) store.endGesture();
    drag.current = null;
    scrubbing.current = false;
    setBlocked(null);
  };

  const distancePath = curve ? pathOf(curve.s, (i) => xOf(i / SAMPLES), (s) => sY(s)) : '';
  const velocityPath = curve && !velocityMode ? pathOf(curve.v, (i) => xOf(i / SAMPLES), (v) => vY(v)) : '';
  const relativePath = velocityMode ? relativeVelocityPath(timing, ease, xOf, vY) : '';
  const t = duration > 0 ? timeSec / duration : 0;
  const timeStep = gridStep(plotWidth / duration, 60);
  const preset = timing.preset;
  const scrub = { onScrubStart: () => store.beginGesture('Drag ease parameter'), onScrubEnd: () => store.endGesture() };
  const presetEdit = (label: string, change: Parameters<typeof setPreset>[1]) => {
    if (store.inGesture) store.updateGesture((p) => setPreset(p, change));
    else store.apply(label, (p) => setPreset(p, change));
  };

  return (
    <section className="panel timing-panel" aria-label="Speed control">
      <header className="panel-header">
        <h2>Speed</h2>
        <div className="segmented" role="tablist">
          {MODES.map(({ mode, label, hint }) => (
            <button
              key={mode} type="button" role="tab" title={hint} aria-selected={timing.mode === mode}
              className={timing.mode === mode ? 'active' : ''} data-testid={`timing-mode-${mode}`}
              onClick={() => store.apply('Change speed control', (p) => setTimingMode(p, mode))}
            >
              {label}
            </button>
          ))}
        </div>
        {timing.mode !== 'preset' && (
          <button type="button" data-testid="keys-from-ease"
            title={`Replace these keys by the ease you had (${PRESET_LABELS[preset.kind]}), sampled at 9 equal times, to edit from there`}
            onClick={() => {
              const list = timing.mode === 'distance-time' ? 'distanceKeys' : 'velocityKeys';
              store.apply('Keys from the ease', (p) => timingKeysFromPreset(p, list));
              onSelect(null);
            }}>Keys from the ease</button>
        )}
        {timing.mode === 'preset' && (
          <select value={preset.kind} data-testid="ease-preset" onChange={(e) => presetEdit('Change ease', { kind: e.target.value as EasePreset })}>
            {EASE_PRESETS.map((kind) => <option key={kind} value={kind}>{PRESET_LABELS[kind]}</option>)}
          </select>
        )}
        {timing.mode === 'preset' && preset.kind === 'sine-piecewise' && (
          <>
            <RangeField label="k1" testId="ease-k1" value={preset.k1} onChange={(v) => presetEdit('Set k1', { k1: v })} scrub={scrub} />
            <RangeField label="k2" testId="ease-k2" value={preset.k2} onChange={(v) => presetEdit('Set k2', { k2: v })} scrub={scrub} />
          </>
        )}
        {timing.mode === 'preset' && preset.kind === 'constant-acceleration' && (
          <>
            <RangeField label="t1" testId="ease-t1" value={preset.t1} onChange={(v) => presetEdit('Set t1', { t1: v })} scrub={scrub} />
            <RangeField label="t2" testId="ease-t2" value={preset.t2} onChange={(v) => presetEdit('Set t2', { t2: v })} scrub={scrub} />
          </>
        )}
        <span className="spacer" />
        <NumberField label="Duration" unit="s" value={duration} min={0.1} max={600} step={0.1} testId="duration"
          onChange={(v) => store.apply('Set duration', (p) => setDuration(p, v))} />
        <NumberField label="FPS" value={fps} min={1} max={240} step={1} digits={3} testId="fps"
          onChange={(v) => store.apply('Set frame rate', (p) => setFps(p, v))} />
      </header>
      {easeError && <p className="error" role="alert">{easeError}</p>}
      {/* the row is always there, so selecting a key never moves the graph under the pointer */}
      {timing.mode !== 'preset' && (selected && timing.mode === (selected.list === 'distanceKeys' ? 'distance-time' : 'velocity-time') && timing[selected.list][selected.index] ? (
        <TimingKeyInspector store={store} timing={timing} selection={selected} length={length} />
      ) : (
        <div className="inspector-row timing-inspector muted" data-testid="timing-key-hint">
          Click the graph to add a key; click a key to type its time and {timing.mode === 'distance-time' ? 'distance' : 'speed'}; Delete removes it.
        </div>
      ))}
      <div className="timing-graph" ref={container}>
        {width > 0 && (
          <svg width={width} height={height} data-testid="timing-graph" onPointerDown={onDown} onPointerMove={onMove} onPointerUp={onUp} onPointerCancel={onUp}>
            <rect className="ruler" x={MARGIN.left} y={0} width={plotWidth} height={MARGIN.top - 4}><title>Drag to scrub time</title></rect>
            {ticksBetween(0, duration, timeStep).map((sec) => {
              const x = xOf(sec / duration);
              const nearEnd = x > MARGIN.left + plotWidth - 30;
              return (
                <g key={sec}>
                  <line className="grid" x1={x} x2={x} y1={MARGIN.top} y2={velocityTop + VELOCITY_HEIGHT} />
                  <text className="grid-label" x={nearEnd ? x - 2 : x + 2} y={12} textAnchor={nearEnd ? 'end' : 'start'}>
                    {formatNumber(sec, decimalsFor(timeStep))}s
                  </text>
                </g>
              );
            })}
            {[0, 0.25, 0.5, 0.75, 1].map((s) => (
              <g key={s}>
                <line className={s === 0 ? 'axis' : 'grid'} x1={MARGIN.left} x2={MARGIN.left + plotWidth} y1={sY(s)} y2={sY(s)} />
                <text className="grid-label" x={4} y={sY(s) + 4}>{formatNumber(s * distanceScale, 2)}</text>
              </g>
            ))}
            <text className="axis-title" x={4} y={MARGIN.top - 8}>{length ? 'distance' : 'fraction'}</text>
            <line className="axis" x1={MARGIN.left} x2={MARGIN.left + plotWidth} y1={velocityTop + VELOCITY_HEIGHT} y2={velocityTop + VELOCITY_HEIGHT} />
            <text className="axis-title" x={4} y={velocityTop - 8}>{velocityMode ? 'drawn speed (relative)' : length ? 'speed (units/s)' : 'speed'}</text>
            <text className="grid-label" x={4} y={velocityTop + 10}>
              {formatNumber(velocityMode ? velocityAxisMax : (velocityAxisMax * distanceScale) / duration, 2)}
            </text>
            {blocked && <BlockedMark blocked={blocked} timing={timing} xOf={xOf} top={blocked.list === 'distanceKeys' ? MARGIN.top : velocityTop}
              height={blocked.list === 'distanceKeys' ? DISTANCE_HEIGHT : VELOCITY_HEIGHT} />}
            <path className="ease-curve" d={distancePath} data-testid="distance-curve" />
            <path className="velocity-curve" d={velocityMode ? relativePath : velocityPath} data-testid="velocity-curve" />
            {timing.mode === 'distance-time' && timing.distanceKeys.map(([kt, ks], i) => (
              <circle key={i} className={`timing-key${selected?.list === 'distanceKeys' && selected.index === i ? ' selected' : ''}`}
                cx={xOf(kt)} cy={sY(ks)} r={6} data-testid={`distance-key-${i}`} onPointerDown={(e) => onKeyDown(e, 'distanceKeys', i)}>
                <title>{`t ${formatNumber(kt * duration, 2)} s, s ${formatNumber(ks * distanceScale, 2)}`}</title>
              </circle>
            ))}
            {velocityMode && timing.velocityKeys.map(([kt, kv], i) => (
              <circle key={i} className={`timing-key${selected?.list === 'velocityKeys' && selected.index === i ? ' selected' : ''}`}
                cx={xOf(kt)} cy={vY(kv)} r={6} data-testid={`velocity-key-${i}`} onPointerDown={(e) => onKeyDown(e, 'velocityKeys', i)}>
                <title>{`t ${formatNumber(kt * duration, 2)} s, relative speed ${formatNumber(kv, 2)}`}</title>
              </circle>
            ))}
            {t >= 0 && t <= 1 && (
              <g className="playhead">
                <line x1={xOf(t)} x2={xOf(t)} y1={0} y2={velocityTop + VELOCITY_HEIGHT} />
                {curve && <circle cx={xOf(t)} cy={sY(ease!(t))} r={4} />}
              </g>
            )}
            {blocked && <text className="blocked-text" x={MARGIN.left + 8} y={(blocked.list === 'distanceKeys' ? MARGIN.top : velocityTop) + 16}>{blocked.message}</text>}
          </svg>
        )}
      </div>
      {velocityMode && ease && length !== null && (
        <p className="muted">
          Scaled to cover {formatNumber(length, 2)} units in {formatNumber(duration, 2)} s: average {formatNumber(length / duration, 2)} units/s,
          peak {formatNumber((curve!.vMax * length) / duration, 2)} units/s.
        </p>
      )}
    </section>
  );
}

/** Typed values for the selected speed key: its time in seconds, its distance (or relative speed). */
function TimingKeyInspector({ store, timing, selection, length }: {
  store: ProjectStore; timing: TimingDoc; selection: NonNullable<TimingSelection>; length: number | null;
}) {
  const { list, index } = selection;
  const [t, y] = timing[list][index]!;
  const bounds = timingKeyBounds(timing, list, index);
  const scale = list === 'distanceKeys' ? (length ?? 1) : 1;
  const label = list === 'distanceKeys' ? 'distance key' : 'velocity key';
  const set = (nextT: number, nextY: number) => store.apply(`Set ${label} ${index + 1}`, (p) => moveTimingKey(p, list, index, nextT, nextY));
  const fixedTime = bounds.tMin === bounds.tMax;
  return (
    <div className="inspector-row timing-inspector" data-testid="timing-key-inspector">
      <strong>{list === 'distanceKeys' ? 'Distance' : 'Velocity'} key {index + 1}</strong>
      <NumberField label="t" unit="s" value={t * timing.durationSec} disabled={fixedTime} testId="timing-key-t"
        min={bounds.tMin * timing.durationSec} max={bounds.tMax * timing.durationSec} step={1 / 24}
        onChange={(v) => set(v / timing.durationSec, y)} />
      <NumberField label={list === 'distanceKeys' ? 's' : 'speed'} value={y * scale} disabled={bounds.yMin === bounds.yMax} testId="timing-key-value"
        min={bounds.yMin * scale} max={Number.isFinite(bounds.yMax) ? bounds.yMax * scale : 1e6} step={list === 'distanceKeys' ? 0.1 : 0.05}
        onChange={(v) => set(t, v / scale)} />
      {fixedTime && <span className="muted">{list === 'distanceKeys' ? 'The first and last keys pin the start and the end.' : 'End keys stay at the start and the end in time.'}</span>}
    </div>
  );
}

function BlockedMark({ blocked, timing, xOf, top, height }: {
  blocked: { list: TimingKeyList; index: number }; timing: TimingDoc; xOf: (t: number) => number; top: number; height: number;
}) {
  const keys = timing[blocked.list];
  const from = keys[Math.max(0, blocked.index - 1)]![0];
  const to = keys[Math.min(keys.length - 1, blocked.index + 1)]![0];
  return <rect className="blocked" x={xOf(from)} y={top} width={xOf(to) - xOf(from)} height={height} data-testid="negative-speed-mark" />;
}

function pathOf(values: Float64Array, x: (i: number) => number, y: (value: number) => number): string {
  let d = '';
  for (let i = 0; i < values.length; i++) d += `${i === 0 ? 'M' : 'L'}${x(i).toFixed(1)},${y(values[i]!).toFixed(1)}`;
  return d;
}

/**
 * The drawn speed shape, as the engine interpolates it: its velocity ease is v(t) / area,
 * and at any key v(t_k) = v_k, so area = v_k / velocity(t_k) (taken at the fastest key).
 */
function relativeVelocityPath(timing: TimingDoc, ease: SpeedCurve | null, xOf: (t: number) => number, vY: (v: number) => number): string {
  if (!ease) return '';
  const fastest = timing.velocityKeys.reduce((a, b) => (b[1] > a[1] ? b : a));
  const area = fastest[1] / ease.velocity(fastest[0]);
  if (!Number.isFinite(area)) return '';
  let d = '';
  for (let i = 0; i <= SAMPLES; i++) {
    d += `${i === 0 ? 'M' : 'L'}${xOf(i / SAMPLES).toFixed(1)},${vY(ease.velocity(i / SAMPLES) * area).toFixed(1)}`;
  }
  return d;
}

function ticksBetween(from: number, to: number, step: number): number[] {
  const out: number[] = [];
  const first = Math.ceil(from / step - 1e-9);
  for (let k = 0; k < 500 && (first + k) * step <= to * (1 + 1e-9); k++) out.push((first + k) * step);
  return out;
}

/** Enough decimals to tell ticks `step` apart: 0.5 -> 1, 0.02 -> 2. */
function decimalsFor(step: number): number {
  return Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
}
