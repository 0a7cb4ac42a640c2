import type { Id } from './ids';

/**
 * What is selected: a record of a family (`recordId`), optionally one of its keys
 * (`keyId`) in one of its key lists (`part`: 'distanceKeys', 'target', ...). Selections
 * name ids, so they survive keys being added, removed or reordered around them.
 */
export interface Selection {
  readonly family: string;
  readonly recordId: Id;
  readonly part?: string;
  readonly keyId: Id | null;
  /** More than one item of `part` at once (a lattice's control points, by index), when the family selects many. */
  readonly items?: readonly number[];
}

/** The transport: where the playhead is and whether it runs. */
export interface Playback {
  readonly timeSec: number;
  readonly playing: boolean;
  readonly loop: boolean;
}

/**
 * Everything the editor remembers that is not the project and is never undone: the
 * selection, the playhead, the tool in hand, and view settings (each family's own, by
 * name, e.g. ticks on the path or which tab is open). Like the project store it is a
 * plain object outside React: React reads it with useSyncExternalStore, and the preview,
 * shortcuts and tests drive it directly (the split of tldraw's editor and Theatre's studio).
 */
export interface SessionState {
  readonly selection: Selection | null;
  readonly playback: Playback;
  /** The tool in hand in the preview (a family's gizmo: 'rotate', 'move'), or 'none'. */
  readonly tool: string;
  readonly view: Readonly<Record<string, unknown>>;
  /** Counts requests to frame every view on the project (a whole new project came in). */
  readonly frameRequest: number;
}

export class EditorSession {
  private state: SessionState;
  private readonly listeners = new Set<() => void>();

  /** `onView` hears every change of the view settings (to remember them per browser). */
  constructor(initial: Partial<SessionState> = {}, private readonly onView?: (view: Readonly<Record<string, unknown>>) => void) {
    this.state = {
      selection: initial.selection ?? null,
      playback: initial.playback ?? { timeSec: 0, playing: false, loop: true },
      tool: initial.tool ?? 'none',
      view: initial.view ?? {},
      frameRequest: 0,
    };
  }

  subscribe = (listener: () => void): (() => void) => {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  };

  getSnapshot = (): SessionState => this.state;

  get selection(): Selection | null {
    return this.state.selection;
  }
  get playback(): Playback {
    return this.state.playback;
  }
  get tool(): string {
    return this.state.tool;
  }
  get view(): Readonly<Record<string, unknown>> {
    return this.state.view;
  }

  /** Selects (null: nothing). */
  select(selection: Selection | null): void {
    const current = this.state.selection;
    if (current === selection || (current && selection && sameSelection(current, selection))) return;
    this.set({ ...this.state, selection });
  }

  /** Whether the selection is of `family` (and of `part`, when given). */
  isSelected(family: string, part?: string): boolean {
    const s = this.state.selection;
    return s !== null && s.family === family && (part === undefined || s.part === part);
  }

  setPlayback(change: Partial<Playback>): void {
    const playback = { ...this.state.playback, ...change };
    if (playback.timeSec === this.state.playback.timeSec && playback.playing === this.state.playback.playing && playback.loop === this.state.playback.loop) return;
    this.set({ ...this.state, playback });
  }

  setTool(tool: string): void {
    if (tool !== this.state.tool) this.set({ ...this.state, tool });
  }

  /** Asks every view to frame the project again. */
  requestFrame(): void {
    this.set({ ...this.state, frameRequest: this.state.frameRequest + 1 });
  }

  /** Changes view settings; `onView` hears the result. */
  setView(change: Readonly<Record<string, unknown>>): void {
    const view = { ...this.state.view, ...change };
    this.set({ ...this.state, view });
    this.onView?.(view);
  }

  private set(next: SessionState): void {
    this.state = next;
    for (const listener of this.listeners) listener();
  }
}

function sameSelection(a: Selection, b: Selection): boolean {
  const itemsA = a.items ?? [], itemsB = b.items ?? [];
  return a.family === b.family && a.recordId === b.recordId && a.part === b.part && a.keyId === b.keyId
    && itemsA.length === itemsB.length && itemsA.every((x, i) => x === itemsB[i]);
}
