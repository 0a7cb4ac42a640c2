import * as THREE from 'three';
import { evaluateProject, projectAt, type EditorSession, type EvaluatedProject, type ProjectStore, type SessionState } from '../document/index';
import type { ExtraView, LayerFactory, PreviewLayer } from './layer';
import { PreviewScene, type ViewPreset } from './scene';

/**
 * The preview as a whole: the scene and one layer from each factory, redrawn from the
 * project store and the session directly (outside React), the picture drawn once an
 * animation frame at most. Layers get update() when the project, the selection, the tool
 * or the view changed, setTime() when only the playhead moved.
 */
export class PreviewStage {
  readonly scene: PreviewScene;
  readonly layers: readonly PreviewLayer[];
  /** The second views the layers draw (the shot through the camera). */
  readonly extraViews: readonly ExtraView[];
  private shown: { evaluated: EvaluatedProject | null; state: SessionState | null; version: number } = { evaluated: null, state: null, version: -1 };
  private framed = false;
  private pending = 0;
  private readonly stops: (() => void)[];

  /** `framePoints` adds what families want in view beyond the layers' own bounds (flat xyz). */
  constructor(canvas: HTMLCanvasElement, factories: readonly LayerFactory[], private readonly store: ProjectStore,
    private readonly session: EditorSession, private readonly framePoints: () => ArrayLike<number>, hasKeyboard: () => boolean = () => true) {
    this.scene = new PreviewScene(canvas);
    const layers: PreviewLayer[] = [];
    const context = { scene: this.scene, store, session, hasKeyboard, hiddenInShot: () => layers.flatMap((l) => l.hiddenInShot?.() ?? []) };
    for (const make of factories) layers.push(make(context));
    this.layers = layers;
    this.extraViews = layers.flatMap((l) => (l.extraView ? [l.extraView] : []));
    const schedule = () => {
      if (!this.pending) this.pending = requestAnimationFrame(() => this.refresh());
    };
    // commits too: the end of a drag changes no project, but layers that waited for it redraw
    this.stops = [store.subscribe(schedule), store.subscribeCommits(schedule), session.subscribe(schedule)];
    this.refresh();
  }

  /** Brings every layer up to the project and the session now, and draws. */
  refresh(): void {
    this.pending = 0;
    // a drag or playback in progress is drawn as motion (PreviewScene.setMoving), and still again when it ends
    const moving = this.store.inGesture || this.session.getSnapshot().playback.playing;
    const redraw = this.scene.setMoving('edit', moving);
    const changed = this.sync() || redraw;
    // the first time there is something with an extent to see, the overview frames it
    if (!this.framed) {
      const box = this.bounds();
      if (!box.isEmpty() && box.getSize(new THREE.Vector3()).lengthSq() > 0) {
        this.framed = true;
        this.scene.frame(box);
        return;
      }
    }
    if (changed) this.scene.render();
  }

  /** Brings the layers up to the project and the session as they are now; false when nothing drawn changed. */
  private sync(): boolean {
    const state = this.session.getSnapshot();
    // animated paths and cameras are drawn as they are at the playhead
    const evaluated = evaluateProject(projectAt(this.store.project, Math.min(this.store.project.durationSec, Math.max(0, state.playback.timeSec))));
    const last = this.shown.state;
    const version = this.store.historyVersion;
    // a new selection, tool, view or history step is drawn whatever the layers say (the
    // first draw too); a new project only if a layer shows something of it that changed
    let changed = version !== this.shown.version || !last || last.selection !== state.selection || last.tool !== state.tool || last.view !== state.view;
    if (changed || evaluated !== this.shown.evaluated) {
      for (const layer of this.layers) if (layer.update(evaluated, state) !== false) changed = true;
    } else if (last!.playback.timeSec !== state.playback.timeSec) {
      for (const layer of this.layers) if (layer.setTime(state.playback.timeSec) !== false) changed = true;
    }
    this.shown = { evaluated, state, version };
    return changed;
  }

  private bounds(): THREE.Box3 {
    const box = new THREE.Box3();
    for (const layer of this.layers) layer.expandBounds?.(box);
    const extra = this.framePoints();
    for (let i = 0; i + 2 < extra.length; i += 3) box.expandByPoint(new THREE.Vector3(extra[i], extra[i + 1], extra[i + 2]));
    return box;
  }

  /** Frames the overview on everything the layers show (the project as it is now: a demo just opened). */
  frame(): void {
    this.sync();
    const box = this.bounds();
    if (!box.isEmpty()) this.framed = true;
    this.scene.frame(box);
  }

  setViewPreset(preset: ViewPreset): void {
    this.scene.setViewPreset(preset, this.bounds());
  }

  resize(widthPx: number, heightPx: number): void {
    this.scene.resize(widthPx, heightPx);
  }

  dispose(): void {
    for (const stop of this.stops) stop();
    cancelAnimationFrame(this.pending);
    for (const layer of this.layers) layer.dispose();
    this.scene.dispose();
  }
}
