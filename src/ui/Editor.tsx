import { useCallback, useEffect, useMemo, useRef, useState, useSyncExternalStore } from 'react';
import {
  emptyProject, moveKey, parseProject, removeKey, removeRotationKey, removeTimingKey, replaceProject, sampleProject, serializeProject, setName,
  setRotationKeyAt, setRotationKeyQuat,
  type ProjectStore, type Quat, type SaveState,
} from '../document/index';
import { quatFromForwardUp, type Curve, type PathMotion } from '../engine/index';
import { DistanceTimePanel, type TimingSelection } from './DistanceTimePanel';
import { PanelBoundary } from './PanelBoundary';
import { PathPanel } from './PathPanel';
import { useCurveModel, useMotionModel } from './pathModel';
import { PreviewPanel } from './PreviewPanel';
import { RotationPanel } from './RotationPanel';
import { CameraPanel } from './CameraPanel';
import { useCameraModel } from './cameraModel';
import { useRotationModel } from './rotationModel';
import { formatNumber } from './viewMath';
import { loadViewState, saveViewState, type ViewState } from './viewState';
import './styles.css';

export interface EditorProps {
  store: ProjectStore;
  /** The autosave's state, for the status line. */
  saveState?: SaveState;
  /** A message to show once (e.g. why an autosaved project could not be opened). */
  initialNotice?: string | null;
  /** 'page': shortcuts work anywhere (the editor is the page); 'focus': only once the editor was clicked (embedded). */
  keyboard?: 'page' | 'focus';
}

type Selection =
  | { type: 'path'; index: number }
  | ({ type: 'timing' } & NonNullable<TimingSelection>)
  | { type: 'rotation'; index: number }
  | null;

/**
 * Whether the focused control uses this key itself: text fields every key, menus the
 * arrows and Space, sliders the arrows, Home and End, buttons and checkboxes Space and Enter.
 */
function keyBelongsToControl(target: EventTarget | null, key: string): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target.tagName === 'TEXTAREA') return true;
  if (target.tagName === 'SELECT') return key.startsWith('Arrow') || key === ' ' || key === 'Home' || key === 'End';
  if (target.tagName === 'BUTTON') return key === ' ' || key === 'Enter';
  if (target.tagName !== 'INPUT') return false;
  const type = (target as HTMLInputElement).type;
  if (type === 'range') return key.startsWith('Arrow') || key === 'Home' || key === 'End' || key === 'PageUp' || key === 'PageDown';
  if (type === 'checkbox' || type === 'button') return key === ' ' || key === 'Enter';
  return true;
}

/**
 * The editor: path panel, 3D preview with transport, and the speed panel, over one
 * project store. Keyboard: Ctrl+Z / Ctrl+Shift+Z (or Ctrl+Y) undo and redo, Delete
 * removes the selected key, Space plays, Home / End and the arrow keys move in time.
 */
export function Editor({ store, saveState, initialNotice = null, keyboard = 'page' }: EditorProps) {
  const root = useRef<HTMLDivElement>(null);
  // embedded in a host page, the editor takes shortcuts only after a click inside it
  const active = useRef(keyboard === 'page');
  useEffect(() => {
    if (keyboard === 'page') return;
    const onPointer = (event: PointerEvent) => {
      active.current = root.current?.contains(event.target as Node) ?? false;
    };
    window.addEventListener('pointerdown', onPointer, true);
    return () => window.removeEventListener('pointerdown', onPointer, true);
  }, [keyboard]);
  const project = useSyncExternalStore(store.subscribe, store.getSnapshot);
  // re-render when the history changes without the project changing (the end of a drag)
  useSyncExternalStore(store.subscribeCommits, () => store.historyVersion);
  const curve = useCurveModel(project.path);
  const motion = useMotionModel(curve, project.timing);
  const [selection, setSelection] = useState<Selection>(null);
  const [timeSec, setTimeSec] = useState(0);
  const [playing, setPlaying] = useState(false);
  const [viewState, setViewState] = useState<ViewState>(loadViewState);
  const viewStateRef = useRef(viewState);
  viewStateRef.current = viewState;
  // bumped when a whole new path comes in (a file, the sample, a demo): the views frame it
  const [frameRequest, setFrameRequest] = useState(0);
  const reframe = useCallback(() => setFrameRequest((n) => n + 1), []);
  const [notice, setNotice] = useState<{ kind: 'error' | 'info'; text: string } | null>(initialNotice ? { kind: 'error', text: initialNotice } : null);
  const fileInput = useRef<HTMLInputElement>(null);
  // information fades after a while; a refusal stays until it is dismissed
  useEffect(() => {
    if (notice?.kind !== 'info') return;
    const timer = setTimeout(() => setNotice(null), 6000);
    return () => clearTimeout(timer);
  }, [notice]);
  const duration = project.timing.durationSec;
  const fps = project.fps;

  const updateViewState = useCallback((change: Partial<ViewState>) => {
    setViewState((state) => {
      const next = { ...state, ...change };
      saveViewState(next);
      return next;
    });
  }, []);

  const clampedTime = Math.min(duration, Math.max(0, timeSec));
  // going to a time lands on a frame, as a frame-based tool's scrubbing does
  const goTo = useCallback((t: number) => {
    setPlaying(false);
    setTimeSec(Math.min(duration, Math.max(0, Math.round(t * fps) / fps)));
  }, [duration, fps]);

  // playback: time advances with the wall clock; at the end it wraps (loop) or stops
  useEffect(() => {
    if (!playing) return;
    let last = performance.now();
    let frame = requestAnimationFrame(function tick(now) {
      const dt = (now - last) / 1000;
      last = now;
      setTimeSec((t) => {
        const next = t + dt;
        if (next < duration) return next;
        if (viewState.loop) return next % duration;
        setPlaying(false);
        return duration;
      });
      frame = requestAnimationFrame(tick);
    });
    return () => cancelAnimationFrame(frame);
  }, [playing, duration, viewState.loop]);

  // Play at the end of a motion that does not loop starts it again from the beginning
  const togglePlay = useCallback(() => {
    if (!playing && clampedTime >= duration) setTimeSec(0);
    setPlaying(!playing);
  }, [playing, clampedTime, duration]);

  const deleteSelection = useCallback(() => {
    if (!selection) return;
    if (selection.type === 'path') {
      if (!store.project.path.keys[selection.index]) return;
      store.apply(`Delete key ${selection.index + 1}`, (p) => removeKey(p, selection.index));
    } else if (selection.type === 'rotation') {
      if (!store.project.rotation.keys[selection.index]) return;
      store.apply(`Delete orientation key ${selection.index + 1}`, (p) => removeRotationKey(p, selection.index));
    } else {
      // a speed key is only deleted while its curve is the one on show
      const showing = store.project.timing.mode === (selection.list === 'distanceKeys' ? 'distance-time' : 'velocity-time');
      if (!showing || viewStateRef.current.bottomTab !== 'speed') return;
      const keys = store.project.timing[selection.list];
      if (selection.index <= 0 || selection.index >= keys.length - 1) {
        setNotice({ kind: 'info', text: 'The first and last keys of a speed curve stay: they pin the start and the end.' });
        return;
      }
      store.apply('Delete speed key', (p) => removeTimingKey(p, selection.list, selection.index));
    }
    setSelection(null);
  }, [selection, store]);

  const objectPosition = useMemo(() => (motion.motion ? motion.motion.positionAt(Math.min(motion.motion.durationSec, clampedTime)) : null), [motion, clampedTime]);
  const rotationModel = useRotationModel(project.rotation, duration, motion.ease);
  const cameraModel = useCameraModel(project.camera, project.path, curve, motion, fps);
  // the keyed orientation now, else the plane's own along the path (what keying would capture)
  const keyedOrientation = useMemo(() => (rotationModel.build ? rotationModel.build.orientationAt(clampedTime, new Float64Array(4)) : null), [rotationModel, clampedTime]);
  const orientation = useMemo(() => keyedOrientation ?? facingAlongPath(curve.curve, motion.motion, clampedTime), [keyedOrientation, curve, motion, clampedTime]);

  // the gizmo keys the orientation at the playhead: it edits the key there, or makes one
  const gizmoKey = useRef<number>(-1);
  const gizmo = viewState.gizmo === 'rotate' && orientation ? {
    onStart: () => {
      store.beginGesture(`Rotate orientation at ${formatNumber(clampedTime, 2)} s`);
      const current = store.project;
      const result = setRotationKeyAt(current, clampedTime, Array.from(orientation) as Quat);
      store.updateGesture(() => result.project);
      gizmoKey.current = result.index;
      setSelection({ type: 'rotation', index: result.index });
      updateViewState({ bottomTab: 'rotation' });
    },
    onChange: (q: Float64Array) => {
      if (gizmoKey.current >= 0) store.updateGesture((p) => setRotationKeyQuat(p, gizmoKey.current, Array.from(q) as Quat));
    },
    onEnd: () => {
      store.endGesture();
      gizmoKey.current = -1;
    },
  } : null;

  // the move gizmo drags the selected path key in 3D: one drag, one undo step
  const moveGizmo = viewState.gizmo === 'move' && selection?.type === 'path' ? {
    onStart: () => store.beginGesture(`Move key ${selection.index + 1}`),
    onChange: (p: Float64Array) => {
      if (store.inGesture) store.updateGesture((project) => moveKey(project, selection.index, [p[0]!, p[1]!, p[2]!]));
    },
    onEnd: () => store.endGesture(),
  } : null;

  const keyOrientationNow = useCallback(() => {
    if (!orientation) return;
    const result = setRotationKeyAt(store.project, clampedTime, Array.from(orientation) as Quat);
    store.apply(`Key orientation at ${formatNumber(clampedTime, 2)} s`, () => result.project);
    setSelection({ type: 'rotation', index: result.index });
  }, [orientation, clampedTime, store]);

  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      if (!active.current || keyBelongsToControl(event.target, event.key)) return;
      const mod = event.ctrlKey || event.metaKey;
      const key = event.key.toLowerCase();
      if (mod && key === 'z') {
        event.preventDefault();
        if (event.shiftKey) store.redo();
        else store.undo();
      } else if (mod && key === 'y') {
        event.preventDefault();
        store.redo();
      } else if (!mod && (event.key === 'Delete' || event.key === 'Backspace')) {
        event.preventDefault();
        deleteSelection();
      } else if (event.key === ' ') {
        event.preventDefault();
        togglePlay();
      } else if (event.key === 'Home') {
        goTo(0);
      } else if (event.key === 'End') {
        goTo(duration);
      } else if (event.key === 'ArrowRight' || event.key === 'ArrowLeft') {
        event.preventDefault();
        const step = (event.key === 'ArrowRight' ? 1 : -1) * (event.shiftKey ? 10 : 1);
        goTo((Math.round(clampedTime * fps) + step) / fps);
      } else if (event.key === 'Escape') {
        setSelection(null);
      } else if (!mod && key === 'i') {
        keyOrientationNow();
      } else if (!mod && key === 'r') {
        updateViewState({ gizmo: viewStateRef.current.gizmo === 'rotate' ? 'none' : 'rotate' });
      } else if (!mod && key === 'g') {
        updateViewState({ gizmo: viewStateRef.current.gizmo === 'move' ? 'none' : 'move' });
      } else if (!mod && key === 'c') {
        updateViewState({ shot: !viewStateRef.current.shot });
      }
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [store, deleteSelection, goTo, duration, fps, clampedTime, togglePlay, keyOrientationNow, updateViewState]);

  const download = () => {
    const blob = new Blob([serializeProject(store.project)], { type: 'application/json' });
    const url = URL.createObjectURL(blob);
    const link = document.createElement('a');
    link.href = url;
    link.download = `${(store.project.name || 'project').replace(/[^\w.-]+/g, '_')}.inbetween.json`;
    link.click();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  };

  const open = async (file: File) => {
    const result = parseProject(await file.text());
    if (!result.ok) {
      setNotice({ kind: 'error', text: `Could not open ${file.name}: ${result.error}. Your project was not changed.` });
      return;
    }
    const version = store.historyVersion;
    store.apply(`Open ${file.name}`, (p) => replaceProject(p, result.project));
    setSelection(null);
    reframe();
    setNotice({
      kind: 'info',
      text: store.historyVersion === version ? `Opened ${file.name}: it is the project you already had.` : `Opened ${file.name}. Undo (Ctrl+Z) brings back the project you had.`,
    });
  };

  const pathSelected = selection?.type === 'path' ? selection.index : null;
  const timingSelected: TimingSelection = selection?.type === 'timing' ? { list: selection.list, index: selection.index } : null;

  return (
    <div className="editor" ref={root}>
      <header className="topbar">
        <span className="brand">inbetween</span>
        <input
          className="project-name" aria-label="Project name" defaultValue={project.name} key={project.name}
          onBlur={(e) => e.target.value !== project.name && store.apply('Rename project', (p) => setName(p, e.target.value))}
          onKeyDown={(e) => e.key === 'Enter' && (e.target as HTMLInputElement).blur()}
        />
        <button type="button" data-testid="undo" disabled={!store.canUndo} onClick={() => store.undo()} title={store.undoLabel ? `Undo ${store.undoLabel} (Ctrl+Z)` : 'Nothing to undo'}>Undo</button>
        <button type="button" data-testid="redo" disabled={!store.canRedo} onClick={() => store.redo()} title={store.redoLabel ? `Redo ${store.redoLabel} (Ctrl+Shift+Z)` : 'Nothing to redo'}>Redo</button>
        <span className="spacer" />
        <button type="button" data-testid="new" onClick={() => { store.apply('New project', (p) => replaceProject(p, emptyProject())); setSelection(null); reframe(); }} title="Start from an empty project (undoable)">New</button>
        <button type="button" onClick={() => { store.apply('New project from sample', (p) => replaceProject(p, sampleProject())); reframe(); }} title="Replace the project with the sample (undoable)">Sample</button>
        <button type="button" data-testid="open" onClick={() => fileInput.current?.click()}>Open…</button>
        <input
          ref={fileInput} type="file" accept=".json,application/json" hidden data-testid="open-file"
          onChange={(e) => {
            const file = e.target.files?.[0];
            e.target.value = '';
            if (file) void open(file);
          }}
        />
        <button type="button" data-testid="download" onClick={download}>Download</button>
        <span className={`save-state ${saveState ?? ''}`} data-testid="save-state">
          {saveState === 'saving' ? 'Saving…' : saveState === 'error' ? 'Not saved!' : saveState === 'saved' ? 'Saved' : ''}
        </span>
      </header>
      {notice && (
        <div className={`notice ${notice.kind}`} role={notice.kind === 'error' ? 'alert' : 'status'} data-testid="notice">
          <span>{notice.text}</span>
          <button type="button" onClick={() => setNotice(null)} aria-label="Dismiss">×</button>
        </div>
      )}
      <PanelBoundary
        resetKey={project}
        onUndo={() => store.undo()}
        onSample={() => store.apply('New project from sample', (p) => replaceProject(p, sampleProject()))}
      >
      <main className="workspace">
        <PathPanel
          store={store} path={project.path} model={curve} objectPosition={objectPosition}
          selected={pathSelected} onSelect={(index) => setSelection(index === null ? null : { type: 'path', index })}
          viewState={viewState} onViewState={updateViewState} frameRequest={frameRequest} target={cameraModel.target}
        />
        <PreviewPanel
          path={project.path} curve={curve} motion={motion} fps={fps} durationSec={duration} timeSec={clampedTime}
          playing={playing} loop={viewState.loop} selected={pathSelected}
          onTime={goTo} onTogglePlay={togglePlay} onLoop={(loop) => updateViewState({ loop })}
          orientation={keyedOrientation} gizmo={gizmo} moveGizmo={moveGizmo}
          gizmoMode={viewState.gizmo} onGizmoMode={(mode) => updateViewState({ gizmo: mode })}
          camera={cameraModel} fovDeg={project.camera.fovDeg}
          shot={viewState.shot} onShot={(shot) => updateViewState({ shot })}
          viewPreset={viewState.viewPreset} onViewPreset={(viewPreset) => updateViewState({ viewPreset })}
          frameRequest={frameRequest}
        />
        <div className="bottom-area">
          <div className="tabs" role="tablist">
            {(['speed', 'rotation', 'camera'] as const).map((tab) => (
              <button key={tab} type="button" role="tab" aria-selected={viewState.bottomTab === tab} data-testid={`tab-${tab}`}
                className={viewState.bottomTab === tab ? 'active' : ''} onClick={() => updateViewState({ bottomTab: tab })}>
                {tab === 'speed' ? 'Speed along the path' : tab === 'camera' ? 'Camera' : `Rotation (${project.rotation.keys.length} ${project.rotation.keys.length === 1 ? 'key' : 'keys'})`}
              </button>
            ))}
          </div>
          {viewState.bottomTab === 'speed' ? (
            <DistanceTimePanel
              store={store} timing={project.timing} fps={fps} ease={motion.ease} easeError={motion.easeError}
              length={curve.arcLength?.length ?? null} timeSec={clampedTime} onScrub={goTo}
              selected={timingSelected} onSelect={(s) => setSelection(s ? { type: 'timing', ...s } : null)}
            />
          ) : viewState.bottomTab === 'camera' ? (
            <CameraPanel store={store} camera={project.camera} path={project.path} model={cameraModel} fps={fps} timeSec={clampedTime} onTime={goTo} name={project.name} onDemo={reframe} />
          ) : (
            <RotationPanel
              store={store} rotation={project.rotation} durationSec={duration} fps={fps} ease={motion.ease} model={rotationModel}
              orientation={orientation} timeSec={clampedTime} onScrub={goTo}
              selected={selection?.type === 'rotation' ? selection.index : null}
              onSelect={(index) => setSelection(index === null ? null : { type: 'rotation', index })}
              eulerOrder={viewState.eulerOrder} onEulerOrder={(eulerOrder) => updateViewState({ eulerOrder })}
            />
          )}
        </div>
      </main>
      </PanelBoundary>
    </div>
  );
}

const UP = Float64Array.of(0, 1, 0);

/** The plane's orientation when no keys turn it: nose along the path, head up. */
function facingAlongPath(curve: Curve | null, motion: PathMotion | null, timeSec: number): Float64Array | null {
  if (!curve || !motion) return null;
  const tangent = curve.derivative(motion.parameterAt(Math.min(motion.durationSec, timeSec)));
  if (Math.hypot(tangent[0]!, tangent[1]!, tangent[2]!) === 0) return null;
  try {
    return quatFromForwardUp(new Float64Array(4), tangent, UP);
  } catch {
    // flying straight up or down: no heading to keep the head up against
    return null;
  }
}
