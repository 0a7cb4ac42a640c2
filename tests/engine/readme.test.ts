import { describe, expect, it } from 'vitest';
// the package's own name, as README.md shows it
import {
  arcLength, createCameraPath, createCurve, createKeyedRotation, easeSine, createPathMotion, createQuaternionSpline, easeSinePiecewise,
  parameterizeByArcLength, quatFromEuler, rotationAngle, createGlobalDeformation, vertexNormals, createLattice, createFfd,
  smoothCubic, fitPathKeys, createMeshAdjacency, surfacePath, downhillPath, createShapeKeys, createTrack, trackToGltfSampler,
} from 'inbetween/engine';
import { sampleMesh } from 'inbetween/document';

describe('engine (README example)', () => {
  describe('inbetween/engine', () => {
    it('runs the README example as written', () => {
      const path = createCurve({
        kind: 'catmull-rom',
        points: [[0, 0, 0], [2, 1, 0], [4, 0, 2], [6, 1, 1]],
        parameterization: 'centripetal',
      });
      expect(path.point(0.5)).toHaveLength(3);
      const length = arcLength(path);
      // the chords 0-1, 1-2, 2-3 are sqrt(5), 3, sqrt(6): the curve is a little longer than their sum
      expect(length).toBeGreaterThan(Math.sqrt(5) + 3 + Math.sqrt(6));
      expect(arcLength(path, { method: 'supersampling', samples: 500 })).toBeCloseTo(length, 4);
      const byDistance = parameterizeByArcLength(path);
      const u = byDistance.parameterAt(byDistance.length / 2);
      expect(byDistance.distanceAt(u)).toBeCloseTo(length / 2, 10);
      const motion = createPathMotion(path, easeSinePiecewise(0.2, 0.8), { durationSec: 4 });
      const position = motion.positionAt(1.5, new Float64Array(3));
      expect(Array.from(position)).toEqual(Array.from(path.point(motion.parameterAt(1.5))));
    });
  });

  describe('rotation', () => {
    it('runs the README rotation example as written', () => {
      const deg = Math.PI / 180;
      const keys = [[0, 0, 0], [0, 90, 0], [30, 180, 20]].map((e) => quatFromEuler(new Float64Array(4), e.map((a) => a * deg), 'YXZ'));
      const spline = createQuaternionSpline(keys, { method: 'bezier' });
      const track = createKeyedRotation(spline, [0, 1.5, 4]);
      const q = track.orientationAt(2, new Float64Array(4));
      expect(Math.hypot(...q)).toBeCloseTo(1, 14);
      // at 1.5 s the track is exactly at the second key
      expect(rotationAngle(track.orientationAt(1.5), keys[1]!)).toBeLessThan(1e-14);
    });
  });

  describe('camera', () => {
    it('runs the README camera example as written', () => {
      const road = createCurve({ kind: 'catmull-rom', points: [[-10, 0, 0], [0, 0, 0], [5, 0, -5], [0, 0, -10]] });
      const motion = createPathMotion(road, easeSine(), { durationSec: 6 });
      const camera = createCameraPath(motion, road, { lookAt: { kind: 'ahead', distance: 3 }, bank: { scale: 2 } });
      const worldMatrix = camera.poseAt(2.5, new Float64Array(16));
      // the translation column is where the camera is
      expect(Array.from(worldMatrix.subarray(12, 15))).toEqual(Array.from(motion.positionAt(2.5)).map((x) => expect.closeTo(x, 12)));
    });
  });

  describe('deformation', () => {
    it('runs the README deformation example as written', () => {
      const mesh = sampleMesh('tube', 2);
      const stack = createGlobalDeformation([
        { kind: 'taper', zMin: 0, zMax: 4, scaleMin: 1, scaleMax: 0.5 },
        { kind: 'twist', zMin: 0, zMax: 4, angleMin: 0, angleMax: Math.PI },
        { kind: 'bend', yMin: 2, yMax: 4, y0: 2, rate: Math.PI / 4 },
      ]);
      const positions = new Float64Array(mesh.positions.length), normals = new Float64Array(positions.length);
      stack.applyWithNormals(mesh.positions, vertexNormals(mesh), positions, normals);
      // the same positions as apply alone, and unit normals
      expect(Array.from(stack.apply(mesh.positions, new Float64Array(positions.length)))).toEqual(Array.from(positions));
      for (let i = 0; i < normals.length; i += 3) expect(Math.hypot(normals[i]!, normals[i + 1]!, normals[i + 2]!)).toBeCloseTo(1, 12);
    });
  });

  describe('free-form deformation', () => {
    it('runs the README FFD example as written', () => {
      const mesh = sampleMesh('tube', 2);
      const lattice = createLattice({ origin: [-0.6, 0, -0.6], axes: [[1.2, 0, 0], [0, 4, 0], [0, 0, 1.2]], divisions: [3, 3, 3] });
      const ffd = createFfd(lattice, mesh.positions);
      expect(ffd.outside.length).toBe(0);
      expect(Array.from(ffd.apply(new Float64Array(mesh.positions.length)))).toEqual(Array.from(mesh.positions));
      lattice.controlPoints[3 * 21] += 0.5;
      const deformed = ffd.apply(new Float64Array(mesh.positions.length));
      // point (1, 1, 1) is index (1 * 4 + 1) * 4 + 1 = 21; the vertices it weighs move along +x only
      let moved = 0;
      for (let k = 0; k < deformed.length; k += 3) {
        expect(deformed[k + 1]).toBe(mesh.positions[k + 1]);
        if (deformed[k]! > mesh.positions[k]!) moved++;
      }
      expect(moved).toBeGreaterThan(0);
    });
  });

  describe('keyframes', () => {
    it('runs the README shape keys and export example as written', () => {
      const egg = Array.from({ length: 24 }, (_, i) => [Math.cos(i * Math.PI / 12), 1.3 * Math.sin(i * Math.PI / 12)]);
      const splat = Array.from({ length: 40 }, (_, i) => [2.5 * Math.cos(i * Math.PI / 20), 0.3 * Math.sin(i * Math.PI / 20)]);
      const shapes = createShapeKeys([
        { time: 0, points: egg, closed: true },
        { time: 0.5, points: splat, closed: true },
      ], { samples: 64, temporal: 'catmull-rom' });
      const outline = shapes.at(0.25, new Float64Array(3 * 64));
      const sampler = trackToGltfSampler(createTrack([{ time: 0, value: 0 }, { time: 1, value: 2 }]), 30);
      expect(sampler.interpolation).toBe('CUBICSPLINE');
      expect(outline).toHaveLength(192);
      // with two keys Catmull-Rom is linear in time: midway is the average of the two key outlines
      const a = shapes.at(0), b = shapes.at(0.5);
      for (let i = 0; i < 192; i++) expect(outline[i]).toBeCloseTo((a[i]! + b[i]!) / 2, 12);
      // the egg's width 2 (x in [-1, 1]) and the splat's 5: the in-between is wider than the egg, narrower than the splat
      const width = (c: Float64Array) => Math.max(...c.filter((_, i) => i % 3 === 0)) - Math.min(...c.filter((_, i) => i % 3 === 0));
      expect(width(outline)).toBeGreaterThan(2);
      expect(width(outline)).toBeLessThan(5);
    });
  });

  describe('paths', () => {
    it('runs the README paths example as written', () => {
      const drawn = Array.from({ length: 200 }, (_, i) => [i / 20, Math.sin(i / 30) + 0.02 * Math.sin(i * 1.7), 0]);
      const times = drawn.map((_, i) => i / 60);
      const smooth = smoothCubic(drawn, { iterations: 4 });
      const fit = fitPathKeys(smooth, { kind: 'bezier', tolerance: 0.01, times });
      expect(fit.maxError).toBeLessThanOrEqual(0.01);
      expect(fit.keys.length).toBeLessThan(20);
      expect(fit.spec.points).toHaveLength(3 * fit.keys.length - 2);
      expect(Array.from(fit.keyTimes!)).toEqual(Array.from(fit.sampleIndices, (i) => times[i]!));

      const ball = sampleMesh('sphere', 1);
      const adjacency = createMeshAdjacency(ball);
      const across = surfacePath(ball, 0, 100, { adjacency });
      expect(Array.from(across.subarray(0, 3))).toEqual(Array.from(ball.positions.subarray(0, 3)));
      expect(Array.from(across.subarray(across.length - 3))).toEqual(Array.from(ball.positions.subarray(300, 303)));
      const down = downhillPath(ball, [0.3, 1.9, 0.2], { adjacency });
      for (let k = 4; k < down.length; k += 3) expect(down[k]).toBeLessThanOrEqual(down[k - 3]!);
      expect(Array.from(down.subarray(down.length - 3))).toEqual([0, 0, 0]);
    });
  });
});
