import { parseProject, type Project, type ProjectStorage } from '../document/index';
import { checkedProject, mountInShadow, workspaceOf, type EditorHandle, type WorkspaceId } from './mount';

const OWN_CSS = ':host { display: block; position: relative; } :host([hidden]) { display: none; } '
  + '.inbetween-message { all: initial; display: block; padding: 12px; font: 13px system-ui, sans-serif; color: #ffc9c9; background: #3a1f24; }';
let ownSheet: CSSStyleSheet | null = null;

/**
 * `<inbetween-editor>`: the editor as a custom element, in its own shadow root. It fills its
 * box (give it a height) and keeps its project in memory unless `storage="browser"`.
 *
 * Attributes (each also a property): `project` (the URL of a project file to open),
 * `workspace` (path, deform, ffd, path-tools, timeline), `readonly` (the player: preview and
 * transport only), `storage` ("memory" or "browser"; the property also takes a
 * ProjectStorage). The `project` property gets and sets the project itself.
 *
 * Events, once each, never the inner controls' own: `change` (detail: the project) after
 * every finished change by the user, `input` on every live step of a drag too, `select`
 * (detail: the selection or null), `time` (detail: { timeSec, playing }) whenever the
 * playhead moves; `error` (detail: { message }) when a project cannot be opened.
 *
 * Methods: play(), pause(), seek(timeSec), getProject(), setProject(project); `editor` is a
 * promise of the handle mount() gives.
 */
export class InbetweenEditorElement extends HTMLElement {
  static readonly observedAttributes = ['project', 'workspace', 'readonly', 'storage'];
  private readonly shadow: ShadowRoot;
  private handle: EditorHandle | null = null;
  /** Counts mounts begun: a mount that finds a newer one begun has been superseded. */
  private generation = 0;
  private started = false;
  private pendingDestroy: ReturnType<typeof setTimeout> | null = null;
  /** The project set before the editor was there, and a ProjectStorage given as the property. */
  private given: Project | null = null;
  private storageObject: ProjectStorage | null = null;
  private waiting: ((handle: EditorHandle) => void)[] = [];

  constructor() {
    super();
    this.shadow = this.attachShadow({ mode: 'open' });
    if (!ownSheet) {
      ownSheet = new CSSStyleSheet();
      ownSheet.replaceSync(OWN_CSS);
    }
    this.shadow.adoptedStyleSheets = [ownSheet];
  }

  connectedCallback(): void {
    // moved within the page (removed and inserted in one task): the same editor goes on
    if (this.pendingDestroy !== null) {
      clearTimeout(this.pendingDestroy);
      this.pendingDestroy = null;
    }
    if (!this.started) this.start();
  }

  disconnectedCallback(): void {
    this.pendingDestroy = setTimeout(() => {
      this.pendingDestroy = null;
      this.stop();
    }, 0);
  }

  attributeChangedCallback(name: string, before: string | null, after: string | null): void {
    if (!this.started || before === after) return;
    if (name !== 'project') this.start();
    else if (after && this.handle) void this.load(after).then((project) => project && this.handle?.setProject(project));
    else if (after) {
      // a mount on its way opens the new file rather than the project it was opening
      this.given = null;
      this.start();
    }
  }

  /** The project shown (null before the first one opened); setting it replaces it (one undoable step). */
  get project(): Project | null {
    return this.handle?.getProject() ?? this.given;
  }

  set project(project: unknown) {
    if (this.handle) {
      this.handle.setProject(project);
      return;
    }
    this.given = checkedProject(project, '<inbetween-editor>.project');
    if (this.started) this.start();
  }

  get workspace(): WorkspaceId {
    return (this.getAttribute('workspace') || 'path') as WorkspaceId;
  }

  set workspace(id: WorkspaceId) {
    workspaceOf(id);
    this.setAttribute('workspace', id);
  }

  get readonly(): boolean {
    return this.hasAttribute('readonly');
  }

  set readonly(on: boolean) {
    this.toggleAttribute('readonly', Boolean(on));
  }

  get readOnly(): boolean {
    return this.readonly;
  }

  set readOnly(on: boolean) {
    this.readonly = on;
  }

  get storage(): 'browser' | 'memory' | ProjectStorage {
    return this.storageObject ?? (this.getAttribute('storage') === 'browser' ? 'browser' : 'memory');
  }

  set storage(storage: 'browser' | 'memory' | ProjectStorage) {
    if (typeof storage === 'object' && storage !== null) {
      this.storageObject = storage;
      if (this.started) this.start();
    } else {
      this.storageObject = null;
      this.setAttribute('storage', storage === 'browser' ? 'browser' : 'memory');
    }
  }

  /** The handle (the one mount() gives), once the editor is there. */
  get editor(): Promise<EditorHandle> {
    return this.handle ? Promise.resolve(this.handle) : new Promise((resolve) => this.waiting.push(resolve));
  }

  getProject(): Project | null {
    return this.project;
  }

  setProject(project: unknown): void {
    this.project = project;
  }

  play(): void {
    this.whenReady((h) => h.play());
  }

  pause(): void {
    this.whenReady((h) => h.pause());
  }

  seek(timeSec: number): void {
    if (typeof timeSec !== 'number' || !Number.isFinite(timeSec)) throw new TypeError(`inbetween: seek(timeSec) needs a finite number of seconds, not ${String(timeSec)}`);
    this.whenReady((h) => h.seek(timeSec));
  }

  private whenReady(act: (handle: EditorHandle) => void): void {
    if (this.handle) act(this.handle);
    else this.waiting.push(act);
  }

  /** (Re)mounts from the attributes, keeping the project shown (a new workspace or mode loses undo). */
  private start(): void {
    this.started = true;
    const generation = ++this.generation;
    // the project shown goes on (a mount still on its way is superseded, its project kept too)
    this.given = this.handle?.getProject() ?? this.given;
    this.handle?.destroy();
    this.handle = null;
    this.shadow.replaceChildren();
    const url = this.getAttribute('project');
    void (async () => {
      const project = this.given ?? (url ? await this.load(url) : null);
      if (generation !== this.generation || (url && !project)) return;
      const handle = await mountInShadow(this.shadow, {
        project: project ?? undefined,
        workspace: this.workspace,
        readonly: this.readonly,
        storage: this.storage,
        storageKey: this.id || undefined,
        onChange: (p) => this.emit('change', p),
        onInput: (p) => this.emit('input', p),
        onSelect: (selection) => this.emit('select', selection),
        onTime: (time) => this.emit('time', time),
      });
      if (generation !== this.generation) {
        handle.destroy();
        return;
      }
      this.handle = handle;
      this.given = null;
      const waiting = this.waiting;
      this.waiting = [];
      for (const act of waiting) act(handle);
    })().catch((error: Error) => generation === this.generation && this.fail(error.message));
  }

  private stop(): void {
    this.generation += 1;
    this.started = false;
    this.given = this.handle?.getProject() ?? this.given;
    this.handle?.destroy();
    this.handle = null;
    this.shadow.replaceChildren();
  }

  /** A project file by URL, checked; null (and the error shown and dispatched) if it cannot be opened. */
  private async load(url: string): Promise<Project | null> {
    try {
      const response = await fetch(new URL(url, this.ownerDocument.baseURI));
      if (!response.ok) throw new Error(`the server answered ${response.status}`);
      const result = parseProject(await response.text());
      if (!result.ok) throw new Error(result.error);
      return result.project;
    } catch (error) {
      this.fail(`Could not open the project ${url}: ${(error as Error).message}`);
      return null;
    }
  }

  /** Says what went wrong, in the element (as text) and to the host (an `error` event). */
  private fail(message: string): void {
    const line = this.ownerDocument.createElement('p');
    line.className = 'inbetween-message';
    line.setAttribute('role', 'alert');
    line.textContent = message;
    if (!this.handle) this.shadow.replaceChildren(line);
    this.dispatchEvent(new CustomEvent('error', { detail: { message } }));
  }

  private emit(type: 'change' | 'input' | 'select' | 'time', detail: unknown): void {
    this.dispatchEvent(new CustomEvent(type, { detail, bubbles: true }));
  }
}
