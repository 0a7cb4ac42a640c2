import type { ComponentType } from 'react';
import type { EvaluatedProject, Project, Selection, TrackTarget } from '../../document/index';
import type { LayerFactory } from '../../preview/layer';
import type { EditorContextValue } from './editorContext';
import type { OrthoOverlay } from './orthoOverlay';

/** A panel a family shows: in the main column beside the preview, or as a tab of the bottom area. */
export interface PanelEntry {
  readonly id: string;
  readonly slot: 'main' | 'tab';
  /** The tab's title (may count what the panel holds). */
  title(project: Project): string;
  readonly component: ComponentType;
}

/** A key that does something in this family (pressed with no modifier, outside fields). */
export interface Shortcut {
  readonly key: string;
  readonly description: string;
  run(editor: EditorContextValue): void;
}

/**
 * One family of techniques, as the shell sees it: what it shows (panels, preview layers,
 * buttons in the preview's header, marks in the 2D views of other panels), what it selects,
 * its keys, and how it deletes what it selected. Adding a family is a folder under
 * techniques/ with an index.ts exporting one of these, and a line in registry.ts.
 */
export interface TechniqueFamily {
  readonly id: string;
  readonly label: string;
  readonly panels: readonly PanelEntry[];
  readonly previewLayers: readonly LayerFactory[];
  /** Buttons in the preview's header (gizmos, view toggles). */
  readonly previewTools?: ComponentType;
  /** A line over the preview's canvas (what a tool needs before it works). */
  readonly previewHint?: ComponentType;
  /** What its marks in the preview mean, for the preview's legend ("green dots: the plane on every frame"). */
  readonly previewLegend?: string | ((evaluated: EvaluatedProject) => string | null);
  /** Why the preview shows nothing of it moving, in words; null when it moves. */
  previewStatus?(evaluated: EvaluatedProject): string | null;
  /** Marks this family draws, and drags, in the orthographic 2D views (the path's Top and Front). */
  readonly viewOverlays?: readonly OrthoOverlay[];
  /** The selection parts it owns (`Selection.family` is this family's id). */
  readonly selectionParts: readonly string[];
  readonly shortcuts?: readonly Shortcut[];
  /** Deletes the selection (of this family); false when it did not (an end key that stays, a panel not on show). */
  deleteSelection?(editor: EditorContextValue, selection: Selection): boolean;
  /** Points the 2D views and the preview should include when they frame the project. */
  framePoints?(evaluated: EvaluatedProject): ArrayLike<number>;
  /** A keyed number of its records in words (the dope sheet's rows), or undefined when not its own. */
  fieldLabel?(project: Project, target: TrackTarget): string | undefined;
}
