import { createContext, useCallback, useContext, useRef, useSyncExternalStore } from 'react';
import {
  animatesRecords, evaluateProject, focusOf, projectAt,
  type EditorSession, type EvaluatedProject, type Focus, type Project, type ProjectStore, type SessionState, type TrackTarget,
} from '../../document/index';
import type { OrthoOverlay } from './orthoOverlay';

export interface Notice {
  readonly kind: 'error' | 'info';
  readonly text: string;
}

/**
 * What every panel works with, outside React: the project store (with undo), the session
 * (selection, playback, tool, view), and the shell's ways to speak and to frame the views.
 * React only reads these and sends commands (tldraw's split of editor and components).
 */
export interface EditorContextValue {
  readonly store: ProjectStore;
  readonly session: EditorSession;
  /** Says something in the shell's notice line. */
  notify(notice: Notice | null): void;
  /** Frames every view on the project (after a whole new project came in). */
  reframe(): void;
  /** Counts reframe() calls: views frame again when it changes. */
  readonly frameRequest: number;
  /** What other families draw in orthographic 2D views (the camera's target in the path's views). */
  readonly orthoOverlays: readonly OrthoOverlay[];
  /** Points every family wants a framed view to include (flat xyz). */
  framePoints(evaluated: EvaluatedProject): number[];
  /** The ids of the families on show (a panel offers what only another family can edit when it is there). */
  readonly familyIds: readonly string[];
  /** A keyed number in words, as the family that owns it names it (else its field). */
  fieldLabel(project: Project, target: TrackTarget): string;
  /** Whether this editor has the keyboard (always in the app; embedded, after a click in it): the preview's keys (B, Escape) ask too. */
  hasKeyboard(): boolean;
}

export const EditorContext = createContext<EditorContextValue | null>(null);

export function useEditor(): EditorContextValue {
  const value = useContext(EditorContext);
  if (!value) throw new Error('useEditor outside an EditorContext');
  return value;
}

/** The project now; re-renders when it changes. */
export function useProject(): Project {
  const { store } = useEditor();
  return useSyncExternalStore(store.subscribe, store.getSnapshot);
}

/**
 * One value read from the project; re-renders only when that value changes (compared with
 * Object.is, so `select` should return a number, a string or a record the project keeps):
 * what the transport and the top bar use, so a drag that moves a key does not redraw them.
 */
export function useProjectValue<T>(select: (project: Project) => T): T {
  const { store } = useEditor();
  return useSyncExternalStore(store.subscribe, () => select(store.getSnapshot()));
}

/**
 * The project as it is at the playhead: its animated paths and cameras set from
 * their tracks. The project itself where nothing of those is animated, and then the playhead
 * moving re-renders nothing.
 */
export function useProjectAtPlayhead(): Project {
  const project = useProject();
  const { session } = useEditor();
  const animated = animatesRecords(project);
  const timeSec = useSyncExternalStore(session.subscribe, () => (animated ? session.getSnapshot().playback.timeSec : 0));
  return animated ? projectAt(project, Math.min(project.durationSec, Math.max(0, timeSec))) : project;
}

/** The project evaluated as it is at the playhead (memoized, so this is cheap when nothing changed). */
export function useEvaluated(): EvaluatedProject {
  return evaluateProject(useProjectAtPlayhead());
}

let lastAtPlayhead: { project: Project; timeSec: number; evaluated: EvaluatedProject } | null = null;

/**
 * The project evaluated at the playhead now (what useEvaluated gives), for a handler or a
 * selector; the last answer is kept, so the many parts that read it after an edit share one.
 */
export function evaluatedAtPlayhead(store: ProjectStore, session: EditorSession): EvaluatedProject {
  const project = store.getSnapshot();
  const timeSec = playheadOf(store, session);
  const last = lastAtPlayhead;
  if (last && last.project === project && last.timeSec === timeSec) return last.evaluated;
  const evaluated = evaluateProject(animatesRecords(project) ? projectAt(project, timeSec) : project);
  lastAtPlayhead = { project, timeSec, evaluated };
  return evaluated;
}

/**
 * One value worked out from the project evaluated at the playhead; re-renders only when that
 * value changes (compared with Object.is, so `select` should return a string, a number or a
 * record the evaluation keeps): for a part of a panel that shows one thing of the project (the
 * preview's legend, the path's curve in a view), which a drag that moves a key should not
 * redraw with all the panel holds.
 */
export function useEvaluatedValue<T>(select: (evaluated: EvaluatedProject) => T): T {
  const { store, session } = useEditor();
  return useSyncExternalStore(useStoreAndSession(), () => select(evaluatedAtPlayhead(store, session)));
}

/** Subscribes to both the project and the session (what the project at the playhead depends on). */
function useStoreAndSession(): (changed: () => void) => () => void {
  const { store, session } = useEditor();
  return useCallback((changed: () => void) => {
    const stops = [store.subscribe(changed), session.subscribe(changed)];
    return () => stops.forEach((stop) => stop());
  }, [store, session]);
}

/** How long a drag rests (no change) before the readouts that wait for its end are brought up to date. */
export const SETTLE_MS = 250;

/**
 * One timer for every readout of a store waiting for its drag to rest: a step of the drag only
 * notes when it came (no timer set and cleared per readout per step); the timer, once due,
 * looks again and tells the readouts when SETTLE_MS have passed since the last step.
 */
class Settler {
  readonly waiting = new Set<() => void>();
  private lastStep = 0;
  private timer: ReturnType<typeof setTimeout> | undefined;

  step(): void {
    this.lastStep = Date.now();
    this.timer ??= setTimeout(this.due, SETTLE_MS);
  }

  private readonly due = (): void => {
    const left = this.lastStep + SETTLE_MS - Date.now();
    this.timer = left > 0 ? setTimeout(this.due, left) : undefined;
    if (left <= 0) for (const settle of [...this.waiting]) settle();
  };
}

const settlers = new WeakMap<ProjectStore, Settler>();
function settlerOf(store: ProjectStore): Settler {
  let settler = settlers.get(store);
  if (!settler) settlers.set(store, (settler = new Settler()));
  return settler;
}

/**
 * A readout's value worked out from the project evaluated at the playhead, which a drag does
 * not redraw at every step (issue 16, defect 10: the views follow a drag live, the numbers
 * about it need not): outside a gesture it follows every change, as useEvaluatedValue does;
 * during one it keeps the value it had and is read again when the gesture ends (or is
 * cancelled), and, unless `idle` is false, once the drag has rested SETTLE_MS. `live` makes it
 * follow a gesture's every step after all (the panel's own scrubbed field). `isEqual` keeps the
 * value it had when a new one is the same (a selector that builds a new array).
 */
export function useSettledValue<T>(select: (evaluated: EvaluatedProject) => T, options: { idle?: boolean; live?: boolean; isEqual?: (a: T, b: T) => boolean } = {}): T {
  const { store, session } = useEditor();
  const { idle = true, live = false, isEqual = Object.is } = options;
  const held = useRef<{ value: T; stale: boolean } | null>(null);
  const following = useRef(live);
  following.current = live;
  const subscribe = useCallback((changed: () => void) => {
    const settler = settlerOf(store);
    const now = () => {
      if (held.current) held.current.stale = true;
      changed();
    };
    const later = () => {
      if (!store.inGesture || following.current) now();
      else if (idle) settler.step();
    };
    if (idle) settler.waiting.add(now);
    const stops = [store.subscribe(later), session.subscribe(later), store.subscribeGestureEnds(now)];
    return () => {
      settler.waiting.delete(now);
      stops.forEach((stop) => stop());
    };
  }, [store, session, idle]);
  return useSyncExternalStore(subscribe, () => {
    const last = held.current;
    if (last && !last.stale && store.inGesture && !live) return last.value;
    const next = select(evaluatedAtPlayhead(store, session));
    if (last && isEqual(last.value, next)) {
      last.stale = false;
      return last.value;
    }
    held.current = { value: next, stale: false };
    return next;
  });
}

export function useSession(): SessionState {
  const { session } = useEditor();
  return useSyncExternalStore(session.subscribe, session.getSnapshot);
}

/** The records this workspace edits; re-renders only when one of them is another record (not on every edit). */
export function useFocus(): Focus {
  const { store } = useEditor();
  const last = useRef<Focus | null>(null);
  return useSyncExternalStore(store.subscribe, () => {
    const next = focusOf(store.getSnapshot());
    const before = last.current;
    if (before && before.objectId === next.objectId && before.pathId === next.pathId && before.cameraId === next.cameraId) return before;
    return (last.current = next);
  });
}

/** The playhead, kept within the scene. */
export function usePlayhead(): number {
  const { session } = useEditor();
  const duration = useProjectValue(durationOf);
  return Math.min(duration, Math.max(0, useSyncExternalStore(session.subscribe, () => session.getSnapshot().playback.timeSec)));
}

/** The playhead now, for a handler (paste at the playhead) in a panel that does not redraw with it. */
export function playheadOf(store: ProjectStore, session: EditorSession): number {
  return Math.min(store.project.durationSec, Math.max(0, session.getSnapshot().playback.timeSec));
}

const durationOf = (project: Project): number => project.durationSec;

/**
 * A view setting of the session (not the project, not undone): its value (or `fallback`
 * when unset or of another type) and a setter.
 */
type Widen<T> = T extends boolean ? boolean : T extends number ? number : T;

export function useViewSetting<T extends string | number | boolean>(name: string, fallback: T): [Widen<T>, (value: Widen<T>) => void] {
  const { session } = useEditor();
  // its own value only: a view setting's panel is not drawn again at every frame of playback
  const raw = useSyncExternalStore(session.subscribe, () => session.getSnapshot().view[name]);
  const value = (typeof raw === typeof fallback ? raw : fallback) as Widen<T>;
  const set = useCallback((next: Widen<T>) => session.setView({ [name]: next }), [session, name]);
  return [value, set];
}

/** Goes to a time, on a frame, as a frame-based tool's scrubbing does; stops playback. */
export function goToTime(store: ProjectStore, session: EditorSession, timeSec: number): void {
  const { durationSec, fps } = store.project;
  session.setPlayback({ playing: false, timeSec: Math.min(durationSec, Math.max(0, Math.round(timeSec * fps) / fps)) });
}
