import {
  indexedDbStorage, memoryStorage, scopedStorage, validateProject,
  type EditorSession, type Project, type ProjectStorage, type ProjectStore, type Selection,
} from '../document/index';
import { mountEditor } from '../ui/shell/mountEditor';
import { togglePlay } from '../ui/shell/usePlayback';
import type { Workspace } from '../ui/shell/workspace';
import { WORKSPACES } from '../ui/workspaces';

/** The workspaces an embedded editor can show (the app's routes: `#/path`, `#/deform`, ...). */
export type WorkspaceId = keyof typeof WORKSPACES;
export const WORKSPACE_IDS = Object.keys(WORKSPACES) as WorkspaceId[];

/** Where the playhead is, as the `time` event and onTime tell it. */
export interface TimeDetail {
  readonly timeSec: number;
  readonly playing: boolean;
}

export interface MountOptions {
  /** The project to open (checked by the schema); default the workspace's sample. */
  project?: Project;
  /** Which editor: 'path' (default), 'deform', 'ffd', 'path-tools', 'timeline'. */
  workspace?: WorkspaceId;
  /** The read-only player: the 3D preview and its transport, nothing that edits. */
  readonly?: boolean;
  /** 'browser' keeps the project in IndexedDB across reloads; default 'memory' (the host keeps it). */
  storage?: 'browser' | 'memory' | ProjectStorage;
  /** With storage 'browser': the name this editor's project is kept under (one for each editor of a site that keeps its project). */
  storageKey?: string;
  /** Every finished change of the project by the user: an edit, a whole drag, undo, redo, an opened file. */
  onChange?: (project: Project) => void;
  /** Live updates as well: every step of a drag. */
  onInput?: (project: Project) => void;
  /** The selection changed (null: nothing selected). */
  onSelect?: (selection: Selection | null) => void;
  /** The playhead moved: playback, scrubbing, seek(). */
  onTime?: (time: TimeDetail) => void;
}

/** An embedded editor or player: what mount() gives and what `<inbetween-editor>` does. */
export interface EditorHandle {
  readonly store: ProjectStore;
  readonly session: EditorSession;
  readonly workspace: WorkspaceId;
  getProject(): Project;
  /** Replaces the project (one undoable step, no change event); a project that fails the schema is refused. */
  setProject(project: unknown): void;
  play(): void;
  pause(): void;
  /** Moves the playhead to timeSec (clamped to the project's duration); playback goes on if it was on. */
  seek(timeSec: number): void;
  /** Takes the editor away with all it added to the page: listeners, timers, WebGL contexts, styles. */
  destroy(): void;
}

/** The workspace an id names, or a clear refusal. */
export function workspaceOf(id: string | null | undefined): Workspace {
  if (id === null || id === undefined || id === '') return WORKSPACES.path;
  const found = (WORKSPACES as Record<string, Workspace>)[id];
  if (!found) throw new Error(`inbetween: there is no workspace "${id}" (one of ${WORKSPACE_IDS.join(', ')})`);
  return found;
}

/** A project a host gave, checked; the error names the first bad field. */
export function checkedProject(project: unknown, where: string): Project {
  const checked = validateProject(project);
  if (!checked.ok) throw new Error(`inbetween: ${where} refused the project: ${checked.error}`);
  return checked.project;
}

/**
 * Embeds the editor (or, with `readonly`, the player) in `element`: in a shadow root of its
 * own, so the host's CSS does not reach it and its CSS does not reach the host. `element`
 * needs a height. The promise gives the handle once the project is open.
 */
export async function mount(element: HTMLElement, options: MountOptions = {}): Promise<EditorHandle> {
  // a box of its own inside the element, which destroy() takes away again
  const host = element.ownerDocument.createElement('div');
  host.style.height = '100%';
  element.append(host);
  try {
    return await mountInShadow(host.attachShadow({ mode: 'open' }), options, () => host.remove());
  } catch (error) {
    host.remove();
    throw error;
  }
}

/** The editor in a shadow root (mount()'s, or the custom element's own); `onDestroy` runs last. */
export async function mountInShadow(shadow: ShadowRoot, options: MountOptions, onDestroy: () => void = () => {}): Promise<EditorHandle> {
  const workspaceId = (options.workspace ?? 'path') as WorkspaceId;
  const workspace = workspaceOf(workspaceId);
  const initialProject = options.project === undefined ? undefined : checkedProject(options.project, 'mount()');
  const browser = options.storage === 'browser';
  const given = options.storage;
  // a widget's saved projects apart from the editor app's (on the same site) and from each other's
  const storage = given === 'browser' ? scopedStorage(indexedDbStorage(), options.storageKey ? `widget:${options.storageKey}` : 'widget')
    : given === 'memory' || !given ? memoryStorage() : given;
  // the host's own setProject is not the user's change: no change or input event for it
  let quiet = false;
  const mounted = await mountEditor(shadow, {
    workspace, storage, initialProject, readonly: options.readonly,
    onChange: (project) => !quiet && options.onChange?.(project),
    onInput: (project) => !quiet && options.onInput?.(project),
    // embedded: the host owns saving unless it asked for the browser's storage, and the
    // editor takes the keyboard only once it was clicked
    showSaveState: browser || typeof options.storage === 'object',
    keyboard: 'focus',
    rememberView: browser,
    shareAcrossTabs: options.storage !== undefined && options.storage !== 'memory',
  });
  const { store, session } = mounted;
  let selection = session.selection;
  let timeSec = session.playback.timeSec;
  const stopSession = session.subscribe(() => {
    if (session.selection !== selection) {
      selection = session.selection;
      options.onSelect?.(selection);
    }
    if (session.playback.timeSec !== timeSec) {
      timeSec = session.playback.timeSec;
      options.onTime?.({ timeSec, playing: session.playback.playing });
    }
  });
  let destroyed = false;
  return {
    store, session, workspace: workspaceId,
    getProject: () => store.project,
    setProject: (project) => {
      const checked = checkedProject(project, 'setProject');
      quiet = true;
      try {
        store.apply('Replace project', () => checked);
      } finally {
        quiet = false;
      }
      session.requestFrame();
    },
    play: () => {
      if (!session.playback.playing) togglePlay(store, session);
    },
    pause: () => session.setPlayback({ playing: false }),
    seek: (to) => {
      if (typeof to !== 'number' || !Number.isFinite(to)) throw new TypeError(`inbetween: seek(timeSec) needs a finite number of seconds, not ${String(to)}`);
      session.setPlayback({ timeSec: Math.min(store.project.durationSec, Math.max(0, to)) });
    },
    destroy: () => {
      if (destroyed) return;
      destroyed = true;
      stopSession();
      mounted.unmount();
      onDestroy();
    },
  };
}
