import { useState, type PointerEvent } from 'react';
import { drawPath, type PathDoc, type Vec3 } from '../../../document/index';
import type { EditorContextValue } from '../../kit/editorContext';
import { withViewCoordinates, type ViewAxes } from '../../kit/orthoView';

/** The session tool that draws a path by hand in the Path panel's views. */
export const DRAW_TOOL = 'draw';

/** Points closer than this to the last recorded one are the pointer's jitter at rest, not the drawing. */
const MIN_STEP_PX = 1.5;

/**
 * The Draw tool in one orthographic view: a press starts recording the pointer (where it is
 * in the view's two coordinates, the third that of the path's last key, and when), each
 * move adds a point, the release hands the drawing to the document (drawPath: kept, smoothed
 * and fitted with keys, one undo step). Escape drops the drawing.
 */
export function useDrawTool(editor: EditorContextValue, axes: ViewAxes, pathNow: () => PathDoc | null, onDrawn: () => void) {
  const { store, notify } = editor;
  const [live, setLive] = useState<number[] | null>(null);
  const begin = (
    event: PointerEvent,
    toWorld: (event: PointerEvent) => [number, number],
    localPx: (event: PointerEvent) => [number, number],
    startDrag: (event: PointerEvent, label: null, onMove: (event: PointerEvent) => void, onEnd: (cancelled: boolean) => void) => void,
  ) => {
    const path = pathNow();
    if (!path) return;
    const depthFrom: Vec3 = path.keys[path.keys.length - 1]?.position ?? [0, 0, 0];
    const points: number[] = [], timesSec: number[] = [];
    const t0 = event.timeStamp;
    let lastPx: [number, number] | null = null;
    const record = (e: PointerEvent) => {
      const px = localPx(e);
      if (lastPx && Math.hypot(px[0] - lastPx[0], px[1] - lastPx[1]) < MIN_STEP_PX) return;
      lastPx = px;
      const [wx, wy] = toWorld(e);
      points.push(...withViewCoordinates(axes, depthFrom, wx, wy));
      timesSec.push(Math.max(0, (e.timeStamp - t0) / 1000));
      setLive(points.slice());
    };
    record(event);
    startDrag(event, null, record, (cancelled) => {
      setLive(null);
      if (cancelled) return;
      if (points.length < 6) {
        notify({ kind: 'info', text: 'Draw tool: press and drag across the view to draw a path (a click draws nothing).' });
        return;
      }
      const result = drawPath(store.project, path.id, points, timesSec);
      if ('refusal' in result) {
        notify({ kind: 'error', text: `The drawing was not used: ${result.refusal}. The path was not changed.` });
        return;
      }
      store.apply('Draw a path', () => result.project);
      onDrawn();
    });
  };
  return { live, begin };
}
