import { StrictMode, useEffect, useState, useSyncExternalStore } from 'react';
import { createRoot } from 'react-dom/client';
import {
  indexedDbStorage, loadAutosaved, ProjectStore, replaceProject, sampleProject, startAutosave,
  type Project, type ProjectStorage, type SaveState,
} from '../document/index';
import { Editor } from './Editor';
import { PanelBoundary } from './PanelBoundary';

export interface MountEditorOptions {
  /** Where the project is kept between sessions; default IndexedDB. */
  storage?: ProjectStorage;
  /** The project to open when nothing was saved; default the sample. */
  initialProject?: Project;
  /** Called after every finished change of the project (an edit, a whole drag, undo, redo, open). */
  onChange?: (project: Project) => void;
  /** Live updates too: every step of a drag. */
  onInput?: (project: Project) => void;
  /** Whether the status line says "Saved" (not for hosts that keep the project themselves). */
  showSaveState?: boolean;
  /** 'page': shortcuts work anywhere on the page (the editor is the page); 'focus': only after the editor was clicked. */
  keyboard?: 'page' | 'focus';
}

export interface MountedEditor {
  readonly store: ProjectStore;
  unmount(): void;
}

/**
 * Opens the editor in `element`: the autosaved project if there is one (else the given
 * or sample project), saved again on every change and when the page is hidden.
 */
export async function mountEditor(element: HTMLElement, options: MountEditorOptions = {}): Promise<MountedEditor> {
  const storage = options.storage ?? indexedDbStorage();
  let notice: string | null = null;
  let project = options.initialProject ?? sampleProject();
  try {
    const saved = await loadAutosaved(storage);
    if (saved?.ok) project = saved.project;
    else if (saved) notice = `The autosaved project could not be opened (${saved.error}); it was kept aside and ${options.initialProject ? 'the given project' : 'the sample'} opened instead.`;
  } catch (error) {
    notice = `The browser's storage could not be read (${(error as Error).message}); changes may not be saved.`;
  }
  const store = new ProjectStore(project);
  let reportSaveState: (state: SaveState) => void = () => {};
  const autosave = startAutosave(store, storage, { onState: (state) => reportSaveState(state) });
  const stopChange = options.onChange ? store.subscribeCommits(() => options.onChange!(store.project)) : () => {};
  const stopInput = options.onInput ? store.subscribe(() => options.onInput!(store.project)) : () => {};
  const unsubscribe = () => {
    stopChange();
    stopInput();
  };
  const flush = () => void autosave.flush();
  const onVisibility = () => document.visibilityState === 'hidden' && flush();
  window.addEventListener('pagehide', flush);
  document.addEventListener('visibilitychange', onVisibility);

  function Root() {
    const [saveState, setSaveState] = useState<SaveState>('saved');
    useEffect(() => {
      reportSaveState = setSaveState;
      return () => {
        reportSaveState = () => {};
      };
    }, []);
    // the editor's own boundary keeps its top bar; this one catches what fails above it
    const project = useSyncExternalStore(store.subscribe, store.getSnapshot);
    return (
      <PanelBoundary resetKey={project} onUndo={() => store.undo()}
        onSample={() => store.apply('New project from sample', (p) => replaceProject(p, sampleProject()))}>
        <Editor store={store} saveState={options.showSaveState === false ? undefined : saveState} initialNotice={notice} keyboard={options.keyboard ?? 'page'} />
      </PanelBoundary>
    );
  }
  const root = createRoot(element);
  root.render(<StrictMode><Root /></StrictMode>);
  return {
    store,
    unmount: () => {
      void autosave.flush();
      autosave.stop();
      unsubscribe();
      window.removeEventListener('pagehide', flush);
      document.removeEventListener('visibilitychange', onVisibility);
      root.unmount();
    },
  };
}
