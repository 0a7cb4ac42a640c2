import { useEffect, useLayoutEffect, useRef, useState } from 'react';
import type { PathDoc } from '../document/index';
import { PathPreview, type ViewPreset } from '../preview/pathPreview';
import type { CameraModel } from './cameraModel';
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
  /** The move gizmo on the selected path key: shown with handlers, hidden with null. */
  moveGizmo: { onStart(): void; onChange(p: Float64Array): void; onEnd(): void } | null;
  gizmoMode: 'none' | 'rotate' | 'move';
  onGizmoMode: (mode: 'none' | 'rotate' | 'move') => void;
  onLoop: (loop: boolean) => void;
  camera: CameraModel;
  fovDeg: number;
  /** Show the view through the path camera beside the overview. */
  shot: boolean;
  onShot: (shot: boolean) => void;
  viewPreset: ViewPreset;
  onViewPreset: (preset: ViewPreset) => void;
  /** Changing this frames the overview on the path again. */
  frameRequest: number;
}

const PRESETS: { preset: ViewPreset; label: string; title: string }[] = [
  { preset: 'perspective', label: 'Persp', title: 'Orbit freely in perspective' },
  { preset: 'top', label: 'Top', title: 'Orthographic, looking down (x right, z down)' },
  { preset: 'front', label: 'Front', title: 'Orthographic, looking along -z (x right, y up)' },
  { preset: 'side', label: 'Side', title: 'Orthographic, looking along -x (z left, y up)' },
];

/**
 * The three.js preview and the transport: play and pause (Space), loop, a scrubber,
 * the time and the frame, and a frame number to type. The picture follows the time it is
 * given, so playback, scrubbing and tests all drive it the same way.
 */
export function PreviewPanel(props: PreviewPanelProps) {
  const {
    path, curve, motion, fps, durationSec, timeSec, playing, loop, selected, onTime, onTogglePlay, onLoop, orientation,
    gizmo, moveGizmo, gizmoMode, onGizmoMode, camera, fovDeg, shot, onShot, viewPreset, onViewPreset, frameRequest,
  } = props;
  const canvas = useRef<HTMLCanvasElement>(null);
  const shotCanvas = useRef<HTMLCanvasElement>(null);
  const holder = useRef<HTMLDivElement>(null);
  const shotHolder = useRef<HTMLDivElement>(null);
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

  // the shot: a second canvas, drawn by the camera rig's own renderer
  useLayoutEffect(() => {
    const p = preview.current;
    if (!p || !shot || !shotCanvas.current) return;
    p.rig.attachShotCanvas(shotCanvas.current);
    const observer = new ResizeObserver(([entry]) => {
      p.rig.resizeShot(Math.round(entry!.contentRect.width), Math.round(entry!.contentRect.height));
      p.render();
    });
    observer.observe(shotHolder.current!);
    return () => {
      observer.disconnect();
      p.rig.attachShotCanvas(null);
    };
  }, [shot]);
  useEffect(() => {
    preview.current?.setViewPreset(viewPreset);
  }, [viewPreset]);
  useEffect(() => {
    preview.current?.setPlaneShown(!shot);
    // the overview just changed size: frame it again so the camera stays in view
    preview.current?.frameAll();
  }, [shot]);
  useEffect(() => {
    preview.current?.setCameraPath(camera.path, fovDeg, camera.axes, camera.target?.line ?? null);
  }, [camera, fovDeg]);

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
  const moveHandlers = useRef(moveGizmo);
  moveHandlers.current = moveGizmo;
  const movePosition = moveGizmo && selected !== null ? path.keys[selected]?.position ?? null : null;
  useEffect(() => {
    preview.current?.setMoveGizmo(movePosition, movePosition ? {
      onStart: () => moveHandlers.current?.onStart(),
      onChange: (p) => moveHandlers.current?.onChange(p),
      onEnd: () => moveHandlers.current?.onEnd(),
    } : null);
    preview.current?.render();
  }, [movePosition?.[0], movePosition?.[1], movePosition?.[2], movePosition !== null]);
  useEffect(() => {
    const p = preview.current;
    if (!p) return;
    p.setTime(timeSec, orientation);
    p.render();
  }, [path.keys, curve, motion, fps, selected, timeSec, orientation, camera, shot, viewPreset]);

  // a new project (a file, a demo, the sample) is framed in the overview, once its path is in
  useEffect(() => {
    if (frameRequest > 0) preview.current?.frameAll();
  }, [frameRequest]);

  const frames = Math.max(1, Math.round(durationSec * fps));
  const frame = Math.round(timeSec * fps);
  return (
    <section className="panel preview-panel" aria-label="Preview">
      <header className="panel-header">
        <h2>Preview</h2>
        <div className="segmented" role="group" aria-label="Overview">
          {PRESETS.map(({ preset, label, title }) => (
            <button key={preset} type="button" title={title} className={viewPreset === preset ? 'active' : ''} data-testid={`view-${preset}`}
              aria-pressed={viewPreset === preset} onClick={() => onViewPreset(preset)}>{label}</button>
          ))}
        </div>
        <span className="spacer" />
        <button type="button" data-testid="shot-toggle" className={shot ? 'active' : ''} aria-pressed={shot} onClick={() => onShot(!shot)}
          title="Show the view through the camera flying the path (C)">Camera</button>
        <button type="button" data-testid="move-toggle" className={gizmoMode === 'move' ? 'active' : ''} aria-pressed={gizmoMode === 'move'}
          onClick={() => onGizmoMode(gizmoMode === 'move' ? 'none' : 'move')} title="Move the selected path key in 3D with a gizmo (G)">Move</button>
        <button type="button" data-testid="gizmo-toggle" className={gizmoMode === 'rotate' ? 'active' : ''} aria-pressed={gizmoMode === 'rotate'}
          onClick={() => onGizmoMode(gizmoMode === 'rotate' ? 'none' : 'rotate')}
          title="Turn the plane (the flying object, not the camera) with a rotation gizmo; each turn keys its orientation at the playhead (R)">Rotate</button>
        <button type="button" onClick={() => preview.current?.frameAll()}>Frame</button>
      </header>
      <div className={`preview-views${shot ? ' split' : ''}`}>
        {shot && (
          <div className="preview-canvas shot" ref={shotHolder}>
            <canvas ref={shotCanvas} data-testid="shot-canvas" />
            <p className="overlay view-label">Through the camera (16:9)</p>
            {camera.error && <p className="overlay error shot-error">{camera.error}</p>}
          </div>
        )}
        <div className="preview-canvas" ref={holder}>
          <canvas ref={canvas} data-testid="preview-canvas" onPointerDown={releaseFocus} />
          {shot && <p className="overlay view-label">Overview · the camera every 1/48 of the time: red right, green up, blue where it looks</p>}
          {!shot && <p className="overlay view-label muted">drag: orbit · wheel: zoom · green dots: the plane on every frame</p>}
          {gizmoMode === 'move' && selected === null && <p className="overlay gizmo-hint" data-testid="move-hint">Move: click a key in a Path view to pick it, then drag its arrows here</p>}
          {failure && <p className="error overlay">{failure}</p>}
          {!motion.motion && !failure && <p className="overlay muted nothing">Nothing moves: {curve.curveError ?? motion.easeError ?? 'no path'}</p>}
        </div>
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
