import { memo } from 'react';
import { goToTime, useEditor, usePlayhead, useProjectValue, useSession, useViewSetting } from '../kit/editorContext';
import { formatNumber } from '../kit/format';
import { NumberField } from '../kit/NumberField';
import { togglePlay } from './usePlayback';

const ICONS = {
  play: 'M4 2 L13 8 L4 14 Z',
  pause: 'M3 2 H6.5 V14 H3 Z M9.5 2 H13 V14 H9.5 Z',
  start: 'M2 2 H4 V14 H2 Z M14 2 L5 8 L14 14 Z',
  end: 'M12 2 H14 V14 H12 Z M2 2 L11 8 L2 14 Z',
};

function Icon({ shape }: { shape: keyof typeof ICONS }) {
  return (
    <svg width="12" height="12" viewBox="0 0 16 16" aria-hidden="true" style={{ display: 'block' }}>
      <path d={ICONS[shape]} fill="currentColor" />
    </svg>
  );
}

/**
 * Play and pause (Space), go to start and end (Home, End), loop, a scrubber, the time and
 * the frame, a frame number to type, and whether time rulers count frames or seconds.
 */
export const Transport = memo(function Transport() {
  const { store, session } = useEditor();
  const durationSec = useProjectValue((p) => p.durationSec);
  const fps = useProjectValue((p) => p.fps);
  const { playing, loop } = useSession().playback;
  const timeSec = usePlayhead();
  const [units, setUnits] = useViewSetting<'frames' | 'seconds'>('time.units', 'frames');
  const frames = Math.max(1, Math.round(durationSec * fps));
  const frame = Math.round(timeSec * fps);
  const go = (t: number) => goToTime(store, session, t);
  return (
    <div className="transport">
      <button type="button" onClick={() => go(0)} title="Go to start (Home)" aria-label="Go to start"><Icon shape="start" /></button>
      <button type="button" data-testid="play" onClick={() => togglePlay(store, session)} title="Play / pause (Space)" aria-label={playing ? 'Pause' : 'Play'}>
        <Icon shape={playing ? 'pause' : 'play'} />
      </button>
      <button type="button" onClick={() => go(durationSec)} title="Go to end (End)" aria-label="Go to end"><Icon shape="end" /></button>
      <label title="Loop playback">
        <input type="checkbox" checked={loop} onChange={(e) => session.setPlayback({ loop: e.target.checked })} /> loop
      </label>
      <input className="scrubber" type="range" min={0} max={frames} step={1} value={frame} aria-label="Time" data-testid="scrubber"
        onChange={(e) => go(Math.min(durationSec, Number(e.target.value) / fps))} />
      <span className="time-readout" data-testid="time-readout">{formatNumber(timeSec, 2)} s</span>
      <NumberField label="frame" value={frame} min={0} max={frames} step={1} digits={0} testId="frame"
        onChange={(v) => go(Math.min(durationSec, Math.round(v) / fps))} />
      <span className="muted frame-total">/ {frames}</span>
      <button type="button" className="units" data-testid="time-units" aria-label={`Time rulers count ${units}; switch`}
        title="What the time rulers count: frames or seconds (click to switch)" onClick={() => setUnits(units === 'frames' ? 'seconds' : 'frames')}>
        {units === 'frames' ? 'frames' : 'sec'}
      </button>
    </div>
  );
});
