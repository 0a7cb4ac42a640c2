import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import { FullScreenQuad } from 'three/examples/jsm/postprocessing/Pass.js';

/** Where the overview looks from: orbiting in perspective, or straight down an axis in orthographic projection. */
export type ViewPreset = 'perspective' | 'top' | 'front' | 'side';

export const PREVIEW_COLORS = {
  background: 0x1a1d24,
  ground: 0x2b2f37,
  path: 0x7fb2ff,
  key: 0xe8e8e8,
  selected: 0xffa94d,
  object: 0xff6b6b,
  frames: 0xb7e07a,
};

const PRESET_DIRECTIONS: Record<Exclude<ViewPreset, 'perspective'>, THREE.Vector3> = {
  top: new THREE.Vector3(0, 1, 0),
  front: new THREE.Vector3(0, 0, 1),
  side: new THREE.Vector3(1, 0, 0),
};

export interface GizmoHandlers<T> {
  onStart(): void;
  onChange(value: T): void;
  onEnd(): void;
}

/**
 * The 3D preview's stage: the renderer, the overview's perspective and orthographic
 * cameras with orbit controls, lights, grid and ground. Layers add what they
 * show; the scene knows no family. Renders only when asked.
 */
export class PreviewScene {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  private readonly perspective = new THREE.PerspectiveCamera(45, 1, 0.05, 500);
  private readonly orthographic = new THREE.OrthographicCamera(-10, 10, 10, -10, -500, 500);
  private activeCamera: THREE.PerspectiveCamera | THREE.OrthographicCamera = this.perspective;
  private preset: ViewPreset = 'perspective';
  private readonly controls: OrbitControls;
  private aspect = 1;
  private readonly gizmos = new Set<TransformControls>();
  private readonly afterRender = new Set<() => void>();
  private readonly pixelRatio = Math.min(2, globalThis.devicePixelRatio ?? 1);
  /**
   * WebGL drawn by the CPU here (SwiftShader, llvmpipe), where a frame costs what its pixels
   * do: the canvas is made without multisampling, a still view is multisampled through a
   * render target (the same picture as a GPU's), and a view in motion is drawn straight, at
   * half the resolution each way (setMoving).
   */
  private readonly software = softwareWebGl();
  private still: { target: THREE.WebGLRenderTarget; quad: FullScreenQuad } | null = null;
  private readonly moving = new Set<string>();
  private orbitSettle = 0;

  constructor(canvas: HTMLCanvasElement) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !this.software, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(this.pixelRatio);
    this.scene.background = new THREE.Color(PREVIEW_COLORS.background);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x303040, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(4, 10, 6);
    this.scene.add(sun);
    this.scene.add(new THREE.GridHelper(40, 40, 0x5d6370, 0x3e434e), new THREE.AxesHelper(1.5), makeGround());
    this.perspective.position.set(7, 9, 12);
    this.controls = new OrbitControls(this.perspective, canvas);
    this.controls.enableDamping = false;
    this.controls.minDistance = 0.5;
    this.controls.addEventListener('change', () => this.render());
    // an orbit (a drag, a burst of wheel steps) is motion until it has rested a moment (only a software WebGL draws motion apart)
    if (this.software) {
      this.controls.addEventListener('start', () => { clearTimeout(this.orbitSettle); this.setMoving('orbit', true); });
      this.controls.addEventListener('end', () => {
        clearTimeout(this.orbitSettle);
        this.orbitSettle = window.setTimeout(() => { if (this.setMoving('orbit', false)) this.render(); }, ORBIT_SETTLE_MS);
      });
    }
  }

  get camera(): THREE.Camera {
    return this.activeCamera;
  }

  /** Calls `draw` after every render of the overview (a second view: the shot); returns its removal. */
  onRender(draw: () => void): () => void {
    this.afterRender.add(draw);
    return () => this.afterRender.delete(draw);
  }

  /**
   * Points the overview at `box`: from above and to the side, or down its axis in a preset.
   * The distances scale with the box, so any path the project allows (to 1e6) fits.
   */
  frame(box: THREE.Box3): void {
    if (box.isEmpty()) return;
    const center = box.getCenter(new THREE.Vector3());
    const radius = Math.max(2, box.getSize(new THREE.Vector3()).length() / 2);
    // far enough to hold the whole box, near enough for depth precision
    this.perspective.near = Math.max(0.05, radius / 2000);
    this.perspective.far = Math.max(500, radius * 40);
    this.perspective.updateProjectionMatrix();
    this.controls.maxDistance = Math.max(150, radius * 20);
    if (this.preset === 'perspective') {
      const direction = new THREE.Vector3(0.45, 0.55, 0.7).normalize();
      // 45 degrees of view hold a sphere of the radius from 2.4 radii: a little more, so nothing touches the edge
      this.perspective.position.copy(center).addScaledVector(direction, radius * 3);
    } else {
      const half = radius * 1.2;
      this.orthographic.left = -half * this.aspect;
      this.orthographic.right = half * this.aspect;
      this.orthographic.top = half;
      this.orthographic.bottom = -half;
      this.orthographic.near = -radius * 20;
      this.orthographic.far = radius * 20;
      this.orthographic.zoom = 1;
      this.orthographic.updateProjectionMatrix();
      this.orthographic.position.copy(center).addScaledVector(PRESET_DIRECTIONS[this.preset], radius * 4);
      if (this.preset === 'top') this.orthographic.up.set(0, 0, -1);
      else this.orthographic.up.set(0, 1, 0);
    }
    this.controls.target.copy(center);
    this.controls.update();
    this.render();
  }

  /**
   * Perspective (orbit freely) or an orthographic view down an axis: top (looking down -y),
   * front (down -z) or side (down -x); in those the overview pans and zooms but does not turn.
   */
  setViewPreset(preset: ViewPreset, box: THREE.Box3): void {
    this.preset = preset;
    this.activeCamera = preset === 'perspective' ? this.perspective : this.orthographic;
    this.controls.object = this.activeCamera;
    this.controls.enableRotate = preset === 'perspective';
    for (const gizmo of this.gizmos) gizmo.camera = this.activeCamera;
    this.frame(box);
  }

  /**
   * A TransformControls gizmo that pauses orbiting while it is dragged and reports the
   * drag to whatever handlers are current: its start, each change (as `read` gives it) and
   * its end. Added to the scene by attach, taken away by detach.
   */
  makeGizmo<T>(mode: 'rotate' | 'translate', handlers: () => GizmoHandlers<T> | null, read: () => T): TransformControls {
    const gizmo = new TransformControls(this.activeCamera, this.renderer.domElement);
    gizmo.setMode(mode);
    gizmo.size = 0.8;
    gizmo.addEventListener('dragging-changed', (event) => {
      this.controls.enabled = !event.value;
      if (event.value) handlers()?.onStart();
      else handlers()?.onEnd();
    });
    gizmo.addEventListener('objectChange', () => handlers()?.onChange(read()));
    gizmo.addEventListener('change', () => this.render());
    this.gizmos.add(gizmo);
    return gizmo;
  }

  /** Pauses orbiting (while a layer's own drag, such as a box selection, has the pointer). */
  setOrbitEnabled(enabled: boolean): void {
    this.controls.enabled = enabled;
  }

  /** Where a world point lands on the canvas, in px from its top left. */
  toCanvasPx(x: number, y: number, z: number, out: THREE.Vector3 = new THREE.Vector3()): THREE.Vector3 {
    out.set(x, y, z).project(this.activeCamera);
    const canvas = this.renderer.domElement;
    return out.set(((out.x + 1) / 2) * canvas.clientWidth, ((1 - out.y) / 2) * canvas.clientHeight, out.z);
  }

  /** The ray under a pointer at (clientX, clientY) through the overview's camera. */
  pointerRay(clientX: number, clientY: number): THREE.Raycaster {
    const box = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - box.left) / box.width) * 2 - 1, -((clientY - box.top) / box.height) * 2 + 1);
    const raycaster = new THREE.Raycaster();
    raycaster.setFromCamera(ndc, this.activeCamera);
    return raycaster;
  }

  showGizmo(gizmo: TransformControls, on: THREE.Object3D | null): void {
    if (on) {
      gizmo.attach(on);
      this.scene.add(gizmo.getHelper());
    } else {
      gizmo.detach();
      this.scene.remove(gizmo.getHelper());
    }
  }

  /** The gizmos' helpers: never part of the shot through the camera. */
  gizmoHelpers(): THREE.Object3D[] {
    return [...this.gizmos].map((g) => g.getHelper());
  }

  resize(width: number, height: number): void {
    if (width <= 0 || height <= 0) return;
    this.renderer.setSize(width, height, false);
    const aspect = width / height;
    this.orthographic.left *= aspect / this.aspect;
    this.orthographic.right *= aspect / this.aspect;
    this.orthographic.updateProjectionMatrix();
    this.aspect = aspect;
    this.perspective.aspect = aspect;
    this.perspective.updateProjectionMatrix();
    this.render();
  }

  /**
   * Whether the view changes every frame for `reason` (a drag, playback, an orbit). Only a
   * software WebGL draws differently in motion (see `software`): Blender's and Maya's lower
   * quality while navigating, here because a still frame costs 60-110 ms on SwiftShader and
   * one in motion 15-30. Returns whether the picture must be drawn again (the caller draws).
   */
  setMoving(reason: string, on: boolean): boolean {
    if (!this.software || this.moving.has(reason) === on) return false;
    const before = this.moving.size > 0;
    if (on) this.moving.add(reason);
    else this.moving.delete(reason);
    const now = this.moving.size > 0;
    if (before === now) return false;
    this.renderer.setPixelRatio(now ? this.pixelRatio / 2 : this.pixelRatio);
    return true;
  }

  render(): void {
    if (this.software && this.moving.size === 0) this.renderStill();
    else this.renderer.render(this.scene, this.activeCamera);
    for (const draw of this.afterRender) draw();
  }

  /** The view multisampled into a render target, then copied onto the canvas (a software WebGL's still frame). */
  private renderStill(): void {
    const size = this.renderer.getDrawingBufferSize(DRAWING_SIZE);
    let still = this.still;
    if (!still) {
      // sRGB in the target as on the canvas: the copy decodes and encodes again, the same 8 bits
      const target = new THREE.WebGLRenderTarget(size.x, size.y, { samples: 4, colorSpace: THREE.SRGBColorSpace });
      still = this.still = { target, quad: new FullScreenQuad(new THREE.MeshBasicMaterial({ map: target.texture, toneMapped: false, depthTest: false })) };
    } else if (still.target.width !== size.x || still.target.height !== size.y) {
      still.target.setSize(size.x, size.y);
    }
    const before = this.renderer.getRenderTarget();
    this.renderer.setRenderTarget(still.target);
    this.renderer.render(this.scene, this.activeCamera);
    this.renderer.setRenderTarget(before);
    still.quad.render(this.renderer);
  }

  dispose(): void {
    clearTimeout(this.orbitSettle);
    if (this.still) {
      this.still.target.dispose();
      this.still.quad.dispose();
      (this.still.quad.material as THREE.Material).dispose();
    }
    this.controls.dispose();
    for (const gizmo of this.gizmos) gizmo.dispose();
    this.renderer.dispose();
  }
}

/** How long an orbit rests before the view is drawn still again (a wheel turns in bursts of steps). */
const ORBIT_SETTLE_MS = 150;
const DRAWING_SIZE = new THREE.Vector2();

/** What draws a context's WebGL, as WEBGL_debug_renderer_info names it ('' where the browser does not say). */
export function webGlRendererName(gl: WebGLRenderingContext | WebGL2RenderingContext): string {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
}

let softwareHere: boolean | null = null;
/**
 * Whether WebGL here is drawn by the CPU (WEBGL_debug_renderer_info names SwiftShader,
 * llvmpipe or a software rasterizer): asked once, of a context of its own, since the
 * preview's multisampling is chosen when its context is made.
 */
export function softwareWebGl(): boolean {
  if (softwareHere !== null) return softwareHere;
  const gl = document.createElement('canvas').getContext('webgl2');
  softwareHere = gl !== null && /swiftshader|llvmpipe|software/i.test(webGlRendererName(gl));
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return softwareHere;
}

/**
 * A ground lighter than the sky, out to a far edge, so the shot through a camera has a
 * horizon to read roll by; drawn first and without depth, a backdrop that never hides a
 * path dipping just below y = 0.
 */
function makeGround(): THREE.Mesh {
  const ground = new THREE.Mesh(new THREE.CircleGeometry(150, 96), new THREE.MeshBasicMaterial({
    color: PREVIEW_COLORS.ground, side: THREE.DoubleSide, depthWrite: false,
  }));
  ground.rotation.x = -Math.PI / 2;
  ground.renderOrder = -1;
  return ground;
}
