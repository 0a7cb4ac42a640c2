import {
  moveTimingKey, setDistanceSlopes, timingKeyBounds, timingKeyValue,
  type Id, type Project, type TimingDoc, type TimingKeyList,
} from '../../../document/index';
import type { SpeedCurve } from '../../../engine/index';
import { useEditor, useProject } from '../../kit/editorContext';
import { NumberField } from '../../kit/NumberField';

/** A drag stopped where it would need negative speed: the key, and what to say. */
export type Blocked = { list: TimingKeyList; keyId: Id; message: string };

/** Typed values for the selected speed key: its time in seconds, its distance (or relative speed). */
export function TimingKeyInspector({ objectId, list, keyId, length, ease }: {
  objectId: Id; list: TimingKeyList; keyId: Id; length: number | null; ease: SpeedCurve | null;
}) {
  const { store } = useEditor();
  const project = useProject();
  const timing = project.objects[objectId]!.timing;
  const index = timing[list].findIndex((k) => k.id === keyId);
  const key = timing[list][index]!;
  const bounds = timingKeyBounds(timing, list, keyId)!;
  const duration = project.durationSec;
  const y = timingKeyValue(key);
  const scale = list === 'distanceKeys' ? (length ?? 1) : 1;
  const label = list === 'distanceKeys' ? 'distance key' : 'velocity key';
  const set = (nextT: number, nextY: number) => store.apply(`Set ${label} ${index + 1}`, (p) => moveTimingKey(p, objectId, list, keyId, nextT, nextY));
  const fixedTime = bounds.tMin === bounds.tMax;
  return (
    <div className="inspector-row timing-inspector" data-testid="timing-key-inspector">
      <strong>{list === 'distanceKeys' ? 'Distance' : 'Velocity'} key {index + 1}</strong>
      <NumberField label="t" unit="s" value={key.t * duration} disabled={fixedTime} testId="timing-key-t"
        min={bounds.tMin * duration} max={bounds.tMax * duration} step={1 / project.fps}
        onChange={(v) => set(v / duration, y)} />
      <NumberField label={list === 'distanceKeys' ? 'distance' : 'speed'} value={y * scale} disabled={bounds.yMin === bounds.yMax} testId="timing-key-value"
        min={bounds.yMin * scale} max={Number.isFinite(bounds.yMax) ? bounds.yMax * scale : 1e6} step={list === 'distanceKeys' ? 0.1 : 0.05}
        onChange={(v) => set(key.t, v / scale)} />
      {fixedTime && list === 'distanceKeys' && <EndSpeedField objectId={objectId} project={project} end={index === 0 ? 'start' : 'end'} length={length} ease={ease} />}
      {fixedTime && <span className="muted">{list === 'distanceKeys' ? 'The first and last keys pin the start and the end.' : 'End keys stay at the start and the end in time.'}</span>}
    </div>
  );
}

/**
 * The speed the distance curve starts or ends with, in scene units a second: typed (0 starts
 * from rest), or Auto (the slope rule's own, shown as it comes out).
 */
function EndSpeedField({ objectId, project, end, length, ease }: {
  objectId: Id; project: Project; end: 'start' | 'end'; length: number | null; ease: SpeedCurve | null;
}) {
  const { store } = useEditor();
  const slopes = project.objects[objectId]!.timing.distanceSlopes;
  const set = slopes[end];
  // normalized ds/dt to units a second: times the path's length, over the duration
  const scale = (length ?? 1) / project.durationSec;
  const shown = (set ?? ease?.velocity(end === 'start' ? 0 : 1) ?? 0) * scale;
  return (
    <>
      <NumberField label={end === 'start' ? 'start speed' : 'end speed'} unit={length ? 'units/s' : undefined} value={shown} min={0} max={1e6} step={0.1}
        testId={`distance-${end}-speed`} onChange={(v) => store.apply(`Set the ${end} speed`, (p) => setDistanceSlopes(p, objectId, { [end]: v / scale }))} />
      <button type="button" disabled={set === null} data-testid={`distance-${end}-auto`} title="Let the slope rule choose this speed"
        onClick={() => store.apply(`Automatic ${end} speed`, (p) => setDistanceSlopes(p, objectId, { [end]: null }))}>{set === null ? 'auto' : 'Auto'}</button>
    </>
  );
}

export function BlockedMark({ blocked, timing, xOf, top, height }: {
  blocked: Blocked; timing: TimingDoc; xOf: (t: number) => number; top: number; height: number;
}) {
  const keys = timing[blocked.list];
  const index = Math.max(0, keys.findIndex((k) => k.id === blocked.keyId));
  const from = keys[Math.max(0, index - 1)]!.t;
  const to = keys[Math.min(keys.length - 1, index + 1)]!.t;
  return <rect className="blocked" x={xOf(from)} y={top} width={xOf(to) - xOf(from)} height={height} data-testid="negative-speed-mark" />;
}
