import * as THREE from 'three';
import type { CameraAxes } from '../../document/index';
import type { CameraPath } from '../../engine/index';

const TRIAD_LENGTH = 0.45;
/** The shot's frame, 16:9 as the exported camera's. */
export const SHOT_ASPECT = 16 / 9;
const FRUSTUM_FAR = 1.6;

/**
 * The camera flying the path, as the overview shows it and as it sees: a three.js camera
 * placed by the engine's pose (its world matrix, as gluLookAt builds it), a small frustum
 * drawn where it is, its target, the target's path, and its own axes at equal times as
 * triads (red: right, green: up, blue: where it looks), the pose that is exported with
 * banking and target, so a flip or a roll shows at a glance. A second
 * renderer draws the view through the camera into its own canvas.
 */
export class CameraRig {
  /** What the shot is rendered with. */
  readonly shotCamera = new THREE.PerspectiveCamera(50, 16 / 9, 0.05, 400);
  private readonly frustumCamera = new THREE.PerspectiveCamera(50, 16 / 9, 0.15, FRUSTUM_FAR);
  private readonly frustum: THREE.CameraHelper;
  private readonly triads: THREE.LineSegments;
  private readonly target: THREE.Mesh;
  private readonly targetLine: THREE.Line;
  /** From the camera to what it looks at, in the overview. */
  private readonly sight: THREE.Line;
  private readonly group = new THREE.Group();
  private shotSize: [number, number] = [0, 0];
  private path: CameraPath | null = null;
  private shotRenderer: THREE.WebGLRenderer | null = null;
  private readonly pose = new Float64Array(16);
  private readonly at = new Float64Array(3);
  private readonly matrix = new THREE.Matrix4();

  constructor(scene: THREE.Scene) {
    this.frustum = new THREE.CameraHelper(this.frustumCamera);
    this.triads = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ vertexColors: true }));
    this.target = new THREE.Mesh(new THREE.OctahedronGeometry(0.18), new THREE.MeshStandardMaterial({ color: 0x5ec8ff, emissive: 0x0b3a55 }));
    this.targetLine = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineDashedMaterial({ color: 0x5ec8ff, dashSize: 0.25, gapSize: 0.15 }));
    this.sight = new THREE.Line(new THREE.BufferGeometry().setAttribute('position', new THREE.BufferAttribute(new Float32Array(6), 3)),
      new THREE.LineBasicMaterial({ color: 0x5ec8ff, transparent: true, opacity: 0.6 }));
    this.sight.frustumCulled = false;
    this.frustumCamera.matrixAutoUpdate = false;
    this.shotCamera.matrixAutoUpdate = false;
    this.group.add(this.frustum, this.triads, this.target, this.targetLine, this.sight);
    this.group.visible = false;
    scene.add(this.group);
  }

  /** The view through the camera goes to `canvas` (null: no shot view). */
  attachShotCanvas(canvas: HTMLCanvasElement | null): void {
    this.shotRenderer?.dispose();
    this.shotRenderer = canvas ? new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true }) : null;
    this.shotRenderer?.setPixelRatio(Math.min(2, globalThis.devicePixelRatio ?? 1));
  }

  /** The shot's canvas size; the picture is letterboxed to SHOT_ASPECT inside it, the frame that is exported. */
  resizeShot(width: number, height: number): void {
    if (!this.shotRenderer || width <= 0 || height <= 0) return;
    this.shotRenderer.setSize(width, height, false);
    this.shotSize = [width, height];
    this.shotCamera.aspect = this.frustumCamera.aspect = SHOT_ASPECT;
    this.shotCamera.updateProjectionMatrix();
    this.frustumCamera.updateProjectionMatrix();
  }

  /**
   * Shows the camera path (or hides the rig with null): its axes as triads, the target
   * path as a dashed line through `targetPoints` (flat, stride 3) when it has one.
   */
  setPath(path: CameraPath | null, fovDeg: number, axes: CameraAxes | null, targetPoints: Float64Array | null, scale = 1): void {
    this.path = path;
    this.group.visible = path !== null;
    this.shotCamera.fov = this.frustumCamera.fov = fovDeg;
    this.frustumCamera.far = FRUSTUM_FAR * scale;
    this.frustumCamera.near = 0.1 * scale;
    this.shotCamera.updateProjectionMatrix();
    this.frustumCamera.updateProjectionMatrix();
    this.frustum.update();
    const triadLength = TRIAD_LENGTH * scale;

    const triads = this.triads.geometry;
    if (axes) {
      const count = axes.positions.length / 3;
      const positions = new Float32Array(count * 18), colours = new Float32Array(count * 18);
      const lines: [Float64Array, readonly number[]][] = [[axes.rights, [1, 0.3, 0.3]], [axes.ups, [0.3, 1, 0.4]], [axes.views, [0.45, 0.75, 1]]];
      for (let i = 0; i < count; i++) {
        lines.forEach(([axis, colour], k) => {
          const o = (i * 6 + k * 2) * 3;
          for (let d = 0; d < 3; d++) {
            positions[o + d] = axes.positions[i * 3 + d]!;
            positions[o + 3 + d] = axes.positions[i * 3 + d]! + triadLength * axis[i * 3 + d]!;
          }
          colours.set(colour, o);
          colours.set(colour, o + 3);
        });
      }
      triads.setAttribute('position', new THREE.BufferAttribute(positions, 3));
      triads.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    } else {
      triads.setAttribute('position', new THREE.BufferAttribute(new Float32Array(0), 3));
    }
    triads.computeBoundingSphere();

    const line = this.targetLine.geometry;
    line.setAttribute('position', new THREE.BufferAttribute(targetPoints ? Float32Array.from(targetPoints) : new Float32Array(0), 3));
    line.computeBoundingSphere();
    this.targetLine.computeLineDistances();
    this.targetLine.visible = targetPoints !== null;
  }

  /** Places the camera, its frustum and its target at timeSec. */
  setTime(timeSec: number): void {
    const path = this.path;
    if (!path) return;
    const t = Math.min(path.durationSec, Math.max(0, timeSec));
    path.poseAt(t, this.pose);
    this.matrix.fromArray(this.pose);
    for (const camera of [this.shotCamera, this.frustumCamera]) {
      camera.matrix.copy(this.matrix);
      camera.matrixWorld.copy(this.matrix);
      camera.matrixWorldInverse.copy(this.matrix).invert();
    }
    this.frustum.update();
    path.targetAt(t, this.at);
    this.target.position.set(this.at[0]!, this.at[1]!, this.at[2]!);
    const sight = this.sight.geometry.getAttribute('position') as THREE.BufferAttribute;
    sight.setXYZ(0, this.pose[12]!, this.pose[13]!, this.pose[14]!);
    sight.setXYZ(1, this.at[0]!, this.at[1]!, this.at[2]!);
    sight.needsUpdate = true;
  }

  /** Draws the view through the camera, with the rig itself and `hidden` (the plane at the camera) out of the picture. */
  renderShot(scene: THREE.Scene, hidden: THREE.Object3D[]): void {
    const renderer = this.shotRenderer;
    if (!renderer || !this.path) return;
    // the rig's own marks stay out of its picture
    const out = [...hidden, this.frustum, this.triads, this.target, this.targetLine, this.sight];
    const wasVisible = out.map((o) => o.visible);
    out.forEach((o) => (o.visible = false));
    // letterbox: black bars round a SHOT_ASPECT picture
    const [width, height] = this.shotSize;
    const w = Math.min(width, height * SHOT_ASPECT), h = w / SHOT_ASPECT;
    renderer.setScissorTest(false);
    renderer.setClearColor(0x000000, 1);
    renderer.clear();
    renderer.setViewport((width - w) / 2, (height - h) / 2, w, h);
    renderer.setScissor((width - w) / 2, (height - h) / 2, w, h);
    renderer.setScissorTest(true);
    renderer.render(scene, this.shotCamera);
    renderer.setScissorTest(false);
    out.forEach((o, i) => (o.visible = wasVisible[i]!));
  }

  dispose(): void {
    this.shotRenderer?.dispose();
    this.frustum.dispose();
  }
}
