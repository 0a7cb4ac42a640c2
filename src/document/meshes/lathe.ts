import type { TriangleMesh } from '../../engine/index';

/**
 * A surface of revolution about +y: the profile's points (radius, height) from the bottom
 * pole to the top, turned through `around` steps. A profile point of radius 0 is a pole:
 * one vertex, closed with a fan, so the mesh is watertight and a warp's breadth-first search
 * walks across it. Triangles wind counter-clockwise seen from outside (the normal points away
 * from the axis, and down at the bottom pole).
 */
export function lathe(profile: ReadonlyArray<readonly [radius: number, height: number]>, around: number): TriangleMesh {
  const positions: number[] = [];
  const indices: number[] = [];
  const rowStart: number[] = [];
  for (const [radius, height] of profile) {
    rowStart.push(positions.length / 3);
    if (radius === 0) {
      positions.push(0, height, 0);
      continue;
    }
    for (let j = 0; j < around; j++) {
      const angle = (2 * Math.PI * j) / around;
      positions.push(radius * Math.cos(angle), height, radius * Math.sin(angle));
    }
  }
  for (let r = 0; r + 1 < profile.length; r++) {
    const lowPole = profile[r]![0] === 0, highPole = profile[r + 1]![0] === 0;
    const a = rowStart[r]!, b = rowStart[r + 1]!;
    for (let j = 0; j < around; j++) {
      const j1 = (j + 1) % around;
      if (lowPole && highPole) break;
      if (lowPole) indices.push(a, b + j, b + j1);
      else if (highPole) indices.push(a + j, b, a + j1);
      else indices.push(a + j, b + j, b + j1, a + j, b + j1, a + j1);
    }
  }
  return { positions: Float64Array.from(positions), indices: Uint32Array.from(indices) };
}

/** `count` + 1 heights from `from` to `to`, the profile's rows along a straight stretch. */
export function steps(from: number, to: number, count: number): number[] {
  return Array.from({ length: count + 1 }, (_, i) => from + ((to - from) * i) / count);
}
