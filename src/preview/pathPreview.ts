import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import type { CameraPath, Curve, PathMotion, Vec3Like } from '../engine/index';
import { CameraRig, type CameraAxes } from './cameraRig';

/** Where the overview looks from: orbiting in perspective, or straight down an axis in orthographic projection. */
export type ViewPreset = 'perspective' | 'top' | 'front' | 'side';

const PATH_SAMPLES = 512;
const MAX_DOTS = 2000;
const COLORS = {
  background: 0x1a1d24,
  ground: 0x2b2f37,
  path: 0x7fb2ff,
  key: 0xe8e8e8,
  selected: 0xffa94d,
  object: 0xff6b6b,
  frames: 0xb7e07a,
};

/**
 * The 3D preview of a path and the object travelling it: the curve as a line, its key
 * points, a dot at the object's position on every frame (their spacing is the speed
 * control made visible) and the object itself, a small plane, facing along the path or
 * turned by the orientation keys, with a rotation gizmo to key it. Time is passed in
 * (setTime), so a test can put it at any frame. Renders only when asked.
 */
export class PathPreview {
  readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly perspective = new THREE.PerspectiveCamera(45, 1, 0.05, 500);
  private readonly orthographic = new THREE.OrthographicCamera(-10, 10, 10, -10, -500, 500);
  private camera: THREE.PerspectiveCamera | THREE.OrthographicCamera = this.perspective;
  private preset: ViewPreset = 'perspective';
  private readonly controls: OrbitControls;
  /** The camera flying the path: its frustum, frames and shot. */
  readonly rig: CameraRig;
  private moveGizmo: TransformControls | null = null;
  private readonly moveTarget = new THREE.Object3D();
  private moveHandlers: { onStart(): void; onChange(p: Float64Array): void; onEnd(): void } | null = null;
  private aspect = 1;
  private planeShown = true;
  private readonly pathLine: THREE.Line;
  private readonly keyGroup = new THREE.Group();
  private frameDots: THREE.InstancedMesh;
  private readonly dotGeometry = new THREE.SphereGeometry(0.045, 8, 6);
  private readonly dotMaterial = new THREE.MeshBasicMaterial({ color: COLORS.frames });
  private readonly object: THREE.Group;
  private readonly keyGeometry = new THREE.SphereGeometry(0.12, 16, 12);
  private readonly keyMaterial = new THREE.MeshStandardMaterial({ color: COLORS.key });
  private readonly selectedMaterial = new THREE.MeshStandardMaterial({ color: COLORS.selected, emissive: 0x442200 });
  private curve: Curve | null = null;
  private motion: PathMotion | null = null;
  private readonly position = new Float64Array(3);
  private readonly tangent = new Float64Array(3);
  private readonly bounds = new THREE.Box3();
  private framed = false;
  private gizmo: TransformControls | null = null;
  private gizmoHandlers: { onStart(): void; onChange(q: Float64Array): void; onEnd(): void } | null = null;

  constructor(canvas: HTMLCanvasElement) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(2, globalThis.devicePixelRatio ?? 1));
    this.scene.background = new THREE.Color(COLORS.background);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x303040, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(4, 10, 6);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(40, 40, 0x5d6370, 0x3e434e);
    this.scene.add(grid, new THREE.AxesHelper(1.5), makeScenery());
    this.rig = new CameraRig(this.scene);
    this.scene.add(this.moveTarget);

    this.pathLine = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: COLORS.path }));
    this.frameDots = new THREE.InstancedMesh(this.dotGeometry, this.dotMaterial, 0);
    this.object = makePlane();
    this.scene.add(this.pathLine, this.keyGroup, this.frameDots, this.object);

    this.perspective.position.set(7, 9, 12);
    this.controls = new OrbitControls(this.perspective, canvas);
    this.controls.enableDamping = false;
    this.controls.minDistance = 0.5;
    this.controls.maxDistance = 150;
    this.controls.addEventListener('change', () => this.render());
  }

  /** Shows `curve` (or nothing, when the path cannot be built) and its key points. */
  setPath(curve: Curve | null, keys: ReadonlyArray<Vec3Like>, selected: number | null): void {
    this.curve = curve;
    const geometry = this.pathLine.geometry;
    if (curve) {
      const us = new Float64Array(PATH_SAMPLES + 1).map((_, i) => i / PATH_SAMPLES);
      const points = curve.pointsInto(us, new Float64Array(us.length * 3));
      geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(points), 3));
    } else {
      geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(0), 3));
    }
    geometry.computeBoundingSphere();

    this.keyGroup.clear();
    this.bounds.makeEmpty();
    keys.forEach((p, i) => {
      const mesh = new THREE.Mesh(this.keyGeometry, i === selected ? this.selectedMaterial : this.keyMaterial);
      mesh.position.set(p[0]!, p[1]!, p[2]!);
      if (i === selected) mesh.scale.setScalar(1.4);
      this.keyGroup.add(mesh);
      this.bounds.expandByPoint(mesh.position);
    });
    if (!this.framed && keys.length > 1) {
      this.frameAll();
      this.framed = true;
    }
  }

  /** Sets the speed control; the dots mark the object's position at every frame. */
  setMotion(motion: PathMotion | null, fps: number): void {
    this.motion = motion;
    // one dot a frame, up to MAX_DOTS (a long shot at a high rate is drawn every few frames)
    const frames = motion ? Math.min(MAX_DOTS, Math.max(1, Math.round(motion.durationSec * fps))) : -1;
    const dt = motion ? motion.durationSec / frames : 0;
    this.scene.remove(this.frameDots);
    this.frameDots.dispose();
    this.frameDots = new THREE.InstancedMesh(this.dotGeometry, this.dotMaterial, frames + 1);
    const place = new THREE.Matrix4();
    for (let f = 0; f <= frames; f++) {
      motion!.positionAt(Math.min(motion!.durationSec, f * dt), this.position);
      place.makeTranslation(this.position[0]!, this.position[1]!, this.position[2]!);
      this.frameDots.setMatrixAt(f, place);
    }
    this.frameDots.instanceMatrix.needsUpdate = true;
    this.scene.add(this.frameDots);
  }

  /**
   * Puts the object where the motion has it at `timeSec`: turned by `orientation` (a unit
   * quaternion [x, y, z, w], nose along local +z) when given, else facing along the path.
   */
  setTime(timeSec: number, orientation: ArrayLike<number> | null = null): void {
    const motion = this.motion, curve = this.curve;
    this.object.visible = this.planeShown && motion !== null && curve !== null;
    if (!motion || !curve) return;
    const t = Math.min(motion.durationSec, Math.max(0, timeSec));
    const u = motion.parameterAt(t);
    curve.point(u, this.position);
    this.object.position.set(this.position[0]!, this.position[1]!, this.position[2]!);
    this.rig.setTime(t);
    if (orientation) {
      this.object.quaternion.set(orientation[0]!, orientation[1]!, orientation[2]!, orientation[3]!);
      return;
    }
    curve.derivative(u, this.tangent);
    const speed = Math.hypot(this.tangent[0]!, this.tangent[1]!, this.tangent[2]!);
    if (speed > 1e-12) {
      this.object.lookAt(
        this.position[0]! + this.tangent[0]! / speed,
        this.position[1]! + this.tangent[1]! / speed,
        this.position[2]! + this.tangent[2]! / speed,
      );
    }
  }

  /**
   * Shows a rotation gizmo (three.js TransformControls) on the object, or hides it with
   * null. Dragging it reports the object's new orientation; orbiting pauses meanwhile.
   */
  setRotationGizmo(handlers: { onStart(): void; onChange(q: Float64Array): void; onEnd(): void } | null): void {
    this.gizmoHandlers = handlers;
    if (!handlers) {
      if (this.gizmo) {
        this.gizmo.detach();
        this.scene.remove(this.gizmo.getHelper());
      }
      return;
    }
    if (!this.gizmo) {
      const q = this.object.quaternion;
      const gizmo = this.makeGizmo('rotate', () => this.gizmoHandlers, () => Float64Array.of(q.x, q.y, q.z, q.w));
      gizmo.setSpace('local');
      this.gizmo = gizmo;
    }
    this.gizmo.attach(this.object);
    this.scene.add(this.gizmo.getHelper());
  }

  /** Points the overview at the key points: from above and to the side, or down its axis in a preset. */
  frameAll(): void {
    if (this.bounds.isEmpty()) return;
    const center = this.bounds.getCenter(new THREE.Vector3());
    const radius = Math.max(2, this.bounds.getSize(new THREE.Vector3()).length() / 2);
    if (this.preset === 'perspective') {
      const direction = new THREE.Vector3(0.45, 0.55, 0.7).normalize();
      this.perspective.position.copy(center).addScaledVector(direction, radius * 2.6);
    } else {
      const half = radius * 1.2;
      this.orthographic.left = -half * this.aspect;
      this.orthographic.right = half * this.aspect;
      this.orthographic.top = half;
      this.orthographic.bottom = -half;
      this.orthographic.zoom = 1;
      this.orthographic.updateProjectionMatrix();
      const along = PRESET_DIRECTIONS[this.preset];
      this.orthographic.position.copy(center).addScaledVector(along, radius * 4);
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
  setViewPreset(preset: ViewPreset): void {
    this.preset = preset;
    this.camera = preset === 'perspective' ? this.perspective : this.orthographic;
    this.controls.object = this.camera;
    this.controls.enableRotate = preset === 'perspective';
    for (const gizmo of [this.gizmo, this.moveGizmo]) if (gizmo) gizmo.camera = this.camera;
    this.frameAll();
  }

  /**
   * Shows a move gizmo (three.js TransformControls, translate) at `position`, the selected
   * path key, or hides it with null; dragging reports the new position.
   */
  setMoveGizmo(position: ArrayLike<number> | null, handlers: { onStart(): void; onChange(p: Float64Array): void; onEnd(): void } | null): void {
    this.moveHandlers = handlers;
    if (!position || !handlers) {
      if (this.moveGizmo) {
        this.moveGizmo.detach();
        this.scene.remove(this.moveGizmo.getHelper());
      }
      return;
    }
    if (!this.moveGizmo) {
      const p = this.moveTarget.position;
      const gizmo = this.makeGizmo('translate', () => this.moveHandlers, () => Float64Array.of(p.x, p.y, p.z));
      this.moveGizmo = gizmo;
    }
    if (!this.moveGizmo.dragging) this.moveTarget.position.set(position[0]!, position[1]!, position[2]!);
    this.moveGizmo.attach(this.moveTarget);
    this.scene.add(this.moveGizmo.getHelper());
  }

  /**
   * A TransformControls gizmo that pauses orbiting while it is dragged and reports the
   * drag to whatever handlers are current: its start, each change (as `read` gives it) and
   * its end.
   */
  private makeGizmo(
    mode: 'rotate' | 'translate',
    handlers: () => { onStart(): void; onChange(value: Float64Array): void; onEnd(): void } | null,
    read: () => Float64Array,
  ): TransformControls {
    const gizmo = new TransformControls(this.camera, this.renderer.domElement);
    gizmo.setMode(mode);
    gizmo.size = 0.8;
    gizmo.addEventListener('dragging-changed', (event) => {
      this.controls.enabled = !event.value;
      if (event.value) handlers()?.onStart();
      else handlers()?.onEnd();
    });
    gizmo.addEventListener('objectChange', () => handlers()?.onChange(read()));
    gizmo.addEventListener('change', () => this.render());
    return gizmo;
  }

  /** The camera flying the path, with its frames (see CameraRig.setPath); null hides it. */
  setCameraPath(path: CameraPath | null, fovDeg: number, axes: CameraAxes | null, targetPoints: Float64Array | null): void {
    // the frustum and triads are drawn at a size that reads at the scene's scale
    const size = this.bounds.isEmpty() ? 10 : this.bounds.getSize(new THREE.Vector3()).length();
    this.rig.setPath(path, fovDeg, axes, targetPoints, Math.max(1, size / 12));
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

  /** Draws the overview, and the view through the path camera when it has a canvas. */
  render(): void {
    this.renderer.render(this.scene, this.camera);
    // the camera rides the path: its own dots, keys and the plane would fill its view
    const hidden: THREE.Object3D[] = [this.object, this.frameDots, this.keyGroup];
    for (const gizmo of [this.gizmo, this.moveGizmo]) if (gizmo) hidden.push(gizmo.getHelper());
    this.rig.renderShot(this.scene, hidden);
  }

  /**
   * With the camera flying the path, the plane (which flies the same path) steps aside in
   * the overview, so the camera's frustum and frames are what is seen there.
   */
  setPlaneShown(shown: boolean): void {
    this.planeShown = shown;
    this.object.visible = shown && this.motion !== null && this.curve !== null;
  }

  dispose(): void {
    this.controls.dispose();
    this.gizmo?.dispose();
    this.moveGizmo?.dispose();
    this.rig.dispose();
    this.renderer.dispose();
    this.keyGeometry.dispose();
    this.dotGeometry.dispose();
    this.frameDots.dispose();
  }
}

/**
 * A small plane made of primitives, nose along local +z, up along +y (the canopy and the
 * fin), right wing along -x: its heading, pitch and bank can all be read at a glance,
 * which an arrow's roll cannot.
 */
function makePlane(): THREE.Group {
  const group = new THREE.Group();
  const body = new THREE.MeshStandardMaterial({ color: COLORS.object, emissive: 0x330000 });
  const wing = new THREE.MeshStandardMaterial({ color: 0xf2f2f2 });
  const fin = new THREE.MeshStandardMaterial({ color: 0xffd166 });
  const fuselage = new THREE.Mesh(new THREE.CylinderGeometry(0.07, 0.05, 0.7, 14), body);
  fuselage.rotation.x = Math.PI / 2;
  const nose = new THREE.Mesh(new THREE.ConeGeometry(0.07, 0.18, 14), body);
  nose.rotation.x = Math.PI / 2;
  nose.position.z = 0.44;
  const wings = new THREE.Mesh(new THREE.BoxGeometry(0.9, 0.025, 0.16), wing);
  wings.position.z = 0.06;
  const tailplane = new THREE.Mesh(new THREE.BoxGeometry(0.34, 0.02, 0.1), wing);
  tailplane.position.z = -0.3;
  const rudder = new THREE.Mesh(new THREE.BoxGeometry(0.02, 0.18, 0.12), fin);
  rudder.position.set(0, 0.09, -0.3);
  // a dark canopy on top and a yellow belly stripe: upright and upside down look different
  const canopy = new THREE.Mesh(new THREE.SphereGeometry(0.055, 12, 8), new THREE.MeshStandardMaterial({ color: 0x1d3557, roughness: 0.2 }));
  canopy.scale.set(1, 0.8, 2);
  canopy.position.set(0, 0.06, 0.16);
  const belly = new THREE.Mesh(new THREE.BoxGeometry(0.05, 0.02, 0.5), fin);
  belly.position.set(0, -0.06, 0);
  group.add(fuselage, nose, wings, tailplane, rudder, canopy, belly);
  group.scale.setScalar(2);
  return group;
}

const PRESET_DIRECTIONS: Record<Exclude<ViewPreset, 'perspective'>, THREE.Vector3> = {
  top: new THREE.Vector3(0, 1, 0),
  front: new THREE.Vector3(0, 0, 1),
  side: new THREE.Vector3(1, 0, 0),
};

/**
 * A ring of pillars and a few blocks on the ground: something for the path camera to see,
 * so that its turning, banking and flips read in the shot.
 */
function makeScenery(): THREE.Group {
  const group = new THREE.Group();
  const colours = [0x4f6d7a, 0x6d597a, 0x7a6d4f, 0x4f7a5c];
  for (let i = 0; i < 12; i++) {
    const a = (i / 12) * Math.PI * 2;
    const height = 1.5 + 2.5 * ((i * 7) % 5) / 4;
    const pillar = new THREE.Mesh(new THREE.BoxGeometry(0.8, height, 0.8), new THREE.MeshStandardMaterial({ color: colours[i % 4] }));
    pillar.position.set(13 * Math.cos(a), height / 2, 13 * Math.sin(a));
    group.add(pillar);
  }
  // a ground lighter than the sky, out to a far edge, so the shot through the camera has a
  // horizon to read roll by; drawn first and without depth, a backdrop that never hides a
  // path dipping just below y = 0
  const ground = new THREE.Mesh(new THREE.CircleGeometry(150, 96), new THREE.MeshBasicMaterial({
    color: COLORS.ground, side: THREE.DoubleSide, depthWrite: false,
  }));
  ground.rotation.x = -Math.PI / 2;
  ground.renderOrder = -1;
  group.add(ground);
  const block = new THREE.Mesh(new THREE.BoxGeometry(1.2, 0.6, 1.2), new THREE.MeshStandardMaterial({ color: 0x8a8f99 }));
  block.position.set(0, 0.3, 0);
  group.add(block);
  return group;
}
