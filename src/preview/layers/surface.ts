import * as THREE from 'three';
import {
  downhillFrom, meshFocusOf, pathAcross, surfaceNormalAt, surfaceOf,
  type EvaluatedProject, type SessionState, type Surface, type SurfacePathResult,
} from '../../document/index';
import { wasClick } from '../boxSelect';
import type { LayerContext, PreviewLayer } from '../layer';
import { PREVIEW_COLORS } from '../scene';
import { ACROSS_TOOL, DROP_TOOL, surfacePicks } from '../surfacePicks';

const GROUND_LOW = new THREE.Color(0x3d6b35), GROUND_HIGH = new THREE.Color(0xc2a878);
/** Height bands this tall (world units) alternate lighter and darker: contour lines to read the slopes by. */
const BAND_M = 0.25;
const RESULT_COLOR = 0xffd43b;
/** The drawn path's radius and the ball's, as a fraction of the mesh's size (so both read on the sphere and the terrain). */
const TUBE_FRACTION = 0.0075, BALL_FRACTION = 0.02;

/**
 * The surface family in 3D: the project's surface mesh (its rest shape, shaded by height so
 * hills read from above), and what its tools found on it: the path across (a yellow tube
 * from the first picked vertex, a white dot, to the second) or the downhill path from the
 * dropped ball (a white ball where it was dropped, the tube down to where it stops). A click
 * (not a drag: drags orbit) with "Path across" picks the nearest vertex of the face hit, the
 * first then the second (Escape lets go of the first); with "Drop a ball" it drops the ball
 * where the ray meets the mesh. A click that misses, or a path the engine refuses, leaves a
 * message in the picks (the panel and the hint say it).
 */
export function surfaceLayer({ scene, session, hasKeyboard }: LayerContext): PreviewLayer {
  const picks = surfacePicks(session);
  const geometry = new THREE.BufferGeometry();
  const material = new THREE.MeshStandardMaterial({ color: 0xffffff, vertexColors: true, roughness: 0.8, metalness: 0, side: THREE.DoubleSide, flatShading: false });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = 'surface-mesh';
  const tube = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial({ color: RESULT_COLOR }));
  const ballMaterial = new THREE.MeshStandardMaterial({ color: 0xffffff, emissive: 0x444444, roughness: 0.3 });
  const ball = new THREE.Mesh(new THREE.SphereGeometry(1, 20, 14), ballMaterial);
  const fromMark = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 10), new THREE.MeshBasicMaterial({ color: 0xffffff }));
  const toMark = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 10), new THREE.MeshBasicMaterial({ color: PREVIEW_COLORS.selected }));
  scene.scene.add(mesh, tube, ball, fromMark, toMark);
  const bounds = new THREE.Box3();
  let surface: Surface | null = null;
  let tool = 'none';
  let size = 1;
  let drawn: SurfacePathResult | null | undefined;
  let drawnFrom: number | null | undefined;

  const vertex = (v: number) => new THREE.Vector3(surface!.mesh.positions[3 * v]!, surface!.mesh.positions[3 * v + 1]!, surface!.mesh.positions[3 * v + 2]!);

  const rebuild = (next: Surface) => {
    surface = next;
    const p = next.mesh.positions;
    geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(p), 3));
    geometry.setAttribute('normal', new THREE.BufferAttribute(Float32Array.from(next.normals), 3));
    geometry.setIndex(new THREE.BufferAttribute(next.mesh.indices, 1));
    // coloured by height: green low, sand high (the sphere too: its top is lighter), in bands
    let low = Infinity, high = -Infinity;
    for (let i = 1; i < p.length; i += 3) { low = Math.min(low, p[i]!); high = Math.max(high, p[i]!); }
    const colours = new Float32Array(p.length), c = new THREE.Color();
    for (let v = 0; v < p.length / 3; v++) {
      const y = p[3 * v + 1]!;
      c.lerpColors(GROUND_LOW, GROUND_HIGH, (y - low) / Math.max(1e-9, high - low)).multiplyScalar(Math.floor(y / BAND_M) % 2 ? 0.86 : 1).toArray(colours, 3 * v);
    }
    geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    geometry.computeBoundingSphere();
    geometry.computeBoundingBox();
    bounds.copy(geometry.boundingBox!);
    size = bounds.getSize(new THREE.Vector3()).length();
    for (const mark of [fromMark, toMark]) mark.scale.setScalar(size * BALL_FRACTION * 0.6);
    ball.scale.setScalar(size * BALL_FRACTION);
    drawn = undefined;
  };

  const draw = (result: SurfacePathResult | null, from: number | null) => {
    if (result === drawn && from === drawnFrom) return;
    drawn = result; drawnFrom = from;
    tube.geometry.dispose();
    tube.visible = result !== null && result.points.length >= 6;
    if (tube.visible) {
      const p = result!.points;
      const points = Array.from({ length: p.length / 3 }, (_, i) => new THREE.Vector3(p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!));
      // a polyline tube (each segment straight: the engine's path is straight across each face)
      const path = new THREE.CurvePath<THREE.Vector3>();
      for (let i = 1; i < points.length; i++) if (points[i]!.distanceTo(points[i - 1]!) > 0) path.add(new THREE.LineCurve3(points[i - 1]!, points[i]!));
      tube.geometry = path.curves.length > 0 ? new THREE.TubeGeometry(path, Math.min(4000, 4 * path.curves.length), size * TUBE_FRACTION, 6, false) : new THREE.BufferGeometry();
    } else {
      tube.geometry = new THREE.BufferGeometry();
    }
    ball.visible = result?.kind === 'downhill';
    if (result?.kind === 'downhill') ball.position.set(result.start[0], result.start[1], result.start[2]).addScaledVector(surfaceUp(result.start), ball.scale.x);
    const first = result?.kind === 'across' ? result.from : from;
    fromMark.visible = first !== null && surface !== null;
    if (fromMark.visible) fromMark.position.copy(vertex(first!));
    toMark.visible = result?.kind === 'across';
    if (result?.kind === 'across') toMark.position.copy(vertex(result.to));
  };

  /** The ball sits on the surface: its centre a radius above the point, along the surface normal there. */
  const surfaceUp = (point: readonly number[]): THREE.Vector3 => {
    const n = surfaceNormalAt(surface!, point);
    return new THREE.Vector3(n[0], n[1], n[2]);
  };

  let pressed: { x: number; y: number } | null = null;
  const canvas = scene.renderer.domElement;
  const onPointerDown = (event: PointerEvent) => { pressed = event.button === 0 ? { x: event.clientX, y: event.clientY } : null; };
  const onPointerUp = (event: PointerEvent) => {
    const start = pressed;
    pressed = null;
    if (!wasClick(start, event) || (tool !== ACROSS_TOOL && tool !== DROP_TOOL) || !surface || !mesh.visible) return;
    const hit = scene.pointerRay(event.clientX, event.clientY).intersectObject(mesh, false)[0];
    if (!hit?.face) {
      picks.set({ message: 'The click missed the surface: click on the mesh itself.' });
      return;
    }
    if (tool === DROP_TOOL) {
      const found = downhillFrom(surface, [hit.point.x, hit.point.y, hit.point.z], hit.faceIndex ?? undefined);
      if ('refusal' in found) picks.set({ message: found.refusal });
      else picks.set({ result: found, from: null, message: null });
      return;
    }
    // the corner of the face hit nearest the point: the vertex the path starts or ends at
    const corners = [hit.face.a, hit.face.b, hit.face.c];
    const nearest = corners.reduce((best, v) => (vertex(v).distanceToSquared(hit.point) < vertex(best).distanceToSquared(hit.point) ? v : best), corners[0]!);
    const { from } = picks.getSnapshot();
    if (from === null) {
      picks.set({ from: nearest, result: null, message: null });
      return;
    }
    const found = pathAcross(surface, from, nearest);
    // refused: the first vertex stays picked, so another second click can try again
    if ('refusal' in found) picks.set({ message: found.refusal });
    else picks.set({ result: found, from: null, message: null });
  };
  canvas.addEventListener('pointerdown', onPointerDown);
  canvas.addEventListener('pointerup', onPointerUp);
  // Escape lets go of a first vertex picked (as it clears a selection), and of the last message
  const onKeyDown = (event: KeyboardEvent) => {
    const state = picks.getSnapshot();
    if (event.key === 'Escape' && hasKeyboard() && (state.from !== null || state.message !== null)) picks.set({ from: null, message: null });
  };
  window.addEventListener('keydown', onKeyDown);
  const stopPicks = picks.subscribe(() => {
    const state = picks.getSnapshot();
    draw(state.result, state.from);
    scene.render();
  });

  return {
    update(evaluated: EvaluatedProject, state: SessionState) {
      tool = state.tool;
      const meshId = meshFocusOf(evaluated.project);
      const source = meshId ? evaluated.project.meshes[meshId]?.source ?? null : null;
      mesh.visible = source !== null;
      picks.onMesh(source ? surfaceOf(source) : null);
      if (!source) {
        surface = null;
        draw(null, null);
        return;
      }
      const next = surfaceOf(source);
      if (next !== surface) rebuild(next);
      const picked = picks.getSnapshot();
      draw(picked.result, picked.from);
      canvas.style.cursor = tool === ACROSS_TOOL || tool === DROP_TOOL ? 'crosshair' : '';
    },
    setTime: () => false,
    expandBounds(box) {
      if (mesh.visible) box.union(bounds);
    },
    dispose() {
      stopPicks();
      canvas.removeEventListener('pointerdown', onPointerDown);
      canvas.removeEventListener('pointerup', onPointerUp);
      window.removeEventListener('keydown', onKeyDown);
      canvas.style.cursor = '';
      scene.scene.remove(mesh, tube, ball, fromMark, toMark);
      geometry.dispose();
      tube.geometry.dispose();
    },
  };
}
