import { describe, expect, it } from 'vitest';
import { cameraDemos, evaluateProject, validateProject, type CameraDoc, type Demo } from '../../src/document/index';
import type { CameraPath } from '../../src/engine/index';
import { C, O } from './helpers';

const FRAMES = 480;
const DEG = Math.PI / 180;

function cameraOf(demo: Demo, change: Partial<CameraDoc> = {}): CameraPath {
  const project = demo.project();
  const changed = { ...project, cameras: { ...project.cameras, [C]: { ...project.cameras[C]!, ...change } } };
  const camera = evaluateProject(changed).cameras[C]!;
  if (!camera.path) throw new Error(`${demo.id}: ${camera.problem?.error?.message}`);
  return camera.path;
}

/** Horizon tilt (radians) at FRAMES + 1 equal times, and the largest turn of up between two of them. */
function flight(camera: CameraPath): { tilts: number[]; largestUpStep: number } {
  const tilts: number[] = [];
  let largestUpStep = 0, previous: Float64Array | null = null;
  for (let i = 0; i <= FRAMES; i++) {
    const t = (camera.durationSec * i) / FRAMES;
    tilts.push(camera.horizonRollAt(t));
    const up = camera.upAt(t);
    if (previous) largestUpStep = Math.max(largestUpStep, Math.acos(Math.min(1, up[0]! * previous[0]! + up[1]! * previous[1]! + up[2]! * previous[2]!)));
    previous = up;
  }
  return { tilts, largestUpStep };
}

const demo = (id: Demo['id']) => cameraDemos().find((d) => d.id === id)!;
const largest = (values: number[]) => Math.max(...values.map(Math.abs));

describe('document/demos', () => {
  describe('cameraDemos', () => {
    it('gives whole valid projects whose camera moves build, with no orientation keys of another project', () => {
      expect(cameraDemos().map((d) => d.id)).toEqual(['helix', 's-curve', 'road']);
      for (const d of cameraDemos()) {
        const project = d.project();
        expect(validateProject(project).ok, d.id).toBe(true);
        expect(project.objects[O]!.rotation.keys, d.id).toEqual([]);
        expect(cameraOf(d).durationSec).toBe(project.durationSec);
      }
    });

    // each demo's text says what the animator will see; these check it says the truth
    it('helix: level head up; Frenet turns over; rotation-minimizing rolls, much of the way upside down', () => {
      const helix = demo('helix');
      expect(helix.project().cameras[C]!.orientation).toBe('world-up');
      expect(largest(flight(cameraOf(helix)).tilts)).toBeLessThan(1e-9);
      // Frenet's up points at the axis: the horizon stands on end (near 90 deg), and flips
      expect(flight(cameraOf(helix, { orientation: 'frenet' })).largestUpStep).toBeGreaterThan(90 * DEG);
      const rmf = flight(cameraOf(helix, { orientation: 'rotation-minimizing' }));
      expect(rmf.largestUpStep).toBeLessThan(5 * DEG);
      // "much of the way upside down": measured level at the start, past 90 deg from about 1.3 s
      // to 6.7 s of the 8 (two thirds of the frames), 7 deg at the end
      const upsideDown = rmf.tilts.filter((x) => Math.abs(x) > 90 * DEG).length / rmf.tilts.length;
      expect(Math.abs(rmf.tilts[0]!)).toBeLessThan(1e-9);
      expect(upsideDown).toBeGreaterThan(0.55);
      expect(upsideDown).toBeLessThan(0.8);
    });

    it('S-curve: Frenet lies on its side and turns over; rotation-minimizing stays level', () => {
      const s = demo('s-curve');
      expect(s.project().cameras[C]!.orientation).toBe('frenet');
      const frenet = flight(cameraOf(s));
      expect(Math.min(...frenet.tilts.map((x) => Math.abs(Math.abs(x) - Math.PI / 2)))).toBeLessThan(1e-9);
      expect(frenet.largestUpStep).toBeGreaterThan(90 * DEG);
      expect(largest(flight(cameraOf(s, { orientation: 'rotation-minimizing' })).tilts)).toBeLessThan(1e-9);
    });

    it('road: head up banks within its limit and comes out level; Frenet turns over; rotation-minimizing leaves the loop tilted', () => {
      const road = demo('road');
      expect(road.project().cameras[C]!.orientation).toBe('world-up');
      const level = flight(cameraOf(road));
      expect(largest(level.tilts)).toBeLessThanOrEqual(25 * DEG + 1e-12);
      expect(largest(level.tilts)).toBeGreaterThan(10 * DEG);
      expect(Math.abs(level.tilts[0]!)).toBeLessThan(1e-9);
      expect(Math.abs(level.tilts[FRAMES]!)).toBeLessThan(1e-9);
      expect(flight(cameraOf(road, { orientation: 'frenet' })).largestUpStep).toBeGreaterThan(90 * DEG);
      const rmf = flight(cameraOf(road, { orientation: 'rotation-minimizing' }));
      expect(rmf.largestUpStep).toBeLessThan(5 * DEG);
      // measured 23 deg on the last straight
      expect(Math.abs(rmf.tilts[FRAMES]!)).toBeGreaterThan(10 * DEG);
    });
  });
});
