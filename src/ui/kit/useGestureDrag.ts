import { useCallback, useEffect, useRef, type PointerEvent } from 'react';
import type { ProjectStore } from '../../document/index';
import { releaseFocus } from './focus';

interface ActiveDrag {
  readonly pointerId: number;
  readonly element: Element;
  readonly gesture: boolean;
  readonly onMove: (event: PointerEvent) => void;
  readonly onEnd?: (cancelled: boolean) => void;
}

/**
 * Drags that edit the project: press starts one (the pointer is captured by the nearest
 * svg, so the drag goes on outside it; `label` begins one undo step, null for a drag that
 * edits nothing such as a pan or a scrub), moves call the drag's own onMove, release ends
 * the step. Escape during the drag cancels it: the project goes back to what it was before
 * the press and no undo step is left (as in Blender). An undo in the middle ends the drag.
 */
export function useGestureDrag(store: ProjectStore) {
  const active = useRef<ActiveDrag | null>(null);

  const finish = useCallback((cancel: boolean) => {
    const drag = active.current;
    if (!drag) return;
    active.current = null;
    if (drag.element.hasPointerCapture?.(drag.pointerId)) drag.element.releasePointerCapture(drag.pointerId);
    if (drag.gesture) {
      if (cancel) store.cancelGesture();
      else store.endGesture();
    }
    drag.onEnd?.(cancel);
  }, [store]);

  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      if (event.key !== 'Escape' || !active.current) return;
      event.preventDefault();
      event.stopImmediatePropagation();
      finish(true);
    };
    // capture: the drag's Escape is its own, before the shell's (which clears the selection)
    window.addEventListener('keydown', onKey, true);
    return () => window.removeEventListener('keydown', onKey, true);
  }, [finish]);

  const start = useCallback((event: PointerEvent, label: string | null, onMove: (event: PointerEvent) => void, onEnd?: (cancelled: boolean) => void) => {
    releaseFocus();
    finish(false);
    const element = (event.currentTarget as Element).closest('svg') ?? (event.currentTarget as Element);
    element.setPointerCapture?.(event.pointerId);
    if (label !== null) store.beginGesture(label);
    active.current = { pointerId: event.pointerId, element, gesture: label !== null, onMove, onEnd };
  }, [store, finish]);

  const handlers = {
    onPointerMove: (event: PointerEvent) => {
      const drag = active.current;
      if (!drag) return;
      // an undo or another edit in the middle of the drag ended its gesture: the drag ends with it
      if (drag.gesture && !store.inGesture) {
        active.current = null;
        drag.onEnd?.(true);
        return;
      }
      drag.onMove(event);
    },
    onPointerUp: () => finish(false),
    onPointerCancel: () => finish(true),
  };

  return { start, handlers, isDragging: () => active.current !== null };
}
