import { memo } from 'react';
import {
  EASE_PRESETS, setDistanceSlopes, setDuration, setFps, setPreset, setTimingMode, timingKeysFromPreset,
  type EasePreset, type Id, type TimingDoc,
} from '../../../document/index';
import { useEditor } from '../../kit/editorContext';
import { NumberField, RangeField } from '../../kit/NumberField';

const PRESET_LABELS: Record<EasePreset, string> = {
  linear: 'Linear (constant speed)',
  sine: 'Sine ease-in/ease-out',
  'sine-piecewise': 'Sine with constant-speed middle',
  cubic: 'Single cubic',
  'constant-acceleration': 'Constant acceleration',
};
const MODES: { mode: TimingDoc['mode']; label: string; hint: string }[] = [
  { mode: 'preset', label: 'Ease', hint: 'One of the chapter\'s eases, shaped by its parameters' },
  { mode: 'distance-time', label: 'Distance', hint: 'Drag (t, s) keys; click the graph to add one; the curve through them never runs backwards' },
  { mode: 'velocity-time', label: 'Velocity', hint: 'Draw the speed over time; it is scaled so the whole path is covered in the duration' },
  { mode: 'key-times', label: 'Key times', hint: 'Pin path keys to frames (select a key in the Path panel): the motion passes each timed key at its time' },
];

/**
 * The speed panel's header: the kind of speed control, the ease and its parameters, the
 * duration and the frame rate. Its own component, drawn again only when one of those
 * changes, not on every step of a path key's drag (issue 16, defect 10).
 */
export const SpeedHeader = memo(function SpeedHeader({ objectId, timing, duration, fps, zoomed, onWholeTime }: {
  objectId: Id; timing: TimingDoc; duration: number; fps: number;
  /** Whether the graph is zoomed in time (then a button shows the whole time again). */
  zoomed: boolean;
  onWholeTime: () => void;
}) {
  const { store, session } = useEditor();
  const preset = timing.preset;
  const scrub = { onScrubStart: () => store.beginGesture('Drag ease parameter'), onScrubEnd: () => store.endGesture() };
  const presetEdit = (label: string, change: Parameters<typeof setPreset>[2]) => store.edit(label, (p) => setPreset(p, objectId, change));
  return (
    <header className="panel-header">
      <h2>Speed</h2>
      <div className="segmented" role="tablist">
        {MODES.map(({ mode, label, hint }) => (
          <button key={mode} type="button" role="tab" title={hint} aria-selected={timing.mode === mode}
            className={timing.mode === mode ? 'active' : ''} data-testid={`timing-mode-${mode}`}
            onClick={() => store.apply('Change speed control', (p) => setTimingMode(p, objectId, mode))}>
            {label}
          </button>
        ))}
      </div>
      {(timing.mode === 'distance-time' || timing.mode === 'velocity-time') && (
        <button type="button" data-testid="keys-from-ease"
          title={`Replace these keys by the ease you had (${PRESET_LABELS[preset.kind]}), to edit from there`}
          onClick={() => {
            const list = timing.mode === 'distance-time' ? 'distanceKeys' : 'velocityKeys';
            store.apply('Keys from the ease', (p) => timingKeysFromPreset(p, objectId, list));
            session.select(null);
          }}>Keys from the ease</button>
      )}
      {timing.mode === 'distance-time' && (
        <select value={timing.distanceSlopes.interior} data-testid="distance-slopes" aria-label="Slopes at the keys"
          title="How the curve is sloped at each key: monotone (Fritsch-Carlson) never overshoots; parabolic follows the parabola through each key and its neighbours (limited as Hyman does), and gives back an ease from rest exactly"
          onChange={(e) => store.apply('Change the slopes at the keys', (p) => setDistanceSlopes(p, objectId, { interior: e.target.value as 'harmonic' | 'parabolic' }))}>
          <option value="harmonic">Monotone slopes</option>
          <option value="parabolic">Parabolic slopes</option>
        </select>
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
      {zoomed && <button type="button" data-testid="speed-fit" onClick={onWholeTime} title="Show the whole time again (the wheel zooms, Shift+wheel pans)">Whole time</button>}
      <NumberField label="Duration" unit="s" value={duration} min={0.1} max={600} step={0.1} testId="duration"
        onChange={(v) => store.apply('Set duration', (p) => setDuration(p, v))} />
      <NumberField label="FPS" value={fps} min={1} max={240} step={1} digits={3} testId="fps"
        onChange={(v) => store.apply('Set frame rate', (p) => setFps(p, v))} />
    </header>
  );
});
