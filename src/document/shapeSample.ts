import { addShape, keyOutline } from './commands/shape';
import { PROJECT_VERSION, type Project } from './schema/index';

/** A closed outline of `count` points x(t), y(t), t in [0, 2 pi), as flat x, y numbers. */
function outline(count: number, at: (t: number) => [number, number]): number[] {
  return Array.from({ length: count }, (_, i) => at((2 * Math.PI * i) / count)).flat();
}

/** A puddle on the floor (y = 0) from -halfWidth to halfWidth: its top edge `top(x)` right to left, then the floor back. */
function puddle(count: number, halfWidth: number, top: (x: number) => number): number[] {
  const upper = Array.from({ length: count }, (_, i) => { const x = halfWidth - (2 * halfWidth * i) / (count - 1); return [x, top(x)]; });
  const floor = Array.from({ length: 8 }, (_, i) => [-halfWidth + (2 * halfWidth * (i + 1)) / 9, 0]);
  return [...upper, ...floor].flat();
}

const egg = (cy: number) => outline(48, (t) => [0.45 * Math.sin(t) * (1 - 0.15 * Math.cos(t)), cy + 0.6 * Math.cos(t)]);

/**
 * The chapter's egg splatting (keyframed curves, "the egg splatting against a wall", here the
 * floor): outlines of different point counts keyed over 1.2 s, an egg falling, squashed on
 * the floor, splashed, settled into a puddle; the in-betweens from arc-length correspondence.
 */
export function eggSplatProject(): Project {
  let project: Project = {
    version: PROJECT_VERSION, name: 'Egg splat', fps: 24, durationSec: 1.5,
    objects: {}, paths: {}, cameras: {}, meshes: {}, deformers: {}, tracks: {}, strokes: {}, shapes: {}, lattices: {}, morphs: {}, solids: {},
  };
  const added = addShape(project, 'Egg', true);
  project = added.project;
  const keys: Array<[number, number[]]> = [
    [0, egg(3)],
    [0.45, egg(0.6)],
    [0.55, outline(48, (t) => [0.75 * Math.sin(t), Math.max(0, 0.32 + 0.36 * Math.cos(t))])],
    // the splash: a low sheet with a crown of drops thrown up at its edges
    [0.75, puddle(112, 1.8, (x) => 0.1 + 0.05 * Math.sin(9 * x) + 0.55 * Math.exp(-(((Math.abs(x) - 1.3) / 0.12) ** 2)) + 0.35 * Math.exp(-(((Math.abs(x) - 0.7) / 0.1) ** 2)))],
    [1.2, puddle(72, 2.1, (x) => 0.07 + 0.025 * Math.sin(7 * x))],
  ];
  for (const [timeSec, points] of keys) {
    const result = keyOutline(project, added.shapeId, timeSec, points);
    if ('refusal' in result) throw new Error(`egg splat: ${result.refusal}`);
    project = result.project;
  }
  return project;
}
