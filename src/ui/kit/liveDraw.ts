import { useLayoutEffect, type DependencyList } from 'react';
import type { EvaluatedProject } from '../../document/index';
import { evaluatedAtPlayhead, useEditor } from './editorContext';

/**
 * Draws a part of a view straight into the elements React made for it, from the project
 * evaluated at the playhead: after each commit that changed `deps` (its elements are there
 * then), at every change of the project or the session after that, and at the end of each
 * gesture, without a React render. For what a drag changes at every step (the curve, the
 * ticks, the keys' places): React's render and commit of a part cost several times the
 * attributes it sets on this machine's browser, so a drag's step is drawn by setting those
 * attributes alone, as tldraw keeps what changes fast outside React (issue 16, defect 10).
 * React still makes the elements (how many, which, their handlers and classes); `draw` sets
 * what moves, and only where it differs from what the element has (setChanged), so a step
 * that leaves a part as it was writes nothing. `settled` is false during a gesture: what only
 * reads about the drag (a tooltip) may wait for its end.
 */
export function useLiveDraw(draw: (evaluated: EvaluatedProject, settled: boolean) => void, deps: DependencyList): void {
  const { store, session } = useEditor();
  useLayoutEffect(() => {
    let drawn: EvaluatedProject | null = null;
    const redraw = () => {
      const evaluated = evaluatedAtPlayhead(store, session);
      if (evaluated === drawn) return;
      drawn = evaluated;
      draw(evaluated, !store.inGesture);
    };
    const ended = () => {
      drawn = null;
      redraw();
    };
    redraw();
    const stops = [store.subscribe(redraw), session.subscribe(redraw), store.subscribeGestureEnds(ended)];
    return () => stops.forEach((stop) => stop());
    // `draw` is made in the render that made `deps`: it is the one to use until they change
  }, [store, session, ...deps]);
}

/** Sets an attribute unless the element already has that value (a mutation costs even when it changes nothing). */
export function setChanged(element: Element | null, name: string, value: string): void {
  if (element && element.getAttribute(name) !== value) element.setAttribute(name, value);
}

/** Sets an element's text unless it already reads so (in its text node, when it has one: no child replaced). */
export function setTextChanged(node: Node | null, text: string): void {
  if (!node || node.textContent === text) return;
  const only = node.firstChild;
  if (only && only === node.lastChild && only.nodeType === Node.TEXT_NODE) (only as Text).data = text;
  else node.textContent = text;
}
