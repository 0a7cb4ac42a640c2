import type { MorphDoc, MorphSide } from '../../../document/index';

/** The field is computed on a grid this many times coarser than the working pixels (drawn smoothed). */
const COARSE = 4;
/** Line colours by index: the same hue on A and B for a pair. */
export const lineHue = (n: number) => (n * 137.508) % 360;

/**
 * Beier and Neely's field of influence on one picture, into `canvas`: at each point the
 * weight (|Q - P|^p / (a + dist))^b of every line of that side (the features.ts formula, the
 * side's own lines as the target), shown as the colour of the line that weighs most there, its
 * opacity that line's share of the sum; with a line selected, only its share (how much of the
 * picture moves with it), in orange.
 */
export function drawInfluence(canvas: HTMLCanvasElement, morph: MorphDoc, side: MorphSide, selected: string | null): void {
  const W = Math.max(1, Math.round(morph.width / COARSE)), H = Math.max(1, Math.round(morph.height / COARSE));
  canvas.width = W; canvas.height = H;
  const context = canvas.getContext('2d')!;
  const image = context.createImageData(W, H);
  const lines = morph.lines.map((l) => l[side]);
  const only = selected === null ? -1 : morph.lines.findIndex((l) => l.id === selected);
  // the selected line's field in the selection's orange; else each line's own hue (the view draws the lines in it)
  const rgb = lines.map((_, n) => (n === only ? [255, 146, 43] as [number, number, number] : hsl(lineHue(n))));
  for (let j = 0; j < H; j++) {
    for (let i = 0; i < W; i++) {
      const x = (i + 0.5) * COARSE, y = (j + 0.5) * COARSE;
      let sum = 0, best = 0, bestAt = -1, mine = 0;
      lines.forEach(([p, q], n) => {
        const dx = q[0] - p[0], dy = q[1] - p[1], len2 = dx * dx + dy * dy, len = Math.sqrt(len2);
        const u = ((x - p[0]) * dx + (y - p[1]) * dy) / len2, v = ((y - p[1]) * dx - (x - p[0]) * dy) / len;
        const dist = u < 0 ? Math.hypot(x - p[0], y - p[1]) : u > 1 ? Math.hypot(x - q[0], y - q[1]) : Math.abs(v);
        const w = Math.pow(Math.pow(len, morph.p) / (morph.a + dist), morph.b);
        sum += w;
        if (w > best) { best = w; bestAt = n; }
        if (n === only) mine = w;
      });
      const k = 4 * (j * W + i);
      const n = only >= 0 ? only : bestAt, share = sum > 0 ? (only >= 0 ? mine : best) / sum : 0;
      if (n < 0) continue;
      image.data[k] = rgb[n]![0]; image.data[k + 1] = rgb[n]![1]; image.data[k + 2] = rgb[n]![2];
      image.data[k + 3] = Math.round(200 * share);
    }
  }
  context.putImageData(image, 0, 0);
}

function hsl(h: number): [number, number, number] {
  const f = (n: number) => { const k = (n + h / 30) % 12; return Math.round(255 * (0.55 - 0.45 * Math.max(-1, Math.min(k - 3, 9 - k, 1)))); };
  return [f(0), f(8), f(4)];
}
