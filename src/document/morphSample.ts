import { uniformMeshGrid } from '../engine/index';
import { addMorph } from './commands/morph';
import { PROJECT_VERSION, type MorphSample, type Project } from './schema/index';

/**
 * The morph workspace's two pictures, drawn here in code (never copied from elsewhere): a fox
 * and an owl seen from the front, so that the features a morph must carry across differ in
 * place and size: the fox's eyes are small and set close, the owl's large and wide; the fox's
 * nose is low on a long muzzle, the owl's beak high and short; the fox's ears are tall and
 * narrow, the owl's tufts wide and low. Shapes are signed distances in pixels of a 512 x 512
 * frame, anti-aliased over one pixel, painted in order over a gradient.
 */
type Rgb = readonly [number, number, number];
type Shape = (x: number, y: number) => number;

const ellipse = (cx: number, cy: number, rx: number, ry: number): Shape => (x, y) => {
  // the distance to an ellipse, to first order (exact for circles, close enough elsewhere to anti-alias)
  const dx = (x - cx) / rx, dy = (y - cy) / ry, r = Math.hypot(dx, dy);
  return r === 0 ? -Math.min(rx, ry) : ((r - 1) * r) / Math.hypot(dx / rx, dy / ry);
};
const triangle = (a: readonly [number, number], b: readonly [number, number], c: readonly [number, number]): Shape => (x, y) => {
  // the largest signed distance to the three edge lines (inside: all negative), counter-clockwise or not
  const area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]), s = area > 0 ? 1 : -1;
  let d = -Infinity;
  for (const [p, q] of [[a, b], [b, c], [c, a]] as const) {
    const ex = q[0] - p[0], ey = q[1] - p[1];
    d = Math.max(d, (s * (ex * (y - p[1]) - ey * (x - p[0]))) / -Math.hypot(ex, ey));
  }
  return d;
};
const union = (...shapes: Shape[]): Shape => (x, y) => Math.min(...shapes.map((f) => f(x, y)));

interface Layer { shape: Shape; colour: Rgb }

const mirror = (shape: (s: number) => Shape): Shape => union(shape(1), shape(-1));
/** x mirrored about the middle (256) for s = -1. */
const mx = (x: number, s: number) => 256 + s * (x - 256);

const FOX: { top: Rgb; bottom: Rgb; layers: Layer[] } = {
  top: [46, 112, 120], bottom: [150, 196, 170],
  layers: [
    { shape: mirror((s) => triangle([mx(118, s), 250], [mx(146, s), 52], [mx(236, s), 168])), colour: [214, 104, 34] },
    { shape: mirror((s) => triangle([mx(140, s), 214], [mx(152, s), 96], [mx(206, s), 170])), colour: [70, 38, 30] },
    { shape: union(ellipse(256, 280, 150, 122), triangle([150, 300], [362, 300], [256, 420])), colour: [226, 118, 40] },
    { shape: mirror((s) => ellipse(mx(196, s), 352, 66, 46)), colour: [248, 240, 228] },
    { shape: triangle([212, 330], [300, 330], [256, 414]), colour: [248, 240, 228] },
    { shape: mirror((s) => ellipse(mx(202, s), 262, 17, 21)), colour: [34, 26, 22] },
    { shape: mirror((s) => ellipse(mx(207, s), 255, 5, 6)), colour: [255, 255, 255] },
    { shape: ellipse(256, 402, 22, 15), colour: [28, 22, 20] },
  ],
};

const OWL: { top: Rgb; bottom: Rgb; layers: Layer[] } = {
  top: [58, 44, 92], bottom: [196, 150, 160],
  layers: [
    { shape: mirror((s) => triangle([mx(96, s), 190], [mx(84, s), 48], [mx(204, s), 130])), colour: [110, 76, 52] },
    { shape: ellipse(256, 290, 176, 168), colour: [140, 100, 68] },
    { shape: mirror((s) => ellipse(mx(180, s), 252, 78, 74)), colour: [238, 222, 190] },
    { shape: mirror((s) => ellipse(mx(180, s), 252, 46, 46)), colour: [246, 196, 40] },
    { shape: mirror((s) => ellipse(mx(182, s), 254, 22, 22)), colour: [20, 16, 14] },
    { shape: mirror((s) => ellipse(mx(190, s), 244, 7, 7)), colour: [255, 255, 255] },
    { shape: triangle([234, 298], [278, 298], [256, 352]), colour: [232, 150, 40] },
    { shape: union(ellipse(210, 420, 20, 12), ellipse(256, 430, 20, 12), ellipse(302, 420, 20, 12)), colour: [176, 136, 100] },
  ],
};

const DRAWINGS: Record<MorphSample, typeof FOX> = { fox: FOX, owl: OWL };

/** Sample `name` drawn at width x height (the 512 x 512 frame stretched to it): RGBA bytes, rows from the top, opaque. */
export function drawMorphSample(name: MorphSample, width: number, height: number): Uint8ClampedArray {
  const { top, bottom, layers } = DRAWINGS[name];
  const out = new Uint8ClampedArray(4 * width * height);
  const sx = 512 / width, sy = 512 / height;
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const x = (i + 0.5) * sx, y = (j + 0.5) * sy, g = y / 512;
      let r = top[0] + g * (bottom[0] - top[0]), gr = top[1] + g * (bottom[1] - top[1]), b = top[2] + g * (bottom[2] - top[2]);
      for (const { shape, colour } of layers) {
        // coverage from the distance, over one pixel of the output
        const alpha = Math.min(1, Math.max(0, 0.5 - shape(x, y) / Math.max(sx, sy)));
        if (alpha === 0) continue;
        r += alpha * (colour[0] - r); gr += alpha * (colour[1] - gr); b += alpha * (colour[2] - b);
      }
      const k = 4 * (j * width + i);
      out[k] = Math.round(r); out[k + 1] = Math.round(gr); out[k + 2] = Math.round(b); out[k + 3] = 255;
    }
  }
  return out;
}

type Pair = [[number, number], [number, number]];
/** The sample's line pairs, fox then owl (pixels of the 512 frame): eyes, the nose line, ears, the jaw. */
export const SAMPLE_LINES: ReadonlyArray<{ a: Pair; b: Pair }> = [
  { a: [[184, 262], [220, 262]], b: [[136, 252], [224, 252]] },
  { a: [[292, 262], [328, 262]], b: [[288, 252], [376, 252]] },
  { a: [[256, 272], [256, 408]], b: [[256, 272], [256, 350]] },
  { a: [[190, 176], [148, 58]], b: [[166, 138], [86, 52]] },
  { a: [[322, 176], [364, 58]], b: [[346, 138], [426, 52]] },
  { a: [[170, 372], [342, 372]], b: [[142, 398], [370, 398]] },
];

/** The sample's 4 x 4 grids: the interior points on the eyes, the nose, the ears' bases and the jaw (fox, owl). */
export function sampleGrids(): [number[], number[]] {
  const a = uniformMeshGrid([4, 4], 512, 512), b = Float64Array.from(a);
  // rows j = 1..3 of points i = 1..3, index 2 (5 j + i)
  const set = (g: Float64Array, j: number, points: Array<[number, number]>) => points.forEach(([x, y], n) => { g[2 * (5 * j + n + 1)] = x; g[2 * (5 * j + n + 1) + 1] = y; });
  set(a, 1, [[150, 122], [256, 150], [362, 122]]); set(b, 1, [[120, 112], [256, 140], [392, 112]]);
  set(a, 2, [[202, 262], [256, 300], [310, 262]]); set(b, 2, [[180, 252], [256, 290], [332, 252]]);
  set(a, 3, [[182, 394], [256, 404], [330, 394]]); set(b, 3, [[168, 372], [256, 350], [344, 372]]);
  return [Array.from(a), Array.from(b)];
}

/** The morph workspace's sample: the fox into the owl over 3 s, feature lines and a mesh both set up, t keyed 0 to 1. */
export function morphSampleProject(): Project {
  const base: Project = {
    version: PROJECT_VERSION, name: 'Fox into owl', fps: 24, durationSec: 3,
    objects: {}, paths: {}, cameras: {}, meshes: {}, deformers: {}, tracks: {}, strokes: {}, shapes: {}, lattices: {}, morphs: {}, solids: {},
  };
  const [gridA, gridB] = sampleGrids();
  return addMorph(base, {
    name: 'Fox into owl', width: 512, height: 512, imageA: { kind: 'sample', sample: 'fox' }, imageB: { kind: 'sample', sample: 'owl' },
    mode: 'features', cols: 4, rows: 4, gridA, gridB, lines: SAMPLE_LINES.map((l) => ({ a: l.a, b: l.b })), keyT: true,
  }).project;
}

/** An empty morph workspace: the two samples, no lines, a plain 4 x 4 grid, t at 1/2. */
export function emptyMorphProject(): Project {
  const base = { ...morphSampleProject(), name: 'Untitled', morphs: {}, tracks: {} };
  const grid = Array.from(uniformMeshGrid([4, 4], 512, 512));
  return addMorph(base, {
    name: 'Morph', width: 512, height: 512, imageA: { kind: 'sample', sample: 'fox' }, imageB: { kind: 'sample', sample: 'owl' },
    mode: 'features', cols: 4, rows: 4, gridA: grid, gridB: grid, lines: [], keyT: false,
  }).project;
}
