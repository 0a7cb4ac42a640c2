import { StrictMode, useMemo, useSyncExternalStore } from 'react';
import { createRoot } from 'react-dom/client';
import {
  EditorSession, indexedDbStorage, listCopies, loadAutosaved, loadCopy, ProjectStore, replaceProject, scopedStorage, startAutosave,
  type Autosave, type AutosaveConflict, type KeptCopy, type Project, type ProjectStorage, type SaveState,
} from '../../document/index';
import { familiesOf } from '../registry';
import { Editor, type AutosaveStatus } from './Editor';
import { PanelBoundary } from './PanelBoundary';
import { Player, readOnlySession, readOnlyStore } from './Player';
import { adoptEditorStyles } from './styles';
import { loadView, saveView } from './viewState';
import type { Workspace } from './workspace';

export interface MountEditorOptions {
  workspace: Workspace;
  /** Where the project is kept between sessions; default IndexedDB. */
  storage?: ProjectStorage;
  /** The project to open when nothing was saved; default the workspace's sample. */
  initialProject?: Project;
  /** Called after every finished change of the project (an edit, a whole drag, undo, redo, open). */
  onChange?: (project: Project) => void;
  /** Live updates too: every step of a drag. */
  onInput?: (project: Project) => void;
  /** Whether the status line says "Saved" (not for hosts that keep the project themselves). */
  showSaveState?: boolean;
  /** 'page': shortcuts work anywhere on the page (the editor is the page); 'focus': only after the editor was clicked. */
  keyboard?: 'page' | 'focus';
  /** Remember view settings in localStorage (default true; a host's widget may not want to). */
  rememberView?: boolean;
  /** The read-only player: the preview and its transport, no editing (default false). */
  readonly?: boolean;
  /** Tell other tabs of each save, to catch two tabs editing one project (default true; not for memory storage). */
  shareAcrossTabs?: boolean;
}

export interface MountedEditor {
  readonly store: ProjectStore;
  readonly session: EditorSession;
  unmount(): void;
}

/**
 * Opens the editor in `element`: the autosaved project if there is one (else the given
 * or sample project), saved again on every change and when the page is hidden, with a
 * check that another tab has not saved in between. The editor's own DOM events (a
 * checkbox's change, a field's input, a text selection) stay inside it: a host hears only
 * onChange/onInput. Its stylesheet is adopted where `element` is (the document, or the
 * widget's shadow root); unmount takes away all it added, WebGL contexts included.
 */
export async function mountEditor(element: HTMLElement | ShadowRoot, options: MountEditorOptions): Promise<MountedEditor> {
  const { workspace } = options;
  const families = familiesOf(workspace.families);
  // each workspace its own saved project; the path workspace under the keys it always had
  const storage = scopedStorage(options.storage ?? indexedDbStorage(), workspace.id === 'path' ? null : workspace.id);
  let notice: string | null = null;
  let project = options.initialProject ?? workspace.sampleProject();
  let revision: number | undefined = 0;
  try {
    const saved = await loadAutosaved(storage);
    if (saved?.ok) project = saved.project;
    else if (saved) notice = `The autosaved project could not be opened (${saved.error}); it was kept aside and ${options.initialProject ? 'the given project' : 'the sample'} opened instead.`;
    revision = saved?.revision ?? 0;
  } catch (error) {
    revision = undefined;
    notice = `The browser's storage could not be read (${(error as Error).message}); changes may not be saved.`;
  }
  const store = new ProjectStore(project);
  const remembered = options.rememberView === false ? { view: {}, loop: true, tool: 'none' } : loadView();
  const session = new EditorSession({ view: remembered.view, tool: remembered.tool, playback: { timeSec: 0, playing: false, loop: remembered.loop } });
  const stopRemembering = options.rememberView === false ? () => {} : session.subscribe(() => {
    saveView({ view: session.view as Record<string, string | number | boolean>, loop: session.playback.loop, tool: session.tool });
  });

  // the autosave's state for the shell, as a small store of its own
  type Status = { state: SaveState; conflict: AutosaveConflict | null; copies: readonly KeptCopy[] };
  let status: Status = { state: 'saved', conflict: null, copies: [] };
  const statusListeners = new Set<() => void>();
  const setStatus = (change: Partial<Status>) => {
    // the same state told again (each step of a drag says "unsaved") draws nothing again
    if ((Object.keys(change) as Array<keyof Status>).every((k) => Object.is(change[k], status[k]))) return;
    status = { ...status, ...change };
    for (const listener of statusListeners) listener();
  };
  const refreshCopies = () => void listCopies(storage).then((copies) => setStatus({ copies }), () => {});
  const autosave: Autosave = startAutosave(store, storage, {
    revision,
    ...(options.shareAcrossTabs === false ? { channel: null } : {}),
    onState: (state) => setStatus({ state, conflict: state === 'conflict' ? autosave?.conflict ?? status.conflict : null }),
    onConflict: (conflict) => setStatus({ state: 'conflict', conflict }),
  });
  refreshCopies();
  const actions = {
    takeTheirs: () => void autosave.takeTheirs().then((theirs) => {
      store.apply('Open the other tab\'s version', (p) => replaceProject(p, theirs));
      setStatus({ state: 'saved', conflict: null });
      refreshCopies();
    }, (error: Error) => setStatus({ conflict: status.conflict && { ...status.conflict, error: error.message } })),
    keepMine: () => void autosave.keepMine().then(() => {
      setStatus({ state: autosave.state, conflict: autosave.conflict });
      refreshCopies();
    }),
    openCopy: (id: string) => void loadCopy(storage, id).then((result) => {
      if (result?.ok) store.apply('Open a kept copy', (p) => replaceProject(p, result.project));
    }),
  };

  const stopChange = options.onChange ? store.subscribeCommits(() => options.onChange!(store.project)) : () => {};
  const stopInput = options.onInput ? store.subscribe(() => options.onInput!(store.project)) : () => {};
  const flush = () => void autosave.flush();
  const onVisibility = () => document.visibilityState === 'hidden' && flush();
  window.addEventListener('pagehide', flush);
  document.addEventListener('visibilitychange', onVisibility);

  // the editor's native change and input events end here, not in the host's handlers
  const container = document.createElement('div');
  container.className = 'inbetween-root';
  element.append(container);
  const releaseStyles = adoptEditorStyles(container);
  const keepInside = (event: Event) => event.stopPropagation();
  const inside = ['change', 'input', 'select'] as const;
  for (const type of inside) container.addEventListener(type, keepInside);

  const showSaveState = options.showSaveState !== false;
  function Root() {
    const current = useSyncExternalStore((l) => {
      statusListeners.add(l);
      return () => statusListeners.delete(l);
    }, () => status);
    // the same object until the autosave's state changes, so the editor is not drawn again for nothing
    const autosaveStatus: AutosaveStatus | undefined = useMemo(
      () => (showSaveState || current.conflict ? { ...current, ...actions } : undefined), [current]);
    // a new try after each finished change (not each step of a drag, which would redraw everything)
    const version = useSyncExternalStore(store.subscribeCommits, () => store.historyVersion);
    // the editor's own boundary keeps its top bar; this one catches what fails above it
    return (
      <PanelBoundary resetKey={version} onUndo={() => store.undo()}
        onSample={() => store.apply('New project from sample', (p) => replaceProject(p, workspace.sampleProject()))}>
        <Editor store={store} session={session} workspace={workspace} families={families} autosave={autosaveStatus}
          initialNotice={notice} keyboard={options.keyboard ?? 'page'} />
      </PanelBoundary>
    );
  }
  // the player's panels and layers get stores that refuse edits and selections (the host's setProject uses the real one)
  const shownStore = readOnlyStore(store), shownSession = readOnlySession(session);
  function PlayerRoot() {
    const version = useSyncExternalStore(store.subscribeCommits, () => store.historyVersion);
    return (
      <PanelBoundary resetKey={version} onUndo={() => {}} onSample={() => {}}>
        <Player store={shownStore} session={shownSession} families={families} />
      </PanelBoundary>
    );
  }
  const root = createRoot(container);
  root.render(<StrictMode>{options.readonly ? <PlayerRoot /> : <Root />}</StrictMode>);
  return {
    store,
    session,
    unmount: () => {
      void autosave.flush();
      autosave.stop();
      stopChange();
      stopInput();
      stopRemembering();
      window.removeEventListener('pagehide', flush);
      document.removeEventListener('visibilitychange', onVisibility);
      // a canvas keeps its WebGL context until it is garbage, and a page has room for 16:
      // each one goes back as the editor does
      const canvases = [...container.querySelectorAll('canvas')];
      root.unmount();
      for (const canvas of canvases) loseWebGlContext(canvas);
      for (const type of inside) container.removeEventListener(type, keepInside);
      releaseStyles();
      container.remove();
    },
  };
}

/** Loses the canvas's WebGL context if it has one, without making one where there was none. */
function loseWebGlContext(canvas: HTMLCanvasElement): void {
  // getContext('2d') is null exactly when the canvas already has another kind of context
  if (canvas.getContext('2d')) return;
  const gl = canvas.getContext('webgl2') ?? canvas.getContext('webgl');
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
}
