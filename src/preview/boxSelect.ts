import type { PreviewScene } from './scene';

/** A rectangle on the canvas, in px from its top left. */
export interface CanvasRect { readonly left: number; readonly top: number; readonly right: number; readonly bottom: number }

/** Drags shorter than this (px) are clicks, longer ones boxes: the layers' click pickers ignore them. */
export const CLICK_SLOP_PX = 4;

/**
 * Blender's box select in the preview: B arms it (while `armed()` allows, outside text
 * fields), the next drag on the canvas draws a dashed box (orbiting paused) and hands it to
 * `onBox` on release, with whether Shift was held (add to the selection). B is heard only
 * while `hasKeyboard()` (the editor clicked last, of several on a page). Returns its removal.
 */
export function boxSelect(scene: PreviewScene, allowed: () => boolean, onBox: (rect: CanvasRect, additive: boolean) => void,
  hasKeyboard: () => boolean = () => true): (() => void) & { arm(): void; disarm(): void } {
  const canvas = scene.renderer.domElement;
  let armed = false;
  let box: { x0: number; y0: number; element: HTMLDivElement } | null = null;
  const local = (event: PointerEvent) => {
    const r = canvas.getBoundingClientRect();
    return [event.clientX - r.left, event.clientY - r.top] as const;
  };
  const disarm = () => {
    armed = false;
    canvas.style.cursor = '';
  };
  const onKey = (event: KeyboardEvent) => {
    if (event.key === 'Escape' && armed && !box) { disarm(); return; }
    // the focused control itself, also inside a shadow root (where event.target is the host)
    const target = (event.composedPath()[0] ?? event.target) as HTMLElement | null;
    if (event.key.toLowerCase() !== 'b' || event.ctrlKey || event.metaKey || event.altKey || !allowed() || !hasKeyboard()) return;
    if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')) return;
    armed = true;
    canvas.style.cursor = 'crosshair';
  };
  const onMove = (event: PointerEvent) => {
    if (!box) return;
    const [x, y] = local(event);
    Object.assign(box.element.style, {
      left: `${Math.min(x, box.x0)}px`, top: `${Math.min(y, box.y0)}px`, width: `${Math.abs(x - box.x0)}px`, height: `${Math.abs(y - box.y0)}px`,
    });
  };
  const onDown = (event: PointerEvent) => {
    if (!armed || event.button !== 0 || !allowed()) return;
    const [x0, y0] = local(event);
    const element = document.createElement('div');
    element.className = 'box-select';
    element.dataset.testid = 'box-select';
    Object.assign(element.style, { position: 'absolute', left: `${x0}px`, top: `${y0}px`, width: '0px', height: '0px', pointerEvents: 'none' });
    canvas.parentElement?.append(element);
    box = { x0, y0, element };
    scene.setOrbitEnabled(false);
    canvas.setPointerCapture(event.pointerId);
  };
  const onUp = (event: PointerEvent) => {
    if (!box) return;
    const [x, y] = local(event);
    const rect = { left: Math.min(x, box.x0), right: Math.max(x, box.x0), top: Math.min(y, box.y0), bottom: Math.max(y, box.y0) };
    box.element.remove();
    box = null;
    disarm();
    scene.setOrbitEnabled(true);
    if (rect.right - rect.left > CLICK_SLOP_PX || rect.bottom - rect.top > CLICK_SLOP_PX) onBox(rect, event.shiftKey);
  };
  window.addEventListener('keydown', onKey);
  canvas.addEventListener('pointerdown', onDown);
  canvas.addEventListener('pointermove', onMove);
  canvas.addEventListener('pointerup', onUp);
  const remove = () => {
    window.removeEventListener('keydown', onKey);
    canvas.removeEventListener('pointerdown', onDown);
    canvas.removeEventListener('pointermove', onMove);
    canvas.removeEventListener('pointerup', onUp);
    box?.element.remove();
  };
  // a tool that is a box from the start (no B first) arms it itself
  return Object.assign(remove, { arm: () => { armed = true; canvas.style.cursor = 'crosshair'; }, disarm });
}

/** Whether a pointer press and release were a click (moved at most CLICK_SLOP_PX). */
export function wasClick(start: { x: number; y: number } | null, event: PointerEvent): boolean {
  return start !== null && Math.hypot(event.clientX - start.x, event.clientY - start.y) <= CLICK_SLOP_PX;
}
