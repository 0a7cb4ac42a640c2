/**
 * Smythe's two-pass mesh warp written the way one writes it first, for the bench's ratio
 * (bench/morph.ts): the grid curves and the curves through the crossings as closures over
 * { x, y } points, every crossing and every output pixel boundary found by bisection over the
 * whole curve (60 halvings, no warm start), prefix sums in a new array a scan line and channel, a new image
 * a pass. The same mathematics as src/engine/morph/mesh.ts (uniform Catmull-Rom with reflected
 * ends, the auxiliary grid, x pass then y pass, area resampling), so the two give the same
 * pixels to Float32 rounding and the bisection's 1e-18 of the index.
 */
import type { Image2D } from '../src/engine/index';

interface P { x: number; y: number }

/** The uniform Catmull-Rom curve through values v[0..n] with reflected ends, at global u in [0, n]. */
function catmullRom(v: number[]): (u: number) => number {
  const n = v.length - 1;
  const at = (k: number) => (k < 0 ? 2 * v[0]! - v[1]! : k > n ? 2 * v[n]! - v[n - 1]! : v[k]!);
  return (u) => {
    const k = Math.min(n - 1, Math.max(0, Math.floor(u))), s = u - k;
    const p0 = at(k - 1), p1 = at(k), p2 = at(k + 1), p3 = at(k + 2);
    return 0.5 * (2 * p1 + s * (p2 - p0 + s * (2 * p0 - 5 * p1 + 4 * p2 - p3 + s * (-p0 + 3 * p1 - 3 * p2 + p3))));
  };
}

/** The u in [0, n] where the increasing f reaches target, by bisection (clamped at the ends). */
function bisect(f: (u: number) => number, n: number, target: number): number {
  let lo = 0, hi = n;
  if (f(lo) >= target) return lo;
  if (f(hi) <= target) return hi;
  for (let it = 0; it < 60; it++) {
    const mid = 0.5 * (lo + hi);
    if (f(mid) < target) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/**
 * One pass over `lines` scan lines of n pixels (pixel q of line L read by at(L, q)); curves[c]
 * gives, along the curve's parameter, the coordinate across the lines and the input and output
 * positions along them.
 */
function naivePass(src: Image2D, lines: number, n: number, horizontal: boolean,
                   curves: Array<{ across: (u: number) => number; input: (u: number) => number; output: (u: number) => number; segments: number }>): Image2D {
  const out: Image2D = { width: src.width, height: src.height, data: new Float32Array(src.data.length) };
  const index = (L: number, q: number) => 4 * (horizontal ? L * src.width + q : q * src.width + L);
  for (let L = 0; L < lines; L++) {
    const input: number[] = [], output: number[] = [];
    for (const c of curves) {
      const u = bisect(c.across, c.segments, L + 0.5);
      input.push(c.input(u)); output.push(c.output(u));
    }
    const F = catmullRom(input), G = catmullRom(output), m = curves.length - 1;
    const xs: number[] = [];
    for (let b = 0; b <= n; b++) xs.push(F(bisect(G, m, b)));
    for (let ch = 0; ch < 4; ch++) {
      const prefix = [0];
      for (let q = 0; q < n; q++) prefix.push(prefix[q]! + src.data[index(L, q) + ch]!);
      const integral = (x: number) => {
        if (x <= 0) return x * src.data[index(L, 0) + ch]!;
        if (x >= n) return prefix[n]! + (x - n) * src.data[index(L, n - 1) + ch]!;
        const q = Math.floor(x);
        return prefix[q]! + (x - q) * src.data[index(L, q) + ch]!;
      };
      for (let b = 1; b <= n; b++) {
        const x0 = xs[b - 1]!, x1 = xs[b]!, w = x1 - x0;
        const value = Math.abs(w) > 1e-9 ? (integral(x1) - integral(x0)) / w
          : src.data[index(L, Math.min(n - 1, Math.max(0, Math.floor(x0)))) + ch]!;
        out.data[index(L, b - 1) + ch] = Math.min(1, Math.max(0, value));
      }
    }
  }
  return out;
}

/** warpImageByMesh, naively (no checks). */
export function naiveMeshWarp(img: Image2D, from: Float64Array, to: Float64Array, cols: number, rows: number): Image2D {
  const point = (g: Float64Array, i: number, j: number): P => ({ x: g[2 * (j * (cols + 1) + i)]!, y: g[2 * (j * (cols + 1) + i) + 1]! });
  const column = (g: Float64Array, i: number) => Array.from({ length: rows + 1 }, (_, j) => point(g, i, j));
  const row = (g: Float64Array, j: number) => Array.from({ length: cols + 1 }, (_, i) => point(g, i, j));
  const xPass = Array.from({ length: cols + 1 }, (_, i) => ({
    across: catmullRom(column(from, i).map((p) => p.y)), input: catmullRom(column(from, i).map((p) => p.x)),
    output: catmullRom(column(to, i).map((p) => p.x)), segments: rows,
  }));
  const mid = naivePass(img, img.height, img.width, true, xPass);
  const yPass = Array.from({ length: rows + 1 }, (_, j) => ({
    across: catmullRom(row(to, j).map((p) => p.x)), input: catmullRom(row(from, j).map((p) => p.y)),
    output: catmullRom(row(to, j).map((p) => p.y)), segments: cols,
  }));
  return naivePass(mid, img.width, img.height, false, yPass);
}
