import { useCallback, useEffect, useMemo, useRef, useState, useSyncExternalStore } from 'react';
import {
  parseProject, removeKey, removeTimingKey, replaceProject, sampleProject, serializeProject, setName,
  type ProjectStore, type SaveState,
} from '../document/index';
import { DistanceTimePanel, type TimingSelection } from './DistanceTimePanel';
import { PanelBoundary } from './PanelBoundary';
import { PathPanel } from './PathPanel';
import { useCurveModel, useMotionModel } from './pathModel';
import { PreviewPanel } from './PreviewPanel';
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

type Selection = { type: 'path'; index: number } | ({ type: 'timing' } & NonNullable<TimingSelection>) | null;

function isTextEntry(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  const tag = target.tagName;
  return tag === 'TEXTAREA' || tag === 'SELECT' || (tag === 'INPUT' && !['checkbox', 'range', 'button'].includes((target as HTMLInputElement).type)) || target.isContentEditable;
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
  const [notice, setNotice] = useState<{ kind: 'error' | 'info'; text: string } | null>(initialNotice ? { kind: 'error', text: initialNotice } : null);
  const fileInput = useRef<HTMLInputElement>(null);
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
  const goTo = useCallback((t: number) => {
    setPlaying(false);
    setTimeSec(Math.min(duration, Math.max(0, t)));
  }, [duration]);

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
    } else {
      const keys = store.project.timing[selection.list];
      if (selection.index <= 0 || selection.index >= keys.length - 1) {
        setNotice({ kind: 'info', text: 'The first and last keys of a speed curve stay: they pin the start and the end.' });
        return;
      }
      store.apply('Delete speed key', (p) => removeTimingKey(p, selection.list, selection.index));
    }
    setSelection(null);
  }, [selection, store]);

  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      if (!active.current || isTextEntry(event.target)) return;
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
      }
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [store, deleteSelection, goTo, duration, fps, clampedTime, togglePlay]);

  const objectPosition = useMemo(() => (motion.motion ? motion.motion.positionAt(Math.min(motion.motion.durationSec, clampedTime)) : null), [motion, clampedTime]);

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
    store.apply(`Open ${file.name}`, (p) => replaceProject(p, result.project));
    setSelection(null);
    setNotice({ kind: 'info', text: `Opened ${file.name}. Undo (Ctrl+Z) brings back the project you had.` });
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
        <button type="button" data-testid="undo" disabled={!store.canUndo} onClick={() => store.undo()} title={`Undo ${store.undoLabel ?? ''} (Ctrl+Z)`}>Undo</button>
        <button type="button" data-testid="redo" disabled={!store.canRedo} onClick={() => store.redo()} title={`Redo ${store.redoLabel ?? ''} (Ctrl+Shift+Z)`}>Redo</button>
        <span className="spacer" />
        <button type="button" onClick={() => store.apply('New project from sample', (p) => replaceProject(p, sampleProject()))} title="Replace the project with the sample (undoable)">Sample</button>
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
          viewState={viewState} onViewState={updateViewState}
        />
        <PreviewPanel
          path={project.path} curve={curve} motion={motion} fps={fps} durationSec={duration} timeSec={clampedTime}
          playing={playing} loop={viewState.loop} selected={pathSelected}
          onTime={goTo} onTogglePlay={togglePlay} onLoop={(loop) => updateViewState({ loop })}
        />
        <DistanceTimePanel
          store={store} timing={project.timing} fps={fps} ease={motion.ease} easeError={motion.easeError}
          length={curve.arcLength?.length ?? null} timeSec={clampedTime} onScrub={goTo}
          selected={timingSelected} onSelect={(s) => setSelection(s ? { type: 'timing', ...s } : null)}
        />
      </main>
      </PanelBoundary>
    </div>
  );
}
