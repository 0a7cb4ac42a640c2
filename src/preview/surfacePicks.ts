import type { EditorSession, SurfacePathResult } from '../document/index';

/** The Surface family's two tools (the session's tool in hand). */
export const ACROSS_TOOL = 'surface-across';
export const DROP_TOOL = 'surface-drop';

/**
 * What the surface tools have picked and found: the first vertex of a path across (waiting
 * for the second), the last path found, and the last message (a miss, a refusal). Not the
 * project (nothing here is undone or saved) and not the session's view (which is remembered
 * as plain values): the preview layer writes it, the Surface panel reads it.
 */
export interface SurfacePicksState {
  /** The mesh the picks are on (they are cleared when it changes). */
  readonly meshKey: unknown;
  readonly from: number | null;
  readonly result: SurfacePathResult | null;
  readonly message: string | null;
}

export class SurfacePicks {
  private state: SurfacePicksState = { meshKey: null, from: null, result: null, message: null };
  private readonly listeners = new Set<() => void>();

  readonly getSnapshot = (): SurfacePicksState => this.state;
  readonly subscribe = (listener: () => void): (() => void) => {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  };

  set(change: Partial<SurfacePicksState>): void {
    this.state = { ...this.state, ...change };
    for (const listener of this.listeners) listener();
  }

  /** Forgets everything picked on another mesh than `meshKey` (another sample, another detail). */
  onMesh(meshKey: unknown): void {
    if (meshKey !== this.state.meshKey) this.set({ meshKey, from: null, result: null, message: null });
  }
}

const picksOfSession = new WeakMap<EditorSession, SurfacePicks>();

/** The picks of an editor (one a session: the preview layer and the panel share it). */
export function surfacePicks(session: EditorSession): SurfacePicks {
  let picks = picksOfSession.get(session);
  if (!picks) picksOfSession.set(session, (picks = new SurfacePicks()));
  return picks;
}
