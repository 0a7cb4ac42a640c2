import { useMemo, type PointerEvent } from 'react';
import {
  keyEulerAngles, moveRotationKeyTime, removeRotationKey, ROTATION_METHODS, ROTATION_TIMINGS, rotationKeyTimeRange, sampleMethods, setRotationEulerOrder,
  setRotationKeyAt, setRotationKeyEuler, setRotationKeyQuat, setRotationMethod, setRotationTiming,
  type EvaluatedObject, type Id, type Quat, type RotationDoc, type RotationMethod, type Vec3,
} from '../../../document/index';
import { axisAngleFromQuat, EULER_ORDERS, quatFromAxisAngle, rotateVector, type EulerOrder } from '../../../engine/index';
import { goToTime, useEditor, useEvaluated, useFocus, usePlayhead, useProject, useSession, useViewSetting } from '../../kit/editorContext';
import { EmptyPanel } from '../../kit/EmptyPanel';
import { formatNumber } from '../../kit/format';
import { NumberField } from '../../kit/NumberField';
import { TIME_MARGIN, timeAxis } from '../../kit/timeAxis';
import { useElementSize } from '../../kit/useElementSize';
import { useFleeting } from '../../kit/useFleeting';
import { useGestureDrag } from '../../kit/useGestureDrag';
import { AngularSpeedPlot } from './AngularSpeedPlot';
import { METHOD_COLORS, SphereView } from './SphereView';

export const METHOD_LABELS: Record<RotationMethod, string> = {
  lerp: 'Lerp (normalized)',
  slerp: 'Slerp (great arcs)',
  bezier: 'Bezier on the sphere',
  squad: 'Squad',
  c2: 'C2 (cumulative B-spline)',
  euler: 'Euler channels (spins past half a turn)',
};
const TIMING_LABELS: Record<RotationDoc['timing'], string> = {
  keys: 'Reach each key at its time',
  even: 'Even angular speed',
  'path-ease': 'Follow the speed ease',
};

const TIMELINE_HEIGHT = 44;
const SPHERE_SIZE = 240;
const SAMPLES = 240;
const NOSE = Float64Array.of(0, 0, 1);

/** Keys the object's orientation now at the playhead (I): the key there is replaced, or one is added. */
export function keyOrientationAtPlayhead(editor: ReturnType<typeof useEditor>, objectId: Id, orientation: Float64Array | null): void {
  const { store, session } = editor;
  if (!orientation) return;
  const timeSec = Math.min(store.project.durationSec, Math.max(0, session.playback.timeSec));
  const result = setRotationKeyAt(store.project, objectId, timeSec, Array.from(orientation) as Quat);
  if (!result.keyId) return;
  store.apply(`Key orientation at ${formatNumber(timeSec, 2)} s`, () => result.project);
  session.select({ family: 'rotation', recordId: objectId, keyId: result.keyId });
}

/**
 * The orientation track: keys on a time line (drag to move in time, snapped to frames;
 * click the line to scrub; I keys the orientation at the playhead; Delete removes the
 * selected key), the selected key typed as Euler degrees or axis and angle, the
 * interpolation method and how the track is timed; below, the angular speed on the same
 * time axis, and beside it where the nose points on a sphere.
 */
export function RotationPanel() {
  const { objectId } = useFocus();
  const evaluated = useEvaluated();
  const object = objectId ? evaluated.objects[objectId] : undefined;
  if (!objectId || !object) return <EmptyPanel className="rotation-panel" label="Rotation" text="Nothing in this project turns." />;
  return <RotationEditor objectId={objectId} object={object} />;
}

function RotationEditor({ objectId, object }: { objectId: Id; object: EvaluatedObject }) {
  const editor = useEditor();
  const { store, session } = editor;
  const project = useProject();
  const timeSec = usePlayhead();
  const selection = useSession().selection;
  const [units] = useViewSetting<'frames' | 'seconds'>('time.units', 'frames');
  const rotation = object.object.rotation;
  const durationSec = project.durationSec, fps = project.fps;
  const model = object.rotation;
  const orientation = useMemo(() => object.orientationAt(timeSec), [object, timeSec]);
  const [container, [width]] = useElementSize<HTMLDivElement>();
  const drag = useGestureDrag(store);
  const selectedKey = selection?.family === 'rotation' && selection.recordId === objectId ? selection.keyId : null;
  const onSelect = (keyId: Id | null) => session.select(keyId === null ? null : { family: 'rotation', recordId: objectId, keyId });

  const samples = sampleMethods(rotation, durationSec, object.motion.ease, SAMPLES);
  const keyForwards = useMemo(() => {
    const out = new Float64Array(rotation.keys.length * 3);
    rotation.keys.forEach((k, i) => rotateVector(out.subarray(i * 3, i * 3 + 3), k.q, NOSE));
    return out;
  }, [rotation.keys]);
  const currentForward = useMemo(() => (orientation ? rotateVector(new Float64Array(3), orientation, NOSE) : null), [orientation]);
  // with 'even' or 'path-ease' timing a key is reached where the pace puts it, not at its own time
  const keyedInTime = rotation.timing === 'keys';
  const late = rotation.keys.filter((k) => k.timeSec > durationSec + 1e-9).length;
  const shownTimes = keyedInTime ? rotation.keys.map((k) => k.timeSec) : (model.build?.keyTimesSec ?? rotation.keys.map((k) => k.timeSec));

  const plotWidth = Math.max(50, width - TIME_MARGIN.left - TIME_MARGIN.right);
  const axis = timeAxis(durationSec, fps, TIME_MARGIN.left, plotWidth, units);
  const toFrame = (t: number) => Math.round(t * fps) / fps;
  const local = (event: PointerEvent) => event.clientX - (event.currentTarget as Element).closest('svg')!.getBoundingClientRect().left;

  const onTimelineDown = (event: PointerEvent<SVGSVGElement>) => {
    if (event.button !== 0) return;
    drag.start(event, null, (move) => goToTime(store, session, axis.timeAt(local(move))));
    goToTime(store, session, axis.timeAt(local(event)));
  };
  const onKeyDown = (event: PointerEvent, keyId: Id, index: number) => {
    if (event.button !== 0) return;
    event.stopPropagation();
    onSelect(keyId);
    if (!keyedInTime) return;
    drag.start(event, `Move orientation key ${index + 1} in time`, (move) => {
      store.updateGesture((p) => moveRotationKeyTime(p, objectId, keyId, toFrame(axis.timeAt(local(move))), 1 / fps));
    });
  };

  const selectedIndex = rotation.keys.findIndex((k) => k.id === selectedKey);
  const key = selectedIndex >= 0 ? rotation.keys[selectedIndex] : undefined;
  const count = rotation.keys.length;
  // the selected key is drawn last, so a neighbour never hides it
  const order = rotation.keys.map((_, i) => i).sort((a, b) => (a === selectedIndex ? 1 : b === selectedIndex ? -1 : a - b));
  return (
    <section className="panel rotation-panel" aria-label="Rotation">
      <header className="panel-header">
        <h2>Rotation</h2>
        <label>
          Method{' '}
          <select value={rotation.method} data-testid="rotation-method" onChange={(e) => store.apply('Change rotation method', (p) => setRotationMethod(p, objectId, e.target.value as RotationMethod))}>
            {ROTATION_METHODS.map((m) => <option key={m} value={m}>{METHOD_LABELS[m]}</option>)}
          </select>
        </label>
        <label>
          Timing{' '}
          <select value={rotation.timing} data-testid="rotation-timing" onChange={(e) => store.apply('Change rotation timing', (p) => setRotationTiming(p, objectId, e.target.value as RotationDoc['timing']))}>
            {ROTATION_TIMINGS.map((t) => <option key={t} value={t}>{TIMING_LABELS[t]}</option>)}
          </select>
        </label>
        <button type="button" data-testid="rotation-key-now" disabled={!orientation} onClick={() => keyOrientationAtPlayhead(editor, objectId, orientation)}
          title="Key the orientation at the playhead (I)">Key at playhead</button>
        <span className="spacer" />
        <span className="method-legend">
          {ROTATION_METHODS.map((m) => <span key={m}><i className="swatch" style={{ background: METHOD_COLORS[m] }} /> {m}</span>)}
        </span>
      </header>
      {model.error && <p className="error" role="alert">{model.error.message}</p>}
      {count === 0 && (
        <p className="muted hint panel-hint">No orientation keys: the plane faces along the path. Press “Key at playhead” (I), or turn the plane with the rotation gizmo in the preview (Rotate, R), to key it.</p>
      )}
      {keyedInTime && late > 0 && (
        <p className="muted hint panel-hint" data-testid="keys-after-end">
          {late === 1 ? '1 key lies' : `${late} keys lie`} after the end ({formatNumber(durationSec, 2)} s) and {late === 1 ? 'is' : 'are'} not reached: lengthen the Duration (Speed tab) to play {late === 1 ? 'it' : 'them'}.
        </p>
      )}
      {count > 0 && !keyedInTime && (
        <p className="muted hint panel-hint">
          {rotation.timing === 'even' ? 'Even angular speed' : 'Following the speed ease'}: the keys are reached where the diamonds sit, so only their order counts; choose “Reach each key at its time” to place them in time.
        </p>
      )}
      <div className="rotation-body">
        <div className="rotation-time" ref={container}>
          {width > 0 && (
            <svg width={width} height={TIMELINE_HEIGHT} data-testid="rotation-timeline" onPointerDown={onTimelineDown} {...drag.handlers}>
              <rect className="ruler" x={TIME_MARGIN.left} y={4} width={plotWidth} height={TIMELINE_HEIGHT - 18} />
              {axis.ticks.map((tick) => <text key={tick.label} className="grid-label" x={tick.xInPx + 2} y={TIMELINE_HEIGHT - 3}>{tick.label}</text>)}
              <line className="playhead-line" x1={axis.xOf(timeSec)} x2={axis.xOf(timeSec)} y1={2} y2={TIMELINE_HEIGHT - 14} />
              {order.map((i) => {
                const k = rotation.keys[i]!;
                return (
                  <path key={k.id} className={`rotation-key${i === selectedIndex ? ' selected' : ''}${keyedInTime ? '' : ' paced'}`} data-testid={`rotation-key-${i}`}
                    d={`M${axis.xOf(shownTimes[i] ?? 0)},${8}l7,9l-7,9l-7,-9z`} onPointerDown={(e) => onKeyDown(e, k.id, i)}>
                    <title>{`Orientation key ${i + 1} at ${formatNumber(shownTimes[i] ?? 0, 3)} s (frame ${formatNumber((shownTimes[i] ?? 0) * fps, 1)})`}</title>
                  </path>
                );
              })}
            </svg>
          )}
          {key && (
            <RotationKeyInspector objectId={objectId} rotation={rotation} index={selectedIndex} fps={fps} movable={keyedInTime}
              onDelete={() => { store.apply(`Delete orientation key ${selectedIndex + 1}`, (p) => removeRotationKey(p, objectId, key.id)); onSelect(null); }} />
          )}
          {width > 0 && count >= 2 ? (
            <AngularSpeedPlot samples={samples} method={rotation.method} axis={axis} keyTimesSec={shownTimes} timeSec={timeSec} width={width} />
          ) : (
            <p className="muted hint panel-hint">The angular speed shows once there are two keys.</p>
          )}
        </div>
        <div className="rotation-sphere">
          <SphereView samples={samples} method={rotation.method} keyForwards={keyForwards} currentForward={currentForward}
            selectedKey={selectedIndex >= 0 ? selectedIndex : null} tickEvery={Math.max(1, Math.round(SAMPLES / 24))} size={SPHERE_SIZE} />
          <p className="muted hint">Where the nose points; ticks at equal time (bunched: slow turning). Ghosts: the other methods on the same keys.</p>
        </div>
      </div>
    </section>
  );
}

function RotationKeyInspector({ objectId, rotation, index, fps, onDelete, movable }: {
  objectId: Id; rotation: RotationDoc; index: number; fps: number; movable: boolean; onDelete: () => void;
}) {
  const { store } = useEditor();
  const { id: keyId, timeSec, q } = rotation.keys[index]!;
  const n = index + 1;
  const eulerOrder = rotation.eulerOrder;
  // the angles as typed (kept with the key), or read from its orientation nearest the key before
  const degrees = useMemo(() => keyEulerAngles(rotation)[index]!.map((r) => (r * 180) / Math.PI), [rotation, index]);
  const axis = new Float64Array(3);
  const angle = axisAngleFromQuat(axis, q);
  const setEuler = (d: number, value: number) => {
    const next = degrees.slice() as Vec3;
    next[d] = value;
    store.apply(`Set ${'xyz'[d]} angle of orientation key ${n}`, (p) => setRotationKeyEuler(p, objectId, keyId, next));
  };
  const setQuat = (label: string, next: Float64Array) => {
    const value = Array.from(next) as Quat;
    store.apply(label, (p) => setRotationKeyQuat(p, objectId, keyId, value));
  };
  const [refusal, setRefusal] = useFleeting<string>(5000);
  // a key stays a frame from its neighbours: the time field says so by its range
  const range = rotationKeyTimeRange(rotation, keyId, 1 / fps)!;
  const latest = Number.isFinite(range.latest) ? range.latest : 1e4;
  const setAxisAngle = (nextAxis: Float64Array, nextAngleRad: number) => {
    if (Math.hypot(...nextAxis) === 0) {
      setRefusal('The axis cannot be (0, 0, 0); kept the key as it was. Type the new component first, then zero the old one.');
      return;
    }
    setQuat(`Set axis and angle of orientation key ${n}`, quatFromAxisAngle(new Float64Array(4), nextAxis, nextAngleRad));
  };
  return (
    <div className="inspector rotation-inspector" data-testid="rotation-key-inspector">
      <div className="inspector-row">
        <strong>Orientation key {n}</strong>
        <NumberField label="time" unit="s" value={timeSec} min={range.earliest} max={Math.max(range.earliest, latest)} step={1 / fps} testId="rotation-key-time" disabled={!movable}
          onChange={(v) => store.apply(`Move orientation key ${n} in time`, (p) => moveRotationKeyTime(p, objectId, keyId, v, 1 / fps))} />
        <label>
          Euler{' '}
          <select value={eulerOrder} aria-label="Euler order" data-testid="euler-order" title="The order of this track's Euler angles: how they are typed, and what the Euler-channels method interpolates"
            onChange={(e) => store.apply('Change the Euler order', (p) => setRotationEulerOrder(p, objectId, e.target.value as EulerOrder))}>
            {EULER_ORDERS.map((o) => <option key={o} value={o}>{o}</option>)}
          </select>
        </label>
        {[0, 1, 2].map((d) => (
          <NumberField key={d} label={'xyz'[d]!} unit="°" value={degrees[d]!} step={1} digits={2} min={-36000} max={36000}
            testId={`euler-${'xyz'[d]}`} onChange={(v) => setEuler(d, v)} />
        ))}
        <button type="button" onClick={onDelete} title="Delete this key (Delete)">Delete</button>
      </div>
      <div className="inspector-row">
        <span className="row-label">Axis and angle</span>
        {[0, 1, 2].map((d) => (
          <NumberField key={d} label={`a${'xyz'[d]}`} value={axis[d]!} step={0.05} digits={3} min={-1} max={1} testId={`axis-${'xyz'[d]}`}
            onChange={(v) => { const next = axis.slice(); next[d] = v; setAxisAngle(next, angle); }} />
        ))}
        <NumberField label="angle" unit="°" value={(angle * 180) / Math.PI} step={1} digits={2} min={-36000} max={36000} testId="axis-angle"
          onChange={(v) => setAxisAngle(axis, (v * Math.PI) / 180)} />
        <span className="muted">{rotation.method === 'euler'
          ? 'Euler channels: each angle runs from key to key as typed, so 0° to 360° spins a whole turn.'
          : 'A key is an orientation: between keys the plane turns the shorter way (under half a turn); Euler channels spin further.'}</span>
        {refusal && <span className="error" role="alert" data-testid="axis-refusal">{refusal}</span>}
      </div>
    </div>
  );
}
