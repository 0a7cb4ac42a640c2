/**
 * The morph section of npm run bench (issue 13's goals): a Beier-Neely morph of two 512 x 512
 * images with 10 line pairs (two warps and the dissolve, morphImages: the per-pixel weights,
 * which depend only on the interpolated lines, shared by both warps) side by side with the
 * formula written naively (the paper's pseudocode per pixel: { x, y } objects, Math.pow for
 * every weight, two separate warps, then the dissolve); a 20-line warpImageByFeatures beside
 * the naive warp alone; and Smythe's two-pass mesh warp of a 512 x 512 image with a 10 x 10
 * grid beside the two passes written naively (bench/meshNaive.ts). The images are made here (a gradient with discs, a checkerboard with a ring). The
 * engine and the naive side must give the same pixels first, or the run fails; goals are
 * reported, never asserted.
 */
import {
  morphImages, uniformMeshGrid, warpImageByFeatures, warpImageByMesh, type FeatureLine, type Image2D,
} from '../src/engine/index';
import { compareMany, met, mulberry32, printGrid, sci, times } from './harness';
import { naiveMeshWarp } from './meshNaive';

const SIZE = 512;
const MORPH_GOAL_MS = 80;
const MESH_GOAL_MS = 30;
const AGREEMENT = 1e-5;                    // max |ours - naive| per channel (Float32 results)
const OPTIONS = { a: 2, b: 1.5, p: 0.5 };
const TIMING = { warmupMs: 200, roundMs: 150, rounds: 5 };
/** The band of rows the naive side computes (and the results are compared on): through the features. */
const ROWS = [200, 264] as const;
const BAND = SIZE * (ROWS[1] - ROWS[0]), PIXELS = SIZE * SIZE;

const ms = (x: number) => (x >= 100 ? `${x.toFixed(0)} ms` : `${x.toFixed(2)} ms`);

function paint(shader: (x: number, y: number) => [number, number, number, number]): Image2D {
  const data = new Float32Array(4 * SIZE * SIZE);
  for (let j = 0; j < SIZE; j++) {
    for (let i = 0; i < SIZE; i++) data.set(shader(i + 0.5, j + 0.5), 4 * (j * SIZE + i));
  }
  return { width: SIZE, height: SIZE, data };
}

const imageA = paint((x, y) => {
  const eye = Math.hypot(x - 190, y - 200) < 30 || Math.hypot(x - 320, y - 200) < 30 ? 1 : 0;
  return [x / SIZE, eye, y / SIZE, 1];
});
const imageB = paint((x, y) => {
  const ring = Math.abs(Math.hypot(x - 256, y - 280) - 120) < 12 ? 1 : 0;
  const check = (Math.floor(x / 32) + Math.floor(y / 32)) % 2;
  return [ring, 0.5 * check, 1 - x / SIZE, 1];
});

function randomLines(count: number, seed: number): [FeatureLine[], FeatureLine[]] {
  const random = mulberry32(seed), a: FeatureLine[] = [], b: FeatureLine[] = [];
  for (let k = 0; k < count; k++) {
    const x = 60 + 390 * random(), y = 60 + 390 * random(), angle = 2 * Math.PI * random(), len = 30 + 80 * random();
    const dx = len * Math.cos(angle), dy = len * Math.sin(angle), jx = 30 * (random() - 0.5), jy = 30 * (random() - 0.5);
    a.push({ p: [x, y], q: [x + dx, y + dy] });
    b.push({ p: [x + jx, y + jy], q: [x + dx + jx * 0.5, y + dy - jy * 0.5] });
  }
  return [a, b];
}

interface V { x: number; y: number }

/** Bilinear, clamped at the border, one channel at a time (what one writes first). */
function naiveSample(img: Image2D, x: number, y: number, c: number): number {
  const fx = Math.min(Math.max(x - 0.5, 0), img.width - 1), fy = Math.min(Math.max(y - 0.5, 0), img.height - 1);
  const i0 = Math.floor(fx), j0 = Math.floor(fy), i1 = Math.min(i0 + 1, img.width - 1), j1 = Math.min(j0 + 1, img.height - 1);
  const ax = fx - i0, ay = fy - j0, at = (i: number, j: number) => img.data[4 * (j * img.width + i) + c]!;
  return (1 - ay) * ((1 - ax) * at(i0, j0) + ax * at(i1, j0)) + ay * ((1 - ax) * at(i0, j1) + ax * at(i1, j1));
}

/**
 * The paper's pseudocode, per pixel and line: u, v, X'_i, the weight by Math.pow; a new image
 * out, rows [ROWS[0], ROWS[1]) of it computed (the naive side is timed per pixel on a band).
 */
function naiveWarp(img: Image2D, source: FeatureLine[], target: FeatureLine[]): Image2D {
  const out: Image2D = { width: img.width, height: img.height, data: new Float32Array(img.data.length) };
  const { a, b, p } = OPTIONS;
  for (let j = ROWS[0]; j < ROWS[1]; j++) {
    for (let i = 0; i < img.width; i++) {
      const X: V = { x: i + 0.5, y: j + 0.5 };
      const dsum: V = { x: 0, y: 0 };
      let weightsum = 0;
      for (let k = 0; k < target.length; k++) {
        const P: V = { x: target[k]!.p[0], y: target[k]!.p[1] }, Q: V = { x: target[k]!.q[0], y: target[k]!.q[1] };
        const P2: V = { x: source[k]!.p[0], y: source[k]!.p[1] }, Q2: V = { x: source[k]!.q[0], y: source[k]!.q[1] };
        const d: V = { x: Q.x - P.x, y: Q.y - P.y }, d2: V = { x: Q2.x - P2.x, y: Q2.y - P2.y };
        const len = Math.hypot(d.x, d.y), len2 = Math.hypot(d2.x, d2.y);
        const u = ((X.x - P.x) * d.x + (X.y - P.y) * d.y) / (len * len);
        const v = ((X.x - P.x) * -d.y + (X.y - P.y) * d.x) / len;
        const Xi: V = { x: P2.x + u * d2.x + (v * -d2.y) / len2, y: P2.y + u * d2.y + (v * d2.x) / len2 };
        const dist = u < 0 ? Math.hypot(X.x - P.x, X.y - P.y) : u > 1 ? Math.hypot(X.x - Q.x, X.y - Q.y) : Math.abs(v);
        const weight = Math.pow(Math.pow(len, p) / (a + dist), b);
        dsum.x += (Xi.x - X.x) * weight; dsum.y += (Xi.y - X.y) * weight;
        weightsum += weight;
      }
      const S: V = { x: X.x + dsum.x / weightsum, y: X.y + dsum.y / weightsum };
      for (let c = 0; c < 4; c++) out.data[4 * (j * img.width + i) + c] = naiveSample(img, S.x, S.y, c);
    }
  }
  return out;
}

function naiveMorph(A: Image2D, B: Image2D, la: FeatureLine[], lb: FeatureLine[], t: number): Image2D {
  const mid = la.map((l, k) => ({
    p: [(1 - t) * l.p[0] + t * lb[k]!.p[0], (1 - t) * l.p[1] + t * lb[k]!.p[1]] as const,
    q: [(1 - t) * l.q[0] + t * lb[k]!.q[0], (1 - t) * l.q[1] + t * lb[k]!.q[1]] as const,
  }));
  const wa = naiveWarp(A, la, mid), wb = naiveWarp(B, lb, mid);
  for (let k = 0; k < wa.data.length; k++) wa.data[k] = (1 - t) * wa.data[k]! + t * wb.data[k]!;
  return wa;
}

/** Over the band of rows the naive side computes. */
function maxDiff(a: Float32Array, b: Float32Array): number {
  let worst = 0;
  for (let k = 4 * SIZE * ROWS[0]; k < 4 * SIZE * ROWS[1]; k++) worst = Math.max(worst, Math.abs(a[k]! - b[k]!));
  return worst;
}

/** A 10 x 10 grid over the image, interior points moved up to 0.3 of a cell (seeded). */
function movedGrid(cols: number, rows: number, seed: number): Float64Array {
  const random = mulberry32(seed), g = uniformMeshGrid([cols, rows], SIZE, SIZE);
  for (let j = 1; j < rows; j++) {
    for (let i = 1; i < cols; i++) {
      const k = 2 * (j * (cols + 1) + i);
      g[k] += 0.6 * (random() - 0.5) * (SIZE / cols);
      g[k + 1] += 0.6 * (random() - 0.5) * (SIZE / rows);
    }
  }
  return g;
}

export function morphBench(): void {
  console.log('\n--- morph: Beier-Neely morph of two 512 x 512 images, 10 line pairs; feature warp, 20 lines; two-pass mesh warp, 10 x 10 ---');
  const [la, lb] = randomLines(10, 11), [wa, wb] = randomLines(20, 12);
  const setup = { kind: 'features' as const, linesA: la, linesB: lb, ...OPTIONS };
  const out = { width: SIZE, height: SIZE, data: new Float32Array(4 * SIZE * SIZE) };
  const morphAgree = maxDiff(morphImages(imageA, imageB, setup, 0.4, out).data, naiveMorph(imageA, imageB, la, lb, 0.4).data);
  const warpAgree = maxDiff(warpImageByFeatures(imageA, wa, wb, OPTIONS, out).data, naiveWarp(imageA, wa, wb).data);
  const cols = 10, rows = 10, from = movedGrid(cols, rows, 5), to = movedGrid(cols, rows, 6);
  let meshIdentity = 0;
  warpImageByMesh(imageA, from, from, [cols, rows], out);
  for (let k = 0; k < out.data.length; k++) meshIdentity = Math.max(meshIdentity, Math.abs(out.data[k]! - imageA.data[k]!));
  const meshNaive = naiveMeshWarp(imageA, from, to, cols, rows).data;
  let meshAgree = 0;
  warpImageByMesh(imageA, from, to, [cols, rows], out);
  for (let k = 0; k < out.data.length; k++) meshAgree = Math.max(meshAgree, Math.abs(out.data[k]! - meshNaive[k]!));
  const ok = morphAgree <= AGREEMENT && warpAgree <= AGREEMENT && meshIdentity <= 1e-6 && meshAgree <= AGREEMENT;
  printGrid('18. Same results (correctness; a NO fails the run)', ['measure', 'value', 'goal', 'met?'], [
    ['morphImages (features, t = 0.4) vs the naive morph: max |difference|', sci(morphAgree), `<= ${sci(AGREEMENT)}`, met(morphAgree <= AGREEMENT)],
    ['warpImageByFeatures (20 lines) vs the naive warp: max |difference|', sci(warpAgree), `<= ${sci(AGREEMENT)}`, met(warpAgree <= AGREEMENT)],
    ['warpImageByMesh with equal 10 x 10 grids vs the image: max |difference|', sci(meshIdentity), '<= 1e-6', met(meshIdentity <= 1e-6)],
    ['warpImageByMesh (10 x 10, moved grids) vs the naive two passes: max |difference|', sci(meshAgree), `<= ${sci(AGREEMENT)}`, met(meshAgree <= AGREEMENT)],
  ], ['lines: seeded, 30..110 pixels long, the partners moved up to 15 pixels; a = 2, b = 1.5, p = 0.5.']);
  if (!ok) {
    console.error('\nFAIL (section 18): the engine and the naive formula do not give the same pixels, so no comparison would be fair.');
    process.exitCode = 1;
    return;
  }
  // ns a pixel, times the pixels of the whole image: ms for 512 x 512
  const whole = (x: number) => (x * PIXELS) / 1e6;
  const [tMorph, tNaiveMorph] = compareMany([
    { ops: PIXELS, run: () => morphImages(imageA, imageB, setup, 0.4, out).data[0]! },
    { ops: BAND, run: () => naiveMorph(imageA, imageB, la, lb, 0.4).data[0]! },
  ], { warmupMs: 300, roundMs: 200, rounds: 5 }).map(whole);
  const [tWarp, tNaiveWarp, tGeneral] = compareMany([
    { ops: PIXELS, run: () => warpImageByFeatures(imageA, wa, wb, OPTIONS, out).data[0]! },
    { ops: BAND, run: () => naiveWarp(imageA, wa, wb).data[0]! },
    { ops: PIXELS, run: () => warpImageByFeatures(imageA, wa, wb, { ...OPTIONS, b: 1.3 }, out).data[0]! },
  ], { warmupMs: 300, roundMs: 200, rounds: 5 }).map(whole);
  printGrid('19. Feature-line morph and warp, 512 x 512 (ms)', ['measure', 'inbetween', 'naive', 'naive/ours', 'goal', 'met?'], [
    ['morphImages, 10 line pairs (two warps + the dissolve)', ms(tMorph!), ms(tNaiveMorph!), times(tNaiveMorph! / tMorph!), `<= ${MORPH_GOAL_MS} ms`, met(tMorph! <= MORPH_GOAL_MS)],
    ['warpImageByFeatures, 20 line pairs', ms(tWarp!), ms(tNaiveWarp!), times(tNaiveWarp! / tWarp!), 'info', '-'],
    ['  the same with b = 1.3 (not a multiple of 1/2: exp(b ln r) a weight)', ms(tGeneral!), '-', '-', 'info', '-'],
  ], [
    `naive timed per pixel on rows ${ROWS[0]}..${ROWS[1] - 1} (where the lines are), scaled to the whole image; the results compared on that band.`,
    'b = 1.5 (a multiple of 1/2) takes the weights as powers times one sqrt; Math.pow costs ~100 ns a call on this node.',
    'median of interleaved rounds of process CPU time after warm-up (bench/harness.ts).',
    'naive: the paper\'s per-pixel pseudocode with { x, y } objects, Math.pow twice a weight, a new image a warp, two warps then the dissolve.',
  ]);
  const [tMesh, tNaiveMesh, tMeshMorph] = compareMany([
    { ops: 1, run: () => warpImageByMesh(imageA, from, to, [cols, rows], out).data[0]! },
    { ops: 1, run: () => naiveMeshWarp(imageA, from, to, cols, rows).data[0]! },
    { ops: 1, run: () => morphImages(imageA, imageB, { kind: 'mesh', grid: [cols, rows], gridA: from, gridB: to }, 0.4, out).data[0]! },
  ], TIMING).map((x) => x / 1e6);
  printGrid('20. Two-pass mesh warp, 512 x 512, 10 x 10 grid (ms)', ['measure', 'inbetween', 'naive', 'naive/ours', 'goal', 'met?'], [
    ['warpImageByMesh (x pass, y pass, area resampling)', ms(tMesh!), ms(tNaiveMesh!), times(tNaiveMesh! / tMesh!), `<= ${MESH_GOAL_MS} ms`, met(tMesh! <= MESH_GOAL_MS)],
    ['morphImages, mesh (two warps + the dissolve)', ms(tMeshMorph!), '-', '-', 'info', '-'],
  ], [
    'grids: uniform 10 x 10 with interior points moved up to 0.3 of a cell (seeded).',
    'naive (bench/meshNaive.ts): closures over { x, y } points, bisection for every crossing and pixel boundary, prefix sums a line and channel.',
  ]);
}

// npx tsx bench/morph.ts runs this section alone
if (process.argv[1]?.endsWith('morph.ts')) morphBench();
