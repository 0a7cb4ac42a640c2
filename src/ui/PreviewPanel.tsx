import { useEffect, useLayoutEffect, useRef, useState } from 'react';
import type { PathDoc } from '../document/index';
import { PathPreview } from '../preview/pathPreview';
import { releaseFocus } from './focus';
import { NumberField } from './NumberField';
import type { CurveModel, MotionModel } from './pathModel';
import { formatNumber } from './viewMath';

export interface PreviewPanelProps {
  path: PathDoc;
  curve: CurveModel;
  motion: MotionModel;
  fps: number;
  durationSec: number;
  timeSec: number;
  playing: boolean;
  loop: boolean;
  selected: number | null;
  onTime: (timeSec: number) => void;
  onTogglePlay: () => void;
  /** The plane's orientation now; null: it faces along the path. */
  orientation: Float64Array | null;
  /** The rotation gizmo: shown with handlers, hidden with null. */
  gizmo: { onStart(): void; onChange(q: Float64Array): void; onEnd(): void } | null;
  onToggleGizmo: () => void;
  onLoop: (loop: boolean) => void;
}

/**
 * The three.js preview and the transport: play and pause (Space), loop, a scrubber,
 * the time and the frame, and a frame number to type. The picture follows the time it is
 * given, so playback, scrubbing and tests all drive it the same way.
 */
export function PreviewPanel(props: PreviewPanelProps) {
  const { path, curve, motion, fps, durationSec, timeSec, playing, loop, selected, onTime, onTogglePlay, onLoop, orientation, gizmo, onToggleGizmo } = props;
  const canvas = useRef<HTMLCanvasElement>(null);
  const holder = useRef<HTMLDivElement>(null);
  const preview = useRef<PathPreview | null>(null);
  const [failure, setFailure] = useState<string | null>(null);

  useLayoutEffect(() => {
    try {
      preview.current = new PathPreview(canvas.current!);
    } catch (error) {
      setFailure(`The 3D preview needs WebGL, which this browser could not start (${(error as Error).message}).`);
      return;
    }
    const observer = new ResizeObserver(([entry]) => preview.current?.resize(Math.round(entry!.contentRect.width), Math.round(entry!.contentRect.height)));
    observer.observe(holder.current!);
    return () => {
      observer.disconnect();
      preview.current?.dispose();
      preview.current = null;
    };
  }, []);

  // geometry is rebuilt only when what it shows changes; playback only moves the object
  useEffect(() => {
    preview.current?.setPath(curve.curve, path.keys.map((k) => k.position), selected);
  }, [path.keys, curve, selected]);
  useEffect(() => {
    preview.current?.setMotion(motion.motion, fps);
  }, [motion, fps]);
  // the gizmo calls whatever handlers are current, without being rebuilt when they change
  const gizmoHandlers = useRef(gizmo);
  gizmoHandlers.current = gizmo;
  useEffect(() => {
    preview.current?.setRotationGizmo(gizmo ? {
      onStart: () => gizmoHandlers.current?.onStart(),
      onChange: (q) => gizmoHandlers.current?.onChange(q),
      onEnd: () => gizmoHandlers.current?.onEnd(),
    } : null);
    preview.current?.render();
  }, [gizmo !== null]);
  useEffect(() => {
    const p = preview.current;
    if (!p) return;
    p.setTime(timeSec, orientation);
    p.render();
  }, [path.keys, curve, motion, fps, selected, timeSec, orientation]);

  const frames = Math.max(1, Math.round(durationSec * fps));
  const frame = Math.round(timeSec * fps);
  return (
    <section className="panel preview-panel" aria-label="Preview">
      <header className="panel-header">
        <h2>Preview</h2>
        <span className="muted">drag: orbit · wheel: zoom · green dots: the plane on every frame</span>
        <span className="spacer" />
        <button type="button" data-testid="gizmo-toggle" className={gizmo ? 'active' : ''} aria-pressed={gizmo !== null} onClick={onToggleGizmo}
          title="Turn the plane with a rotation gizmo; each turn keys the orientation at the playhead (R)">Rotate</button>
        <button type="button" onClick={() => preview.current?.frameAll()}>Frame</button>
      </header>
      <div className="preview-canvas" ref={holder}>
        <canvas ref={canvas} data-testid="preview-canvas" onPointerDown={releaseFocus} />
        {failure && <p className="error overlay">{failure}</p>}
        {!motion.motion && !failure && <p className="overlay muted">Nothing moves: {curve.curveError ?? motion.easeError ?? 'no path'}</p>}
      </div>
      <div className="transport">
        <button type="button" onClick={() => onTime(0)} title="Go to start (Home)" aria-label="Go to start"><Icon shape="start" /></button>
        <button type="button" data-testid="play" onClick={onTogglePlay} title="Play / pause (Space)" aria-label={playing ? 'Pause' : 'Play'}>
          <Icon shape={playing ? 'pause' : 'play'} />
        </button>
        <button type="button" onClick={() => onTime(durationSec)} title="Go to end (End)" aria-label="Go to end"><Icon shape="end" /></button>
        <label title="Loop playback">
          <input type="checkbox" checked={loop} onChange={(e) => onLoop(e.target.checked)} /> loop
        </label>
        <input
          className="scrubber" type="range" min={0} max={frames} step={1} value={frame} aria-label="Time" data-testid="scrubber"
          onChange={(e) => onTime(Math.min(durationSec, Number(e.target.value) / fps))}
        />
        <span className="time-readout" data-testid="time-readout">{formatNumber(timeSec, 2)} s</span>
        <NumberField label="frame" value={frame} min={0} max={frames} step={1} digits={0} testId="frame"
          onChange={(v) => onTime(Math.min(durationSec, Math.round(v) / fps))} />
        <span className="muted">/ {frames}</span>
      </div>
    </section>
  );
}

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
