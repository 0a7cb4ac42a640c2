import type { TriangleMesh } from '../../engine/index';

/**
 * A mesh as Wavefront OBJ text: `v x y z` lines, then `f a b c` (1-based, counter-clockwise
 * seen from outside, as OBJ expects). Numbers to 6 decimals, which round-trip a sample's
 * vertices well inside a warp's weld tolerance.
 */
export function objText(mesh: TriangleMesh, name: string): string {
  const lines = [`# ${name}, made by inbetween (procedural geometry)`, `o ${name.replace(/\s+/g, '_')}`];
  const p = mesh.positions;
  for (let i = 0; i < p.length; i += 3) lines.push(`v ${fixed(p[i]!)} ${fixed(p[i + 1]!)} ${fixed(p[i + 2]!)}`);
  const f = mesh.indices;
  for (let i = 0; i < f.length; i += 3) lines.push(`f ${f[i]! + 1} ${f[i + 1]! + 1} ${f[i + 2]! + 1}`);
  return `${lines.join('\n')}\n`;
}

function fixed(x: number): string {
  const text = x.toFixed(6).replace(/\.?0+$/, '');
  return text === '-0' ? '0' : text;
}
