import type { Project } from './schema/index';

type Key = string | number;
/** One changed place in the project: what was there before the edit and after it. */
export interface Change {
  readonly path: readonly Key[];
  readonly before: unknown;
  readonly after: unknown;
}
export interface HistoryEntry {
  readonly label: string;
  readonly changes: readonly Change[];
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/**
 * The places where `b` differs from `a`. Edits copy only the path they change, so
 * unchanged subtrees are the same objects and are skipped by reference; arrays that
 * change length are recorded whole.
 */
export function diff(a: unknown, b: unknown, path: Key[] = [], out: Change[] = []): Change[] {
  if (Object.is(a, b)) return out;
  if (Array.isArray(a) && Array.isArray(b) && a.length === b.length) {
    for (let i = 0; i < a.length; i++) diff(a[i], b[i], [...path, i], out);
    return out;
  }
  if (isRecord(a) && isRecord(b)) {
    const keys = Object.keys(a);
    if (keys.length === Object.keys(b).length && keys.every((k) => k in b)) {
      for (const k of keys) diff(a[k], b[k], [...path, k], out);
      return out;
    }
  }
  out.push({ path, before: a, after: b });
  return out;
}

function setIn(root: unknown, path: readonly Key[], value: unknown, depth = 0): unknown {
  if (depth === path.length) return value;
  const key = path[depth]!;
  if (Array.isArray(root)) {
    const copy = root.slice();
    copy[key as number] = setIn(root[key as number], path, value, depth + 1);
    return copy;
  }
  const record = root as Record<string, unknown>;
  return { ...record, [key]: setIn(record[key as string], path, value, depth + 1) };
}

export function applyChanges(project: Project, changes: readonly Change[], side: 'before' | 'after'): Project {
  let next: unknown = project;
  for (const change of changes) next = setIn(next, change.path, change[side]);
  return next as Project;
}

/**
 * The open project and its undo history. Every edit is one step, stored as the diff it
 * made; a gesture (one drag) collects many live updates into one step, or is cancelled
 * and leaves nothing behind. Listeners hear
 * every change of the project, whether by edit, gesture, undo or redo.
 */
export class ProjectStore {
  private current: Project;
  private readonly undoStack: HistoryEntry[] = [];
  private readonly redoStack: HistoryEntry[] = [];
  private gesture: { label: string; base: Project } | null = null;
  private version = 0;
  private readonly listeners = new Set<() => void>();
  private readonly commitListeners = new Set<() => void>();
  private readonly gestureEndListeners = new Set<() => void>();

  constructor(project: Project, private readonly limit = 500) {
    this.current = project;
  }

  get project(): Project {
    return this.current;
  }
  get canUndo(): boolean {
    return this.undoStack.length > 0;
  }
  get canRedo(): boolean {
    return this.redoStack.length > 0;
  }
  get undoLabel(): string | null {
    return this.undoStack[this.undoStack.length - 1]?.label ?? null;
  }
  get redoLabel(): string | null {
    return this.redoStack[this.redoStack.length - 1]?.label ?? null;
  }

  subscribe = (listener: () => void): (() => void) => {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  };

  getSnapshot = (): Project => this.current;

  /**
   * Hears each finished change: an edit, the end of a gesture, an undo or a redo; not the
   * live updates inside a drag. (For hosts that want one event per change.)
   */
  subscribeCommits = (listener: () => void): (() => void) => {
    this.commitListeners.add(listener);
    return () => this.commitListeners.delete(listener);
  };

  /**
   * Hears the end of each gesture, ended or cancelled, whether or not it changed the project:
   * for what waits for a drag to end (the readouts a drag does not redraw at every step).
   */
  subscribeGestureEnds = (listener: () => void): (() => void) => {
    this.gestureEndListeners.add(listener);
    return () => this.gestureEndListeners.delete(listener);
  };

  /** One edit, one undo step. */
  apply(label: string, edit: (project: Project) => Project): void {
    if (this.gesture) this.endGesture();
    const before = this.current;
    const next = edit(before);
    this.set(next);
    this.record(label, before, next);
  }

  /**
   * A field's edit: a step of the drag in progress (a scrubbed label, a slider) when there
   * is one, else an undo step of its own named `label` (typed, stepped with the arrows).
   */
  edit(label: string, edit: (project: Project) => Project): void {
    if (this.gesture) this.updateGesture(edit);
    else this.apply(label, edit);
  }

  /** Starts a gesture (a drag): updates until endGesture make one undo step. */
  beginGesture(label: string): void {
    if (this.gesture) this.endGesture();
    this.gesture = { label, base: this.current };
  }

  updateGesture(edit: (project: Project) => Project): void {
    if (!this.gesture) throw new Error('updateGesture outside a gesture');
    this.set(edit(this.current));
  }

  endGesture(): void {
    const gesture = this.gesture;
    if (!gesture) return;
    this.gesture = null;
    this.record(gesture.label, gesture.base, this.current);
    this.gestureEnded();
  }

  /**
   * Ends the gesture by putting back the project it started from, with no undo step (Escape
   * during a drag, as in Blender). Listeners hear the change back.
   */
  cancelGesture(): void {
    const gesture = this.gesture;
    if (!gesture) return;
    this.gesture = null;
    this.set(gesture.base);
    this.gestureEnded();
  }

  private gestureEnded(): void {
    for (const listener of this.gestureEndListeners) listener();
  }

  /** The label of the gesture under way, or null. */
  get gestureLabel(): string | null {
    return this.gesture?.label ?? null;
  }

  get inGesture(): boolean {
    return this.gesture !== null;
  }

  undo(): void {
    if (this.gesture) this.endGesture();
    const entry = this.undoStack.pop();
    if (!entry) return;
    this.redoStack.push(entry);
    this.set(applyChanges(this.current, entry.changes, 'before'));
    this.committed();
  }

  redo(): void {
    if (this.gesture) this.endGesture();
    const entry = this.redoStack.pop();
    if (!entry) return;
    this.undoStack.push(entry);
    this.set(applyChanges(this.current, entry.changes, 'after'));
    this.committed();
  }

  private record(label: string, before: Project, after: Project): void {
    const changes = diff(before, after);
    if (changes.length === 0) return;
    this.undoStack.push({ label, changes });
    if (this.undoStack.length > this.limit) this.undoStack.shift();
    this.redoStack.length = 0;
    this.committed();
  }

  private committed(): void {
    this.version += 1;
    for (const listener of this.commitListeners) listener();
  }

  /** Counts finished changes: a snapshot for whatever shows the history (the Undo button). */
  get historyVersion(): number {
    return this.version;
  }

  private set(next: Project): void {
    if (next === this.current) return;
    this.current = next;
    for (const listener of this.listeners) listener();
  }
}
