import { describe, expect, it } from 'vitest';
import { createFfd, createLattice } from '../../src/engine/index';
import { bindGpuLattice, ffdGlsl, registeredStu, useGpu, type PlainLattice } from '../../src/preview/ffdGpu';

const doc = (divisions: [number, number, number]): PlainLattice => {
  const lattice = createLattice({ origin: [-1, 0, -1], axes: [[2, 0, 0], [0.2, 4, 0], [0, 0, 2]], divisions });
  return { id: 'l', name: 'L', enabled: true, kind: 'lattice', origin: [-1, 0, -1], axes: [[2, 0, 0], [0.2, 4, 0], [0, 0, 2]], divisions, points: Array.from(lattice.restPoints), parentId: null, join: null };
};

describe('preview/ffdGpu', () => {
  it('registers like the engine: (s, t, u) inside, clamped into [0, 1]; outside marked -1 exactly where createFfd leaves vertices out', () => {
    const positions = Float64Array.from([0, 2, 0, -1, 0, -1, 1.2, 4, 1, 3, 1, 0, 0, -0.5, 0, 0.1, 2, 1.0000000000001]);
    const lattice = createLattice({ origin: [-1, 0, -1], axes: [[2, 0, 0], [0.2, 4, 0], [0, 0, 2]], divisions: [2, 3, 1] });
    const stu = registeredStu(lattice, positions);
    const outside = new Set(createFfd(lattice, positions).outside);
    for (let v = 0; v < positions.length / 3; v++) {
      if (outside.has(v)) expect([...stu.subarray(3 * v, 3 * v + 3)]).toEqual([-1, -1, -1]);
      else for (const x of stu.subarray(3 * v, 3 * v + 3)) expect(x >= 0 && x <= 1).toBe(true);
    }
    expect(outside.size).toBe(2);
    // the corner P0 + S + T + U registers at (1, 1, 1)
    expect([...stu.subarray(6, 9)].map((x) => Math.round(x * 1e6) / 1e6)).toEqual([1, 1, 1]);
  });

  it('the shader has one ffdD entry a control point, every one used, and the registration rows invert the axes', () => {
    const glsl = ffdGlsl(2, 3, 1);
    expect(glsl).toContain('uniform vec3 ffdD[24]');
    for (let p = 0; p < 24; p++) expect(glsl).toContain(`ffdD[${p}]`);
    // the declaration, then each point twice (its u weight and its u derivative's), none past the last
    expect(glsl.split('ffdD[').length - 1).toBe(1 + 2 * 24);
    const binding = bindGpuLattice(doc([2, 3, 1]), new Float64Array(3));
    const r = binding.uniforms.ffdR.value.elements; // column-major: r[c * 3 + row]
    // row s of d(s,t,u)/dP dotted with S is 1, with T and U 0 (and likewise for t, u)
    const axes = [[2, 0, 0], [0.2, 4, 0], [0, 0, 2]];
    for (let row = 0; row < 3; row++) {
      for (let a = 0; a < 3; a++) {
        const dot = axes[a]!.reduce((s, x, c) => s + r[c * 3 + row]! * x, 0);
        expect(dot).toBeCloseTo(row === a ? 1 : 0, 6);
      }
    }
  });

  it('the points as moves from rest; the GPU only where the rule and the uniforms allow', () => {
    const d = doc([3, 3, 3]);
    const binding = bindGpuLattice(d, new Float64Array(3));
    const moved = [...d.points];
    moved[5] = moved[5]! + 0.25;
    binding.setPoints(moved);
    expect(binding.uniforms.ffdD.value[5]).toBeCloseTo(0.25, 6);
    expect(binding.uniforms.ffdD.value.reduce((s, x) => s + Math.abs(x), 0)).toBeCloseTo(0.25, 6);
    expect(useGpu('auto', 99_999, d, 1024)).toBe(false);
    expect(useGpu('auto', 100_000, d, 1024)).toBe(true);
    expect(useGpu('gpu', 10, d, 1024)).toBe(true);
    expect(useGpu('cpu', 2_000_000, d, 1024)).toBe(false);
    // 343 points need more uniform vectors than a minimal WebGL 2 (256) offers
    expect(useGpu('gpu', 10, doc([6, 6, 6]), 256)).toBe(false);
  });
});
