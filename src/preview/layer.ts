import type * as THREE from 'three';
import type { EditorSession, EvaluatedProject, ProjectStore, SessionState } from '../document/index';
import type { PreviewScene } from './scene';

/** What a layer is given: the scene to draw in, and the stores its gizmos edit. */
export interface LayerContext {
  readonly scene: PreviewScene;
  readonly store: ProjectStore;
  readonly session: EditorSession;
  /** What every layer keeps out of the shot through the camera (see PreviewLayer.hiddenInShot). */
  hiddenInShot(): readonly THREE.Object3D[];
  /** Whether this editor has the keyboard: with several on a page, a key is for the one clicked last. */
  hasKeyboard(): boolean;
}

/**
 * A second view a layer draws into a canvas of its own, beside the overview (the shot
 * through the camera): shown while `shown(state)`, its message when it cannot draw.
 */
export interface ExtraView {
  readonly id: string;
  readonly label: string;
  shown(state: SessionState): boolean;
  attach(canvas: HTMLCanvasElement | null): void;
  resize(widthPx: number, heightPx: number): void;
  message(evaluated: EvaluatedProject): string | null;
}

/**
 * One family's part of the 3D preview: it adds its objects to the scene when made, redraws
 * them from the evaluated project and the session when either changes (update), places
 * what moves at a time (setTime), and takes everything away again (dispose).
 */
export interface PreviewLayer {
  /**
   * Redraws from the project and the session; returns false when nothing it shows changed
   * (the stage then leaves the picture as it is when no layer changed: a software-rendered
   * preview costs tens of ms a draw, and a dope-sheet drag of tracks no layer shows must
   * not pay it every step).
   */
  update(evaluated: EvaluatedProject, state: SessionState): void | false;
  /** Places what moves at the playhead; false when nothing it shows moves with time (then playback redraws nothing for it). */
  setTime(timeSec: number): void | false;
  /** Grows `box` by what this layer shows, for Frame. */
  expandBounds?(box: THREE.Box3): void;
  /** What must not be seen through the camera flying the path (it rides there). */
  hiddenInShot?(): readonly THREE.Object3D[];
  readonly extraView?: ExtraView;
  dispose(): void;
}

export type LayerFactory = (context: LayerContext) => PreviewLayer;
