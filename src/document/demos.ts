import { defaultCamera } from './camera';
import { pathKey } from './sample';
import type { CameraDoc, PathDoc, Vec3 } from './schema';

export interface Demo {
  readonly id: 'helix' | 's-curve' | 'road';
  readonly name: string;
  /** What to look for. */
  readonly about: string;
  readonly path: PathDoc;
  readonly camera: CameraDoc;
  readonly durationSec: number;
}

function catmullRom(points: Vec3[]): PathDoc {
  return { kind: 'catmull-rom', parameterization: 'centripetal', closed: false, keys: points.map(pathKey) };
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
 * frames do not. Switch the orientation in the Camera panel to compare.
 */
export function cameraDemos(): Demo[] {
  const camera = defaultCamera();
  return [
    {
      id: 'helix', name: 'Demo: helix', durationSec: 8,
      about: 'The camera climbs a helix looking at its axis, head up. Switch Up turns to Frenet: up points at the axis, so the shot lies on its side, and it turns over where the end segments bend the other way. Rotation-minimizing never turns suddenly, but rolls as it circles and flies much of the way upside down.',
      path: catmullRom(HELIX),
      camera: { ...camera, orientation: 'world-up', lookAt: { ...camera.lookAt, kind: 'point', point: [0, 3.8, 0] } },
    },
    {
      id: 's-curve', name: 'Demo: S-curve', durationSec: 6,
      about: 'A flat S, opened in Frenet: the shot lies on its side (up is the bend) and turns over at each inflection. Switch Up turns to rotation-minimizing to see it stay level.',
      path: catmullRom(S_CURVE),
      camera: { ...camera, orientation: 'frenet', lookAt: { ...camera.lookAt, kind: 'along-path' } },
    },
    {
      id: 'road', name: 'Demo: road', durationSec: 10,
      about: 'A road with a straight and a loop that climbs over itself, the driver head up, looking 4 ahead and banking into the turn. Switch to Frenet: on the straights it has no bend to follow and turns over. Rotation-minimizing never turns over, but leaves the climbing loop with its horizon tilted.',
      path: catmullRom(ROAD),
      camera: { ...camera, orientation: 'world-up', lookAt: { ...camera.lookAt, kind: 'ahead', distance: 4 }, bank: { scale: 2, limitDeg: 25, smoothing: 2 } },
    },
  ];
}
