import fc from 'fast-check';
import { mat4, vec3 } from 'gl-matrix';
import { PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  createCameraPath, createCurve, createPathMotion, easeLinear, easeSine, FRAME_METHODS, parameterizeByArcLength,
  type CameraPath, type Curve,
} from '../../../src/engine/index';
import { expectInvalidInput } from '../../helpers/invalid';
import { seeded } from '../../helpers/seeded';
import { angleBetween, DEMO_CURVES, dot, groundCircle, unitTangent } from './paths';

const DURATION = 4;
const time = fc.double({ min: 0, max: DURATION, noNaN: true });
const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>) => {
  let m = 0;
  for (let k = 0; k < a.length; k++) m = Math.max(m, Math.abs(a[k]! - b[k]!));
  return m;
};
const unit = (a: ArrayLike<number>) => { const n = Math.hypot(a[0]!, a[1]!, a[2]!); return [a[0]! / n, a[1]! / n, a[2]! / n]; };
const towards = (from: ArrayLike<number>, to: ArrayLike<number>) => unit([to[0]! - from[0]!, to[1]! - from[1]!, to[2]! - from[2]!]);
const column = (m: ArrayLike<number>, c: number) => [m[4 * c]!, m[4 * c + 1]!, m[4 * c + 2]!];

const road = DEMO_CURVES[2]!.curve;
const helixPath = DEMO_CURVES[0]!.curve;
const motionOf = (curve: Curve, durationSec = DURATION) => createPathMotion(curve, easeSine(), { durationSec });

/** How far the rotation part of a pose is from orthonormal right-handed, and its last row from [0, 0, 0, 1]. */
function poseError(m: Float64Array): number {
  const x = column(m, 0), y = column(m, 1), z = column(m, 2);
  const xy = [x[1]! * y[2]! - x[2]! * y[1]!, x[2]! * y[0]! - x[0]! * y[2]!, x[0]! * y[1]! - x[1]! * y[0]!];
  return Math.max(
    Math.abs(Math.hypot(...x) - 1), Math.abs(Math.hypot(...y) - 1), Math.abs(Math.hypot(...z) - 1),
    Math.abs(dot(x, y)), Math.abs(dot(y, z)), Math.abs(dot(z, x)), maxDiff(xy, z),
    Math.abs(m[3]!), Math.abs(m[7]!), Math.abs(m[11]!), Math.abs(m[15]! - 1),
  );
}

describe('orientation/cameraPath', () => {
  describe('createCameraPath', () => {
    it('flies p = P(U(S(t))) looking down the tangent, with the frame\'s up: gluLookAt\'s frame', () => {
      const motion = motionOf(helixPath);
      const camera = createCameraPath(motion, helixPath);
      expect(camera.orientation).toBe('rotation-minimizing');
      expect(camera.lookAt).toBe('along-path');
      expect(camera.durationSec).toBe(DURATION);
      const pose = new Float64Array(16);
      fc.assert(fc.property(time, (t) => {
        expect(camera.poseAt(t, pose)).toBe(pose);
        const u = motion.parameterAt(t), eye = helixPath.point(u);
        const frame = camera.field.frameAt(u);
        expect(maxDiff(camera.positionAt(t), motion.positionAt(t))).toBe(0);
        expect(maxDiff(column(pose, 3), eye)).toBe(0);
        // looks down -z: forward = T(u), up = N(u), right = B(u)
        expect(maxDiff(camera.forwardAt(t), unitTangent(helixPath, u))).toBeLessThan(1e-12);
        expect(maxDiff(camera.upAt(t), frame.subarray(3, 6))).toBeLessThan(1e-12);
        expect(maxDiff(camera.rightAt(t), frame.subarray(6, 9))).toBeLessThan(1e-12);
        // and it is what mat4.targetTo (gluLookAt's frame, not inverted) builds from eye, eye + T, N
        const target = vec3.add(new Float64Array(3) as unknown as vec3, eye as unknown as vec3, frame.subarray(0, 3) as unknown as vec3);
        const built = mat4.targetTo(new Float64Array(16) as unknown as mat4, eye as unknown as vec3, target, frame.subarray(3, 6) as unknown as vec3);
        expect(maxDiff(pose, built as unknown as Float64Array)).toBeLessThan(1e-12);
        expect(poseError(pose)).toBeLessThan(1e-14);
      }), seeded(100));
    });

    it('is the world matrix a three.js camera gets from position, up and lookAt(target)', () => {
      const motion = motionOf(road);
      const point = [3, 4, -6];
      for (const lookAt of [{ kind: 'along-path' as const }, { kind: 'point' as const, point }, { kind: 'ahead' as const, distance: 6 }]) {
        const camera = createCameraPath(motion, road, { orientation: 'world-up', lookAt });
        for (const t of [0, 0.7, 1.9, 3.3, DURATION]) {
          const eye = camera.positionAt(t), target = camera.targetAt(t);
          const three = new PerspectiveCamera();
          three.position.set(eye[0]!, eye[1]!, eye[2]!);
          three.up.set(0, 1, 0);
          three.lookAt(new Vector3(target[0]!, target[1]!, target[2]!));
          three.updateMatrixWorld(true);
          expect(maxDiff(camera.poseAt(t), three.matrixWorld.elements), `${lookAt.kind} at ${t}`).toBeLessThan(1e-12);
          // and the camera's -z is the view direction, as three's getWorldDirection says
          const seen = three.getWorldDirection(new Vector3());
          expect(maxDiff(camera.forwardAt(t), [seen.x, seen.y, seen.z])).toBeLessThan(1e-12);
          const q = camera.orientationAt(t), tq = three.quaternion;
          const sign = Math.sign(q[3]! * tq.w + q[0]! * tq.x + q[1]! * tq.y + q[2]! * tq.z);
          expect(maxDiff(q, [sign * tq.x, sign * tq.y, sign * tq.z, sign * tq.w])).toBeLessThan(1e-12);
        }
      }
    });

    it('looks at a fixed point: the view direction points at it to 1e-9 (property)', () => {
      const point = [2, 7, -3];
      for (const orientation of FRAME_METHODS) {
        const camera = createCameraPath(motionOf(helixPath), helixPath, { orientation, lookAt: { kind: 'point', point } });
        expect(camera.lookAt).toBe('point');
        fc.assert(fc.property(time, (t) => {
          expect(Array.from(camera.targetAt(t))).toEqual(point);
          expect(maxDiff(camera.forwardAt(t), towards(camera.positionAt(t), point))).toBeLessThan(1e-9);
          expect(poseError(camera.poseAt(t))).toBeLessThan(1e-14);
        }), seeded(50));
      }
    });

    it('looks at a point moving along a second path at the same time (property)', () => {
      const other = createCurve({ kind: 'catmull-rom', points: [[0, 0, 0], [4, 3, 1], [8, 1, -2], [12, 4, 0]] });
      const otherMotion = createPathMotion(other, easeLinear(), { durationSec: DURATION + 1 });
      const camera = createCameraPath(motionOf(helixPath), helixPath, { lookAt: { kind: 'path', motion: otherMotion } });
      fc.assert(fc.property(time, (t) => {
        const target = otherMotion.positionAt(t);
        expect(maxDiff(camera.targetAt(t), target)).toBe(0);
        expect(maxDiff(camera.forwardAt(t), towards(camera.positionAt(t), target))).toBeLessThan(1e-9);
      }), seeded(100));
    });

    it('looks a given distance ahead on its own path, by arc length (the chapter\'s road) (property)', () => {
      const motion = motionOf(road), ahead = 6;
      const camera = createCameraPath(motion, road, { lookAt: { kind: 'ahead', distance: ahead } });
      // the target found independently: u(s + 6) by a parameterization of our own
      const byLength = parameterizeByArcLength(road);
      const length = byLength.length;
      fc.assert(fc.property(time, (t) => {
        const s = motion.distanceAt(t) + ahead;
        const eye = camera.positionAt(t);
        let target: number[];
        if (s <= length) target = Array.from(road.point(byLength.parameterAt(s)));
        else {
          // past the end it runs straight on along the end tangent
          const end = road.point(1), t1 = unitTangent(road, 1);
          target = [0, 1, 2].map((k) => end[k]! + (s - length) * t1[k]!);
        }
        expect(maxDiff(camera.targetAt(t), target)).toBeLessThan(1e-9 * length);
        expect(maxDiff(camera.forwardAt(t), towards(eye, target))).toBeLessThan(1e-9);
        // the target is `ahead` along the path: the straight line to it is no longer than that
        expect(Math.hypot(...[0, 1, 2].map((k) => target[k]! - eye[k]!))).toBeLessThanOrEqual(ahead + 1e-9);
      }), seeded(100));
    });

    it('looks ahead round the seam of a closed path', () => {
      const loop = createCurve({ kind: 'catmull-rom', closed: true, points: [[0, 0, 0], [6, 0, -1], [8, 1, -6], [2, 0, -7], [-2, 0, -3]] });
      const motion = createPathMotion(loop, easeLinear(), { durationSec: DURATION });
      const camera = createCameraPath(motion, loop, { closed: true, lookAt: { kind: 'ahead', distance: 4 } });
      const byLength = parameterizeByArcLength(loop);
      // at the end, 4 ahead is 4 into the next lap
      const target = loop.point(byLength.parameterAt(4));
      expect(maxDiff(camera.targetAt(DURATION), target)).toBeLessThan(1e-9 * byLength.length);
      expect(maxDiff(camera.forwardAt(DURATION), towards(camera.positionAt(DURATION), target))).toBeLessThan(1e-9);
      // and the camera closes up: the pose at the end is the pose at the start
      expect(maxDiff(camera.poseAt(DURATION), camera.poseAt(0))).toBeLessThan(1e-9);
    });

    it('starts head up when it carries its up along the view: level at the first frame, whatever it looks at', () => {
      const motion = motionOf(road);
      for (const orientation of ['rotation-minimizing', 'incremental-up'] as const) {
        for (const lookAt of [{ kind: 'point' as const, point: [3, -2, 7] }, { kind: 'ahead' as const, distance: 2 }]) {
          const camera = createCameraPath(motion, road, { orientation, lookAt, up: [0.1, 1, 0] });
          expect(Math.abs(camera.horizonRollAt(0)), `${orientation} ${lookAt.kind}`).toBeLessThan(1e-12);
        }
      }
    });

    it('closes up a closed path only when the view comes back too: a target on an open path leaves the up as carried', () => {
      const loop = createCurve({ kind: 'catmull-rom', closed: true, points: [[0, 0, 0], [6, 0, -1], [8, 1, -6], [2, 0, -7], [-2, 0, -3]] });
      const motion = createPathMotion(loop, easeLinear(), { durationSec: DURATION });
      const line = createCurve({ kind: 'polyline', points: [[-5, 3, -3], [10, 1, -3]] });
      const lookAt = { kind: 'path' as const, motion: createPathMotion(line, easeLinear(), { durationSec: DURATION }) };
      const closed = createCameraPath(motion, loop, { closed: true, lookAt });
      const open = createCameraPath(motion, loop, { closed: false, lookAt });
      // the frames of the loop close up, but the view does not, so the carried up is the same
      for (const t of [0, 1.3, 2.9, DURATION]) expect(maxDiff(closed.upAt(t), open.upAt(t)), `at ${t}`).toBeLessThan(1e-12);
    });

    it('keeps the horizon level in world-up mode whatever it looks at (property)', () => {
      const point = [1, 9, 2];
      for (const lookAt of [{ kind: 'along-path' as const }, { kind: 'point' as const, point }]) {
        const camera = createCameraPath(motionOf(helixPath), helixPath, { orientation: 'world-up', lookAt });
        fc.assert(fc.property(time, (t) => {
          // "head up": right is horizontal and up leans towards +y
          expect(Math.abs(camera.rightAt(t)[1]!)).toBeLessThan(1e-12);
          expect(camera.upAt(t)[1]!).toBeGreaterThan(0);
        }), seeded(50));
      }
    });

    it('takes its up from each orientation mode\'s frame', () => {
      const motion = motionOf(road);
      for (const orientation of FRAME_METHODS) {
        const camera = createCameraPath(motion, road, { orientation });
        expect(camera.field.method).toBe(orientation);
        for (const t of [0.3, 2, 3.9]) {
          const n = camera.field.frameAt(motion.parameterAt(t)).subarray(3, 6);
          expect(maxDiff(camera.upAt(t), n), `${orientation} at ${t}`).toBeLessThan(1e-12);
        }
      }
    });

    it('banks into turns: left on a left turn, by limit tanh(scale kappa / limit), and within the limit', () => {
      const motion = createPathMotion(groundCircle(5, 1), easeLinear(), { durationSec: DURATION });
      const camera = createCameraPath(motion, groundCircle(5, 1), { bank: { scale: 2 } });
      // kappa = 1/5 to the left: -(pi/4) tanh(0.4 / (pi/4)) = -0.368663
      const expected = -(Math.PI / 4) * Math.tanh(0.4 / (Math.PI / 4));
      const smoothed = createCameraPath(motion, groundCircle(5, 1), { bank: { scale: 50, limit: 0.6, smoothing: 2 } });
      fc.assert(fc.property(time, (t) => {
        expect(Math.abs(camera.bankAt(t) - expected)).toBeLessThan(1e-12);
        // the up vector leans towards the centre of the turn (0, 0, -5) by the bank angle
        const eye = camera.positionAt(t), inward = towards(eye, [0, 0, -5]);
        expect(Math.abs(dot(camera.upAt(t), inward) - Math.sin(-expected))).toBeLessThan(1e-12);
        expect(poseError(camera.poseAt(t))).toBeLessThan(1e-14);
        expect(Math.abs(smoothed.bankAt(t))).toBeLessThanOrEqual(0.6);
      }), seeded(50));
      // no bank on a straight
      const line = createCurve({ kind: 'polyline', points: [[0, 0, 0], [10, 2, 0]] });
      const flat = createCameraPath(createPathMotion(line, easeLinear()), line, { bank: { scale: 10, smoothing: 1 } });
      expect(flat.bankAt(0.5)).toBe(0);
    });

    it('looks along the path when the target is at the camera, and pitches when it is straight along up', () => {
      const motion = motionOf(road);
      const u = motion.parameterAt(1.5), eye = Array.from(road.point(u));
      const camera = createCameraPath(motion, road, { lookAt: { kind: 'point', point: eye } });
      expect(maxDiff(camera.forwardAt(1.5), unitTangent(road, u))).toBeLessThan(1e-12);
      // the target straight along the frame's up N (a method whose up comes from the path's
      // frame at that instant: Frenet): the camera pitches up, its up becomes -T
      const frame = createCameraPath(motion, road, { orientation: 'frenet' }).field.frameAt(u);
      const above = [0, 1, 2].map((k) => eye[k]! + 3 * frame[3 + k]!);
      const pitched = createCameraPath(motion, road, { orientation: 'frenet', lookAt: { kind: 'point', point: above } });
      expect(maxDiff(pitched.forwardAt(1.5), frame.subarray(3, 6))).toBeLessThan(1e-12);
      expect(maxDiff(pitched.upAt(1.5), Array.from(frame.subarray(0, 3), (x) => -x))).toBeLessThan(1e-12);
      expect(poseError(pitched.poseAt(1.5))).toBeLessThan(1e-14);
    });

    it('never flips looking at a point it passes under, in the two methods that promise it', () => {
      // a flat S on the ground and a point 10 above its middle: the view sweeps through
      // straight up; an up taken from the path's frame would flip there, a carried one turns
      const s = createCurve({ kind: 'catmull-rom', points: Array.from({ length: 9 }, (_, k) => [-8 + 2 * k, 0, 3 * Math.sin((k * Math.PI) / 4)]) });
      const motion = createPathMotion(s, easeLinear(), { durationSec: DURATION });
      for (const orientation of ['rotation-minimizing', 'incremental-up'] as const) {
        const camera = createCameraPath(motion, s, { orientation, lookAt: { kind: 'point', point: [0, 10, 0] } });
        let worstUp = 0, worstView = 0;
        const frames = 400;
        for (let f = 1; f <= frames; f++) {
          const a = (f - 1) * DURATION / frames, b = f * DURATION / frames;
          worstUp = Math.max(worstUp, angleBetween(camera.upAt(a), camera.upAt(b)));
          worstView = Math.max(worstView, angleBetween(camera.forwardAt(a), camera.forwardAt(b)));
          expect(poseError(camera.poseAt(b))).toBeLessThan(1e-12);
        }
        // the up turns no more between frames than the view does, with a little room for rounding
        expect(worstUp, orientation).toBeLessThan(1.5 * worstView + 1e-9);
      }
    });

    it('measures the horizon\'s tilt from head up: zero for world-up, its bank when banked, upside down past a half turn', () => {
      const motion = createPathMotion(groundCircle(5, 1), easeLinear(), { durationSec: DURATION });
      const level = createCameraPath(motion, groundCircle(5, 1), { orientation: 'world-up', lookAt: { kind: 'point', point: [1, -2, 3] } });
      const banked = createCameraPath(motion, groundCircle(5, 1), { orientation: 'world-up', bank: { scale: 2 } });
      fc.assert(fc.property(time, (t) => {
        expect(Math.abs(level.horizonRollAt(t))).toBeLessThan(1e-12);
        // on a flat circle head up is the ground's normal and the bank the only roll
        expect(Math.abs(banked.horizonRollAt(t) - banked.bankAt(t))).toBeLessThan(1e-12);
      }), seeded(50));
      // an up vector of -y: the head-up pose for +y turned by a half turn about the view
      const flipped = createCameraPath(motion, groundCircle(5, 1), { orientation: 'world-up', up: [0, -1, 0] });
      const upright = createCameraPath(motion, groundCircle(5, 1), { orientation: 'world-up' });
      expect(Math.abs(flipped.horizonRollAt(1)) - Math.PI).toBeLessThan(1e-12);
      expect(Math.abs(upright.horizonRollAt(1))).toBeLessThan(1e-12);
      // straight up the world's up there is no horizon
      const line = createCurve({ kind: 'polyline', points: [[0, 0, 0], [10, 0, 0]] });
      const lineMotion = createPathMotion(line, easeLinear(), { durationSec: 2 });
      const under = createCameraPath(lineMotion, line, { orientation: 'world-up', lookAt: { kind: 'point', point: [5, 3, 0] } });
      expect(under.horizonRollAt(1)).toBeNaN();
      expect(Math.abs(under.horizonRollAt(0.5))).toBeLessThan(1e-12);
    });

    it('rolls away from head up as rotation-minimizing frames do round a helix: 2 pi sin(pitch) a turn', () => {
      // the tangent of x = r cos a, y = c a, z = r sin a keeps the angle pitch = atan(c / r)
      // above the horizontal; carried without rotating about itself once round, the up comes
      // back turned by 2 pi cos(angle from vertical) = 2 pi sin(pitch) against head up
      // (positive, right-handed about the view, for this helix turning from +x towards +z)
      const r = 3, c = 0.4;
      const helixTurns = createCurve({ kind: 'catmull-rom', points: Array.from({ length: 49 }, (_, k) => {
        const a = (k * Math.PI) / 16;
        return [r * Math.cos(a), c * a, r * Math.sin(a)];
      }) });
      const motion = createPathMotion(helixTurns, easeLinear(), { durationSec: DURATION });
      const camera = createCameraPath(motion, helixTurns, {});
      // keys 8 and 40 are one turn apart, away from the spline's ends: the times they are passed
      const timeAtKey = (k: number) => {
        let lo = 0, hi = DURATION;
        for (let i = 0; i < 80; i++) { const mid = (lo + hi) / 2; if (motion.parameterAt(mid) < k / 48) lo = mid; else hi = mid; }
        return lo;
      };
      const turn = camera.horizonRollAt(timeAtKey(40)) - camera.horizonRollAt(timeAtKey(8));
      const expected = 2 * Math.PI * Math.sin(Math.atan(c / r));
      const wrapped = Math.atan2(Math.sin(turn - expected), Math.cos(turn - expected));
      // 2 pi sin(atan(0.4 / 3)) = 0.830409; measured 0.830454 (the spline is near a helix, not one)
      expect(Math.abs(wrapped)).toBeLessThan(1e-3);
    });

    it('refuses bad input, naming the field', () => {
      const motion = motionOf(road);
      const make = (options: object) => () => createCameraPath(motion, road, options);
      expectInvalidInput(() => createCameraPath({} as never, road), 'motion');
      expectInvalidInput(() => createCameraPath(motion, helixPath), 'curve');
      expectInvalidInput(() => createCameraPath(motion, {} as never), 'curve');
      expectInvalidInput(make({ orientation: 'bank' }), 'orientation');
      expectInvalidInput(make({ up: [0, 0, 0] }), 'up');
      expectInvalidInput(make({ closed: true }), 'closed');
      expectInvalidInput(make({ samples: 0 }), 'samples');
      expectInvalidInput(make({ lookAt: { kind: 'behind' } }), 'lookAt.kind');
      expectInvalidInput(make({ lookAt: { kind: 'point', point: [1, Number.NaN, 0] } }), 'lookAt.point');
      expectInvalidInput(make({ lookAt: { kind: 'point' } }), 'lookAt.point');
      for (const distance of [0, -2, Number.NaN]) expectInvalidInput(make({ lookAt: { kind: 'ahead', distance } }), 'lookAt.distance');
      expectInvalidInput(make({ lookAt: { kind: 'path', motion: {} } }), 'lookAt.motion');
      const short = createPathMotion(helixPath, easeLinear(), { durationSec: DURATION / 2 });
      expectInvalidInput(make({ lookAt: { kind: 'path', motion: short } }), 'lookAt.motion');
      expectInvalidInput(make({ bank: { scale: Number.NaN } }), 'bank.scale');
      expectInvalidInput(make({ bank: { scale: 1, limit: -1 } }), 'bank.limit');
      expectInvalidInput(make({ bank: { scale: 1, smoothing: -1 } }), 'bank.smoothing');
      const camera: CameraPath = createCameraPath(motion, road);
      expectInvalidInput(() => camera.poseAt(DURATION + 0.1), 'timeSec');
      expectInvalidInput(() => camera.poseAt(Number.NaN), 'timeSec');
      expectInvalidInput(() => camera.poseAt(1, new Float64Array(9)), 'out');
      expectInvalidInput(() => camera.forwardAt(1, new Float64Array(2)), 'out');
      expectInvalidInput(() => camera.orientationAt(1, new Float64Array(3)), 'out');
    });
  });
});
