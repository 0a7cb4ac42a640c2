import { useCallback, useEffect, useMemo, useRef, useSyncExternalStore } from 'react';
import type { EditorSession, EvaluatedProject, Project, ProjectStore, TrackTarget } from '../../document/index';
import { EditorContext, type EditorContextValue } from '../kit/editorContext';
import type { TechniqueFamily } from '../kit/family';
import { PreviewPanel } from './PreviewPanel';
import { useShortcuts } from './shortcuts';
import { usePlayback } from './usePlayback';

export interface PlayerProps {
  /** The project's store; the player edits nothing (see readOnlyStore). */
  store: ProjectStore;
  session: EditorSession;
  families: readonly TechniqueFamily[];
}

/**
 * The read-only player: the 3D preview and its transport, nothing else (for documentation
 * pages and portfolios). It takes the keyboard once clicked: Space plays, Home / End and the
 * arrows move in time. The stores it is given refuse edits, so no gizmo, key or shortcut of
 * a family can change the project or select anything.
 */
export function Player({ store, session, families }: PlayerProps) {
  const root = useRef<HTMLDivElement>(null);
  const active = useRef(false);
  useEffect(() => {
    const onPointer = (event: PointerEvent) => {
      active.current = root.current !== null && event.composedPath().includes(root.current);
    };
    window.addEventListener('pointerdown', onPointer, true);
    return () => window.removeEventListener('pointerdown', onPointer, true);
  }, []);
  const playing = useSyncExternalStore(session.subscribe, () => session.playback.playing);
  usePlayback(store, session, playing);
  const frameRequest = useSyncExternalStore(session.subscribe, () => session.getSnapshot().frameRequest);
  const reframe = useCallback(() => session.requestFrame(), [session]);
  const framePoints = useCallback((evaluated: EvaluatedProject) => families.flatMap((f) => Array.from(f.framePoints?.(evaluated) ?? [])), [families]);
  const fieldLabel = useCallback((_: Project, target: TrackTarget) => target.field, []);
  const editor: EditorContextValue = useMemo(() => ({
    store, session, notify: () => {}, reframe, frameRequest, orthoOverlays: [], framePoints, familyIds: families.map((f) => f.id), fieldLabel,
    hasKeyboard: () => active.current,
  }), [store, session, reframe, frameRequest, framePoints, families, fieldLabel]);
  // the shell's keys only (time and playback): no family's
  useShortcuts(editor, [], active);
  return (
    <EditorContext.Provider value={editor}>
      <div className="editor player" ref={root} data-testid="player">
        <PreviewPanel families={families} chrome={false} />
      </div>
    </EditorContext.Provider>
  );
}

const EDITS = new Set<PropertyKey>(['apply', 'edit', 'beginGesture', 'updateGesture', 'endGesture', 'cancelGesture', 'undo', 'redo']);

/** The store as the player's panels and layers see it: every edit and undo does nothing. */
export function readOnlyStore(store: ProjectStore): ProjectStore {
  return readOnly(store, EDITS);
}

/** The session as the player's panels and layers see it: time, playback and view change; nothing is selected, no tool taken. */
export function readOnlySession(session: EditorSession): EditorSession {
  return readOnly(session, new Set(['select', 'setTool']));
}

function readOnly<T extends object>(target: T, refused: ReadonlySet<PropertyKey>): T {
  return new Proxy(target, {
    get(object, key) {
      if (refused.has(key)) return () => {};
      const value = Reflect.get(object, key, object) as unknown;
      return typeof value === 'function' ? value.bind(object) : value;
    },
  });
}
