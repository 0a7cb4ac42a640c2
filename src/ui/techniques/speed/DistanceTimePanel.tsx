import { memo, useCallback, useEffect, useId, useMemo, useRef, useState, type PointerEvent } from 'react';
import {
  insertTimingKey, moveTimingKey, setPathKeyTime, timingKeyBounds, timingKeyValue,
  type Id, type TimingDoc, type TimingKeyList,
} from '../../../document/index';
import type { SpeedCurve } from '../../../engine/index';
import {
  evaluatedAtPlayhead, goToTime, useEditor, useEvaluatedValue, useFocus, usePlayhead, useProjectValue, useSession, useSettledValue, useViewSetting,
} from '../../kit/editorContext';
import { EmptyPanel } from '../../kit/EmptyPanel';
import { formatNumber } from '../../kit/format';
import { describeTimingProblem } from '../../kit/messages';
import { svgPolyline } from '../../kit/svgPath';
import { TIME_MARGIN, timeAxis, zoomWindow } from '../../kit/timeAxis';
import { useElementSize } from '../../kit/useElementSize';
import { BlockedMark, TimingKeyInspector, type Blocked } from './TimingKeyInspector';
import { PathKeyMarks, TimedPathKeys } from './PathKeyMarks';
import { SpeedHeader } from './SpeedHeader';
import { TimeGrid } from './TimeGrid';
import { useGestureDrag } from '../../kit/useGestureDrag';

const MARGIN = { ...TIME_MARGIN, top: 22, gap: 26, bottom: 10 };
const SAMPLES = 300;

/** The distance plot and the speed strip share the graph's height, about 2 : 1, at least 80 and 44 px. */
function plotHeights(graphHeightPx: number): { distance: number; velocity: number } {
  const free = Math.max(124, graphHeightPx - MARGIN.top - MARGIN.gap - MARGIN.bottom);
  const velocity = Math.max(44, Math.round(free * 0.36));
  return { distance: Math.max(80, free - velocity), velocity };
}


/**
 * Speed control: the distance-time graph s(t), and under it the velocity v(t) = ds/dt,
 * both over the motion's duration. An ease preset with its parameters, (t, s) keys to
 * drag, or (t, v) keys to draw speed directly. Where a drag asks for distance to go back
 * or speed below zero, the key stops and the graph marks the interval in red.
 */
export function DistanceTimePanel() {
  const { objectId } = useFocus();
  // the timing record (kept while it is not edited: a path key's drag leaves it as it is)
  const timing = useEvaluatedValue((evaluated) => (objectId ? evaluated.objects[objectId]?.object.timing ?? null : null));
  if (!objectId || !timing) return <EmptyPanel className="timing-panel" label="Speed control" text="Nothing in this project moves along a path." />;
  return <SpeedEditor objectId={objectId} timing={timing} />;
}

/**
 * Drawn again when the timing, its ease, the playhead or the graph's frame changes, not on
 * every step of a path key's drag: the path's keys along the distance follow the drag as
 * parts of their own (PathKeyMarks), and the numbers scaled by the path's length are readouts
 * that follow it when it rests or ends (issue 16, defect 10).
 */
const SpeedEditor = memo(function SpeedEditor({ objectId, timing }: { objectId: Id; timing: TimingDoc }) {
  const { store, session } = useEditor();
  const timeSec = usePlayhead();
  const selection = useSession().selection;
  const [units] = useViewSetting<'frames' | 'seconds'>('time.units', 'frames');
  // the ease of a timing record is kept while the record is (with key times it follows the path, live)
  const ease = useEvaluatedValue((evaluated) => evaluated.objects[objectId]?.motion.ease ?? null);
  const easeError = useEvaluatedValue((evaluated) => evaluated.objects[objectId]?.motion.easeError ?? null);
  const length = useSettledValue((evaluated) => evaluated.objects[objectId]?.path?.arcLength?.length ?? null);
  // (the hint of key-times timing only)
  const anyKeyTimed = useEvaluatedValue((evaluated) => timing.mode === 'key-times' && (evaluated.objects[objectId]?.path?.path.keys.some((k) => k.timeSec !== null) ?? false));
  const fps = useProjectValue((p) => p.fps);
  const duration = useProjectValue((p) => p.durationSec);
  const selected = selection?.family === 'speed' && selection.recordId === objectId ? selection : null;
  const onSelect = (list: TimingKeyList, keyId: Id | null) => session.select(keyId === null ? null : { family: 'speed', recordId: objectId, part: list, keyId });
  const [container, [width, graphHeight]] = useElementSize<HTMLDivElement>();
  const { distance: DISTANCE_HEIGHT, velocity: VELOCITY_HEIGHT } = plotHeights(graphHeight);
  const drag = useGestureDrag(store);
  const frozenScale = useRef<number | null>(null);
  const [blocked, setBlocked] = useState<Blocked | null>(null);
  const distanceScale = length ?? 1;
  const plotWidth = Math.max(50, width - MARGIN.left - MARGIN.right);
  const velocityTop = MARGIN.top + DISTANCE_HEIGHT + MARGIN.gap;
  const height = velocityTop + VELOCITY_HEIGHT + MARGIN.bottom;
  // the graph zooms and pans in time (wheel, Shift+wheel); a view of this panel, not of the project
  const [zoom, setZoom] = useState<[number, number] | null>(null);
  const shown: [number, number] = zoom && zoom[1] <= duration + 1e-9 ? zoom : [0, duration];
  // the same axis (and ticks) while only the path changes: the ruler is not drawn again then
  const axis = useMemo(() => timeAxis(duration, fps, MARGIN.left, plotWidth, units, shown), [duration, fps, plotWidth, units, shown[0], shown[1]]);
  const svg = useRef<SVGSVGElement>(null);
  const clipId = useId();
  const windowRef = useRef(shown);
  windowRef.current = shown;
  useEffect(() => {
    const element = svg.current;
    if (!element) return;
    const onWheel = (event: WheelEvent) => {
      event.preventDefault();
      const current = windowRef.current;
      const secPerPx = (current[1] - current[0]) / plotWidth;
      const anchor = current[0] + (event.clientX - element.getBoundingClientRect().left - MARGIN.left) * secPerPx;
      const pan = event.shiftKey ? event.deltaY : event.deltaX;
      const factor = event.shiftKey ? 1 : Math.min(1.25, Math.max(0.8, Math.exp(event.deltaY * 0.0015)));
      const next = zoomWindow(current, duration, factor, Math.min(duration, Math.max(0, anchor)), pan * secPerPx, Math.max(2 / fps, 0.02));
      setZoom(next[0] <= 1e-9 && next[1] >= duration - 1e-9 ? null : next);
    };
    element.addEventListener('wheel', onWheel, { passive: false });
    return () => element.removeEventListener('wheel', onWheel);
  }, [plotWidth, duration, fps, width > 0]);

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
  const relativeMax = Math.max(1e-6, ...timing.velocityKeys.map((k) => k.v)) * 1.25;
  const actualMax = curve ? Math.max(1e-9, curve.vMax) * 1.15 : 1;
  const velocityAxisMax = velocityMode ? (frozenScale.current ?? relativeMax) : actualMax;

  // normalized time t to px and back, through the zoomed window (unclamped: the margins lie outside [0, 1])
  const xOf = (t: number) => axis.xOf(t * duration);
  const tOf = (x: number) => (shown[0] + ((x - MARGIN.left) / plotWidth) * (shown[1] - shown[0])) / duration;
  const sY = (s: number) => MARGIN.top + (1 - s) * DISTANCE_HEIGHT;
  const sOf = (y: number) => 1 - (y - MARGIN.top) / DISTANCE_HEIGHT;
  const vY = (v: number) => velocityTop + (1 - v / velocityAxisMax) * VELOCITY_HEIGHT;
  const vOf = (y: number) => (1 - (y - velocityTop) / VELOCITY_HEIGHT) * velocityAxisMax;

  const local = (event: PointerEvent): [number, number] => {
    const box = (event.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };
  const scrubTo = (x: number) => goToTime(store, session, Math.min(1, Math.max(0, tOf(x))) * duration);

  const onKeyDown = (event: PointerEvent, list: TimingKeyList, keyId: Id, index: number) => {
    if (event.button !== 0) return;
    event.stopPropagation();
    const key = timing[list].find((k) => k.id === keyId)!;
    const startPx = local(event);
    const startKey = [key.t, timingKeyValue(key)] as const;
    const velocityScale = relativeMax;
    frozenScale.current = list === 'velocityKeys' ? velocityScale : null;
    onSelect(list, keyId);
    drag.start(event, list === 'distanceKeys' ? `Move distance key ${index + 1}` : `Move velocity key ${index + 1}`, (move) => {
      const [x, y] = local(move);
      // Shift keeps the key on the axis the pointer has moved along most (time or value)
      let dx = x - startPx[0], dy = y - startPx[1];
      if (move.shiftKey) {
        if (Math.abs(dx) > Math.abs(dy)) dy = 0;
        else dx = 0;
      }
      const t = startKey[0] + ((dx / plotWidth) * (shown[1] - shown[0])) / duration;
      const value = startKey[1] - (dy / (list === 'distanceKeys' ? DISTANCE_HEIGHT : VELOCITY_HEIGHT)) * (list === 'distanceKeys' ? 1 : velocityScale);
      const current = store.project.objects[objectId]?.timing;
      const bounds = current ? timingKeyBounds(current, list, keyId) : null;
      if (!bounds) return;
      setBlocked(value < bounds.yMin - 1e-9 || value > bounds.yMax + 1e-9 ? {
        list, keyId,
        message: list === 'distanceKeys' ? 'Distance cannot go back here: that would need negative speed' : 'Speed cannot go below zero',
      } : null);
      store.updateGesture((p) => moveTimingKey(p, objectId, list, keyId, t, value));
    }, () => {
      frozenScale.current = null;
      setBlocked(null);
    });
  };

  /** A timed path key dragged in time (its distance is the path's: only its time moves). */
  const onPathKeyDown = (event: PointerEvent, keyId: Id, index: number) => {
    const object = evaluatedAtPlayhead(store, session).objects[objectId];
    const pathId = object?.object.pathId;
    const key = object?.path?.path.keys.find((k) => k.id === keyId);
    if (event.button !== 0 || !pathId || key?.timeSec == null) return;
    event.stopPropagation();
    session.select({ family: 'path', recordId: pathId, keyId });
    const startPx = local(event)[0], startSec = key.timeSec;
    drag.start(event, `Move key ${index + 1} in time`, (move) => {
      const timeSec = Math.round((startSec + ((local(move)[0] - startPx) / plotWidth) * (shown[1] - shown[0])) * fps) / fps;
      store.updateGesture((p) => setPathKeyTime(p, pathId, keyId, Math.min(duration, Math.max(0, timeSec)), 1 / fps));
    });
  };

  const onDown = (event: PointerEvent<SVGSVGElement>) => {
    if (event.button !== 0) return;
    const [x, y] = local(event);
    const t = tOf(x);
    if (y < MARGIN.top || t < 0 || t > 1 || timing.mode === 'preset' || timing.mode === 'key-times') {
      // the ruler (and the whole graph in preset mode) scrubs time
      drag.start(event, null, (move) => scrubTo(local(move)[0]));
      scrubTo(x);
      return;
    }
    const list: TimingKeyList = timing.mode === 'distance-time' ? 'distanceKeys' : 'velocityKeys';
    const inDistance = y <= MARGIN.top + DISTANCE_HEIGHT;
    if ((list === 'distanceKeys') !== inDistance) return;
    const value = list === 'distanceKeys' ? sOf(y) : vOf(y);
    const result = insertTimingKey(store.project, objectId, list, t, value);
    if (!result.keyId) return;
    store.apply(list === 'distanceKeys' ? 'Add distance key' : 'Add velocity key', () => result.project);
    onSelect(list, result.keyId);
    const added = result.project.objects[objectId]!.timing[list].find((k) => k.id === result.keyId)!;
    if (timingKeyValue(added) !== value) {
      // the key went in at the nearest value that keeps the speed non-negative: say so
      setBlocked({ list, keyId: result.keyId, message: list === 'distanceKeys' ? 'Placed at the limit: distance cannot go back, that would need negative speed' : 'Speed cannot go below zero' });
      window.setTimeout(() => setBlocked(null), 1500);
    }
  };

  // the curves' path data, drawn again only when the curve or the graph's frame changes (not when the path is dragged)
  const frameKey = `${plotWidth} ${DISTANCE_HEIGHT} ${VELOCITY_HEIGHT} ${shown[0]} ${shown[1]} ${velocityAxisMax}`;
  const distancePath = useMemo(() => (curve ? svgPolyline(SAMPLES + 1, (i) => xOf(i / SAMPLES), (i) => sY(curve.s[i]!)) : ''), [curve, frameKey]);
  const velocityPath = useMemo(() => (curve && !velocityMode ? svgPolyline(SAMPLES + 1, (i) => xOf(i / SAMPLES), (i) => vY(curve.v[i]!)) : ''), [curve, frameKey, velocityMode]);
  const relativePath = velocityMode ? relativeVelocityPath(timing, ease, xOf, vY) : '';
  const t = duration > 0 ? timeSec / duration : 0;
  const wholeTime = useCallback(() => setZoom(null), []);
  const selectedList = selected?.part as TimingKeyList | undefined;
  const showingSelected = selected && selectedList && timing.mode === (selectedList === 'distanceKeys' ? 'distance-time' : 'velocity-time')
    && timing[selectedList].some((k) => k.id === selected.keyId);

  return (
    <section className="panel timing-panel" aria-label="Speed control">
      <SpeedHeader objectId={objectId} timing={timing} duration={duration} fps={fps} zoomed={zoom !== null} onWholeTime={wholeTime} />
      {/* the rows are always there, so a message or a selection never moves the graph under the pointer */}
      <p className={easeError ? 'error status-line' : 'muted status-line'} role={easeError ? 'alert' : undefined}>
        {easeError ? describeTimingProblem(easeError)
          : velocityMode && ease && length !== null && curve
            ? `Scaled to cover ${formatNumber(length, 2)} units in ${formatNumber(duration, 2)} s: average ${formatNumber(length / duration, 2)} units/s, peak ${formatNumber((curve.vMax * length) / duration, 2)} units/s.`
            : '\u00a0'}
      </p>
      {showingSelected ? (
        <TimingKeyInspector objectId={objectId} list={selectedList!} keyId={selected!.keyId!} length={length} ease={ease} />
      ) : (
        <div className="inspector-row timing-inspector muted" data-testid="timing-key-hint">
          {timing.mode === 'preset'
            ? 'Choose an ease and shape it with its parameters, or switch to distance or velocity keys to draw the motion yourself. Drag the graph to scrub.'
            : timing.mode === 'key-times'
              ? (anyKeyTimed
                ? 'The motion passes each timed path key (diamonds) at its time; drag one sideways to retime it. Select a key in the Path panel to pin or free it.'
                : 'No path key has a time yet: select a key in the Path panel and pin it to a frame. Untimed, the motion runs at constant speed.')
            : `Click the graph to add a key; click a key to type its time and ${timing.mode === 'distance-time' ? 'distance' : 'speed'}; Delete removes it.`}
        </div>
      )}
      <div className="timing-graph" ref={container}>
        {width > 0 && (
          <svg ref={svg} width={width} height={height} data-testid="timing-graph" data-window={shown.map((x) => formatNumber(x, 4)).join(' ')} onPointerDown={onDown} {...drag.handlers}>
            <defs>
              <clipPath id={clipId}><rect x={MARGIN.left - 7} y={0} width={plotWidth + 7 + MARGIN.right} height={height} /></clipPath>
              <clipPath id={`${clipId}-plot`}><rect x={MARGIN.left} y={0} width={plotWidth} height={height} /></clipPath>
            </defs>
            <rect className="ruler" x={MARGIN.left} y={0} width={plotWidth} height={MARGIN.top - 4}><title>Drag to scrub time</title></rect>
            <TimeGrid ticks={axis.ticks} top={MARGIN.top} bottom={velocityTop + VELOCITY_HEIGHT} right={MARGIN.left + plotWidth} />
            {[0, 0.25, 0.5, 0.75, 1].map((s) => (
              <g key={s}>
                <line className={s === 0 ? 'axis' : 'grid'} x1={MARGIN.left} x2={MARGIN.left + plotWidth} y1={sY(s)} y2={sY(s)} />
                <text className="grid-label" x={4} y={sY(s) + 4}>{formatNumber(s * distanceScale, 2)}</text>
              </g>
            ))}
            <text className="axis-title" x={4} y={MARGIN.top - 8}>{length ? 'distance' : 'fraction'}</text>
            <line className="axis" x1={MARGIN.left} x2={MARGIN.left + plotWidth} y1={velocityTop + VELOCITY_HEIGHT} y2={velocityTop + VELOCITY_HEIGHT} />
            <text className="axis-title" x={4} y={velocityTop - 8}>{velocityMode ? 'drawn speed (relative)' : length ? 'speed (units/s)' : 'speed'}</text>
            {/* the peak speed, where it is: the strip's top is a little above it */}
            {curve && !velocityMode && (
              <g className="peak-speed" data-testid="peak-speed">
                <line x1={MARGIN.left} x2={MARGIN.left + plotWidth} y1={vY(curve.vMax)} y2={vY(curve.vMax)} />
                <text className="grid-label" x={4} y={vY(curve.vMax) + 4}>{formatNumber((curve.vMax * distanceScale) / duration, 2)}</text>
              </g>
            )}
            {velocityMode && <text className="grid-label" x={4} y={velocityTop + 10}>{formatNumber(velocityAxisMax, 2)}</text>}
            {blocked && <BlockedMark blocked={blocked} timing={timing} xOf={xOf} top={blocked.list === 'distanceKeys' ? MARGIN.top : velocityTop}
              height={blocked.list === 'distanceKeys' ? DISTANCE_HEIGHT : VELOCITY_HEIGHT} />}
            <g clipPath={`url(#${clipId})`}>
            <g clipPath={`url(#${clipId}-plot)`}>
              <path className="ease-curve" d={distancePath} data-testid="distance-curve" />
              <path className="velocity-curve" d={velocityMode ? relativePath : velocityPath} data-testid="velocity-curve" />
            </g>
            {/* where the path's keys fall along the distance (every mode): a dashed line and the key's number */}
            <PathKeyMarks objectId={objectId} yOf={sY} left={MARGIN.left} width={plotWidth} />
            {timing.mode === 'key-times' && <TimedPathKeys objectId={objectId} xOf={xOf} yOf={sY} duration={duration} fps={fps} onDown={onPathKeyDown} />}
            {/* the playhead under the keys: a key under it can still be grabbed */}
            {t >= 0 && t <= 1 && (
              <g className="playhead">
                <line x1={xOf(t)} x2={xOf(t)} y1={0} y2={velocityTop + VELOCITY_HEIGHT} />
                {curve && <circle cx={xOf(t)} cy={sY(ease!(t))} r={4} />}
              </g>
            )}
            {timing.mode === 'distance-time' && timing.distanceKeys.map((key, i) => (
              <circle key={key.id} className={`timing-key${selected?.keyId === key.id && selectedList === 'distanceKeys' ? ' selected' : ''}`}
                cx={xOf(key.t)} cy={sY(key.s)} r={6} data-testid={`distance-key-${i}`} onPointerDown={(e) => onKeyDown(e, 'distanceKeys', key.id, i)}>
                <title>{`t ${formatNumber(key.t * duration, 2)} s, s ${formatNumber(key.s * distanceScale, 2)}`}</title>
              </circle>
            ))}
            {velocityMode && timing.velocityKeys.map((key, i) => (
              <circle key={key.id} className={`timing-key${selected?.keyId === key.id && selectedList === 'velocityKeys' ? ' selected' : ''}`}
                cx={xOf(key.t)} cy={vY(key.v)} r={6} data-testid={`velocity-key-${i}`} onPointerDown={(e) => onKeyDown(e, 'velocityKeys', key.id, i)}>
                <title>{`t ${formatNumber(key.t * duration, 2)} s, relative speed ${formatNumber(key.v, 2)}`}</title>
              </circle>
            ))}
            </g>
            {blocked && <text className="blocked-text" x={MARGIN.left + 8} y={(blocked.list === 'distanceKeys' ? MARGIN.top : velocityTop) + 16}>{blocked.message}</text>}
          </svg>
        )}
      </div>
    </section>
  );
});

/**
 * The drawn speed shape, as the engine interpolates it: its velocity ease is v(t) / area,
 * and at any key v(t_k) = v_k, so area = v_k / velocity(t_k) (taken at the fastest key).
 */
function relativeVelocityPath(timing: TimingDoc, ease: SpeedCurve | null, xOf: (t: number) => number, vY: (v: number) => number): string {
  if (!ease) return '';
  const fastest = timing.velocityKeys.reduce((a, b) => (b.v > a.v ? b : a));
  const area = fastest.v / ease.velocity(fastest.t);
  if (!Number.isFinite(area)) return '';
  return svgPolyline(SAMPLES + 1, (i) => xOf(i / SAMPLES), (i) => vY(ease.velocity(i / SAMPLES) * area));
}
