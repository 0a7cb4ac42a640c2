import { flightProject, pathKeys } from './sample';
import type { Project, Vec3 } from './schema/index';
import { defaultCamera } from './sample';

export interface Demo {
  readonly id: 'helix' | 's-curve' | 'road';
  readonly name: string;
  /** What to look for. */
  readonly about: string;
  /** The whole project the demo opens: path, timing, camera, and no orientation keys of another project. */
  project(): Project;
}

function catmullRom(points: Vec3[]) {
  return { kind: 'catmull-rom' as const, parameterization: 'centripetal' as const, closed: false, keys: pathKeys(points) };
}

/** A helix about the y axis: radius 3, rising 0.4 a radian, three turns, 8 keys a turn. */
const HELIX: Vec3[] = Array.from({ length: 25 }, (_, k) => {
  const t = (k * Math.PI) / 4;
  return [3 * Math.cos(t), 0.4 * t, 3 * Math.sin(t)];
});

/** A flat S on the ground: a sine wave along x, its inflections where it crosses the axis. */
const S_CURVE: Vec3[] = Array.from({ length: 9 }, (_, k) => [-8 + 2 * k, 0, 3 * Math.sin((k * Math.PI) / 4)]);

/** 20 straight along +x, a left loop of radius 5 that climbs 2 to pass over itself, then straight on. */
const ROAD: Vec3[] = [
  [-20, 0, 0], [-15, 0, 0], [-10, 0, 0], [-5, 0, 0],
  ...Array.from({ length: 9 }, (_, k): Vec3 => {
    const t = (k * Math.PI) / 4;
    return [5 * Math.sin(t), (2 * k) / 8, -5 + 5 * Math.cos(t)];
  }),
  [5, 2, 0], [10, 2, 0], [15, 2, 0],
];

/**
 * The camera demo set: paths where the Frenet frame flips (its normal follows the bend,
 * which reverses at an inflection and is undefined on a straight) and rotation-minimizing
 * frames do not. Switch the orientation in the Camera panel to compare. Each opens whole.
 */
export function cameraDemos(): Demo[] {
  const look = defaultCamera().lookAt;
  return [
    {
      id: 'helix', name: 'Demo: helix',
      about: 'The camera climbs a helix looking at its axis, head up. Switch Up turns to Frenet: up points at the axis, so the shot lies on its side, and it turns over where the end segments bend the other way. Rotation-minimizing never turns suddenly, but rolls as it circles and flies much of the way upside down.',
      project: () => flightProject({
        name: 'Demo: helix', durationSec: 8, path: catmullRom(HELIX),
        camera: { orientation: 'world-up', lookAt: { ...look, kind: 'point', point: [0, 3.8, 0] } },
      }),
    },
    {
      id: 's-curve', name: 'Demo: S-curve',
      about: 'A flat S, opened in Frenet: the shot lies on its side (up is the bend) and turns over at each inflection. Switch Up turns to rotation-minimizing to see it stay level.',
      project: () => flightProject({
        name: 'Demo: S-curve', durationSec: 6, path: catmullRom(S_CURVE),
        camera: { orientation: 'frenet', lookAt: { ...look, kind: 'along-path' } },
      }),
    },
    {
      id: 'road', name: 'Demo: road',
      about: 'A road with a straight and a loop that climbs over itself, the driver head up, looking 4 ahead and banking into the turn. Switch to Frenet: on the straights it has no bend to follow and turns over. Rotation-minimizing never turns over, but leaves the climbing loop with its horizon tilted.',
      project: () => flightProject({
        name: 'Demo: road', durationSec: 10, path: catmullRom(ROAD),
        camera: { orientation: 'world-up', lookAt: { ...look, kind: 'ahead', distance: 4 }, bank: { scale: 2, limitDeg: 25, smoothing: 2 } },
      }),
    },
  ];
}
