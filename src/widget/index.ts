import { memoryStorage, validateProject, type EditorSession, type Project, type ProjectStorage, type ProjectStore } from '../document/index';
import { mountEditor } from '../ui/shell/mountEditor';
import { WORKSPACES } from '../ui/workspaces';

export interface MountOptions {
  /** The project to open (checked by the schema); default the sample. */
  project?: Project;
  /** 'browser' keeps the project in IndexedDB across reloads; default 'memory' (the host keeps it). */
  storage?: 'browser' | 'memory' | ProjectStorage;
  /** Every finished change of the project: an edit, a whole drag, undo, redo, an opened file. */
  onChange?: (project: Project) => void;
  /** Live updates as well: every step of a drag. */
  onInput?: (project: Project) => void;
}

export interface EditorHandle {
  readonly store: ProjectStore;
  readonly session: EditorSession;
  getProject(): Project;
  /** Replaces the project (one undoable step); a project that fails the schema is refused. */
  setProject(project: unknown): void;
  unmount(): void;
}

/** Embeds the editor in `element` of a host page. */
export async function mount(element: HTMLElement, options: MountOptions = {}): Promise<EditorHandle> {
  let initialProject: Project | undefined;
  if (options.project !== undefined) {
    const checked = validateProject(options.project);
    if (!checked.ok) throw new Error(`inbetween: the project passed to mount() is invalid: ${checked.error}`);
    initialProject = checked.project;
  }
  const storage = options.storage === 'browser' ? undefined : options.storage === 'memory' || !options.storage ? memoryStorage() : options.storage;
  const mounted = await mountEditor(element, {
    workspace: WORKSPACES.path,
    storage, initialProject, onChange: options.onChange, onInput: options.onInput,
    // embedded: the host owns saving unless it asked for the browser's storage, and the
    // editor takes the keyboard only once it was clicked
    showSaveState: options.storage === 'browser' || (typeof options.storage === 'object'),
    keyboard: 'focus',
  });
  return {
    store: mounted.store,
    session: mounted.session,
    getProject: () => mounted.store.project,
    setProject: (project) => {
      const checked = validateProject(project);
      if (!checked.ok) throw new Error(`inbetween: setProject refused the project: ${checked.error}`);
      mounted.store.apply('Replace project', () => checked.project);
    },
    unmount: mounted.unmount,
  };
}

/**
 * `<inbetween-editor>`: the editor as a custom element. It fills its own box (give it a
 * height), keeps its project in memory (attribute storage="browser" for IndexedDB), and
 * dispatches `change` (project as `detail`) after every finished change and `input` on every
 * live update of a drag, as form controls do; the editor's own controls' events stay inside.
 */
export class InbetweenEditorElement extends HTMLElement {
  private handle: Promise<EditorHandle> | null = null;
  private pendingUnmount: ReturnType<typeof setTimeout> | null = null;

  connectedCallback(): void {
    // moved within the page (removed and inserted in one task): keep the same editor
    if (this.pendingUnmount !== null) {
      clearTimeout(this.pendingUnmount);
      this.pendingUnmount = null;
    }
    if (this.handle) return;
    this.style.display ||= 'block';
    this.handle = mount(this, {
      storage: this.getAttribute('storage') === 'browser' ? 'browser' : 'memory',
      onChange: (project) => this.dispatchEvent(new CustomEvent('change', { detail: project })),
      onInput: (project) => this.dispatchEvent(new CustomEvent('input', { detail: project })),
    });
  }

  disconnectedCallback(): void {
    this.pendingUnmount = setTimeout(() => {
      this.pendingUnmount = null;
      const handle = this.handle;
      this.handle = null;
      void handle?.then((h) => h.unmount());
    }, 0);
  }

  /** The editor's handle, once mounted. */
  get editor(): Promise<EditorHandle> | null {
    return this.handle;
  }
}

if (typeof customElements !== 'undefined' && !customElements.get('inbetween-editor')) {
  customElements.define('inbetween-editor', InbetweenEditorElement);
}
