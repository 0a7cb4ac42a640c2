import type { ComponentType, PointerEvent } from 'react';
import type { ViewAxes, ViewTransform } from './orthoView';

/** What an overlay gets from the 2D view it is drawn in. */
export interface OrthoOverlayProps {
  readonly view: ViewTransform;
  readonly axes: ViewAxes;
  /** The two world coordinates the view shows, under the pointer. */
  toWorld(event: PointerEvent): [number, number];
  /** Starts a drag in this view (pointer captured, Escape cancels); see useGestureDrag. */
  startDrag(event: PointerEvent, label: string, onMove: (event: PointerEvent) => void): void;
}

/** Marks a family draws in another family's orthographic views (the camera's target in the path's Top and Front). */
export interface OrthoOverlay {
  readonly id: string;
  readonly component: ComponentType<OrthoOverlayProps>;
  /** A line for the legend under the views, or null when the overlay shows nothing now. */
  readonly legend?: ComponentType;
}
