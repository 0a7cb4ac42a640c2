import type { ProjectStore } from '../document/index';

/**
 * Escape during a layer's gizmo drag puts the project back as it was before the drag (no
 * undo step), as in Blender; `dragging` says whether this layer's drag is on, `cancelled`
 * forgets it. Listens in the capture phase, before the shell's Escape (which clears the
 * selection). Returns the listener's removal.
 */
export function cancelDragOnEscape(store: ProjectStore, dragging: () => boolean, cancelled: () => void): () => void {
  const onKey = (event: KeyboardEvent) => {
    if (event.key !== 'Escape' || !dragging() || !store.inGesture) return;
    event.stopImmediatePropagation();
    store.cancelGesture();
    cancelled();
  };
  window.addEventListener('keydown', onKey, true);
  return () => window.removeEventListener('keydown', onKey, true);
}
