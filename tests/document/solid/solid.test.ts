import { describe, expect, it } from 'vitest';
import {
  addSolid, emptySolidProject, evaluateProject, firstSolid, migrate, PROJECT_VERSION, projectAt, sampleProject, serializeProject, setSolidMethod, setSolidOptions,
  setSolidShape, setSolidWeight, replaySolidEdit, addSolidShape, removeSolidShape, moveSolidShape, setSolidKeyTime, resolveKeyTimes, solidTiming, setSolidCenter, setSolidAxis, primeSolidCorrespondence, solidToTransfer, solidResultIfMade, onSolidCorrespondence, solidAt, solidPositionsAt, solidResultOf, solidSampleProject, solidCorrespondence, solidSchema, validateProject, withCorrespondence, type Project,
} from '../../../src/document/index';
import { shapeSample } from '../../../src/document/meshes/shapeSamples';

const project = (r: { project: Project } | { refusal: string }): Project => {
  if ('refusal' in r) throw new Error(r.refusal);
  return r.project;
};

describe('document/schema/solid', () => {
  describe('solidSchema', () => {
    const solid = firstSolid(solidSampleProject())!;
    it('takes the sample solid, refuses bad numbers and too few shapes with the field named', () => {
      expect(solidSchema.safeParse(solid).success).toBe(true);
      const issue = (change: object) => {
        const r = solidSchema.safeParse({ ...solid, ...change });
        return r.success ? null : `${r.error.issues[0]!.path.join('.')}: ${r.error.issues[0]!.message}`;
      };
      expect(issue({ latitudes: 1 })).toBe('latitudes: must be at least 2');
      expect(issue({ rays: 3.5 })).toBe('rays: must be a whole number');
      expect(issue({ t: -0.1 })).toBe('t: must lie in [0, 1]');
      expect(issue({ shapes: solid.shapes.slice(0, 1) })).toMatch(/^shapes: must hold two shapes or more for the radial method/);
      expect(issue({ method: 'sphere', shapes: [...solid.shapes, solid.shapes[0]] })).toMatch(/^shapes: must hold exactly two shapes for the sphere method/);
      expect(issue({ method: 'blend', shapes: solid.shapes.slice(0, 1) })).toBeNull();
    });
  });
});

describe('document/migrations', () => {
  describe('migrate (7 -> 8)', () => {
    it('opens a version-7 file with an empty solids collection, everything else as it was', () => {
      const v8 = JSON.parse(serializeProject(sampleProject()));
      expect(v8.version).toBe(PROJECT_VERSION);
      const { solids: _, ...rest } = v8;
      const v7 = { ...rest, version: 7 };
      expect(migrate(v7)).toEqual({ ...v8, solids: {} });
      expect(validateProject(v7).ok).toBe(true);
    });
  });
});

describe('document/commands/solid', () => {
  const base = solidSampleProject();
  const id = firstSolid(base)!.id;

  describe('setSolidOptions', () => {
    it('refuses out-of-range numbers in words naming the field, the project as it was', () => {
      expect(setSolidOptions(base, id, { latitudes: 1000 })).toEqual({ refusal: 'latitudes must be at most 256' });
      expect(setSolidOptions(base, id, { t: 2 })).toEqual({ refusal: 't must lie in [0, 1]' });
      expect(setSolidOptions(base, 'nope', { t: 0.2 })).toEqual({ refusal: 'there is no solid "nope"' });
    });
  });

  describe('withCorrespondence', () => {
    it('refuses radial rays on the mug (no kernel point), naming the shape, and takes the sphere merge of it', () => {
      const mug = setSolidShape(base, id, 1, { kind: 'sample', sample: 'mug', detail: 1 });
      const refused = withCorrespondence(mug, id);
      expect(refused).toEqual({ refusal: expect.stringMatching(/^Radial rays refused: shape 2 \(Mug\) has no kernel point/) });
      const sphere = withCorrespondence(setSolidMethod(project(mug), id, 'sphere'), id);
      expect('project' in sphere).toBe(true);
    });

    it('refuses blend shapes of two topologies, saying both counts', () => {
      expect(withCorrespondence(setSolidMethod(base, id, 'blend'), id)).toEqual({ refusal: expect.stringMatching(/^Blend shapes refused: shape 2 \(Cube\) has \d+ vertices and \d+ triangles, shape 1 \(Blob\)/) });
    });
  });

  describe('setSolidShape', () => {
    it('a face first brings a weight per blend-shape target; dropping it drops the weights and their tracks', () => {
      let p = project(setSolidShape(base, id, 0, { kind: 'sample', sample: 'face', detail: 1 }));
      expect(firstSolid(p)!.weights).toEqual([0, 0, 0]);
      p = project(setSolidWeight(p, id, 1, 0.7));
      expect(firstSolid(p)!.weights).toEqual([0, 0.7, 0]);
      expect(setSolidWeight(p, id, 3, 0.5)).toEqual({ refusal: 'weight 4 is not there (the first shape has 3 blend-shape targets)' });
      expect(setSolidWeight(p, id, 0, 1.5)).toEqual({ refusal: 'weight 1 must lie in [0, 1]' });
      const track = { id: 'w', target: { collection: 'solids' as const, recordId: id, field: 'weights.2' }, keys: [{ id: 'k', timeSec: 0, value: 1, interpolation: 'linear' as const, handleType: 'vector' as const, inHandle: null, outHandle: null }] };
      p = { ...p, tracks: { ...p.tracks, w: track } };
      expect(validateProject(JSON.parse(serializeProject(p))).ok).toBe(true);
      p = project(setSolidShape(p, id, 0, { kind: 'sample', sample: 'sphere', detail: 1 }));
      expect(firstSolid(p)!.weights).toEqual([]);
      expect(p.tracks.w).toBeUndefined();
      expect(validateProject(JSON.parse(serializeProject(p))).ok).toBe(true);
    });
  });
});

describe('document/commands/solid (jobs)', () => {
  describe('replaySolidEdit', () => {
    const base = solidSampleProject();
    const id = firstSolid(base)!.id;
    it('applies only what the edit changed: t set while the job ran stays, the new method and shapes arrive', () => {
      const after = project(setSolidShape(project(setSolidMethod(base, id, 'sphere')), id, 1, { kind: 'sample', sample: 'mug', detail: 2 }));
      // meanwhile the user typed t = 0.8 and renamed it
      const current = project(setSolidOptions(base, id, { t: 0.8, name: 'Mine' }));
      const replayed = replaySolidEdit(current, base, after, id)!;
      const solid = firstSolid(replayed)!;
      expect(solid.t).toBe(0.8);
      expect(solid.name).toBe('Mine');
      expect(solid.method).toBe('sphere');
      // the edit's own shapes list (the object its correspondence is remembered by)
      expect(solid.shapes).toBe(firstSolid(after)!.shapes);
      expect(replayed.tracks).toBe(current.tracks);
      expect(validateProject(JSON.parse(serializeProject(replayed))).ok).toBe(true);
    });
    it('drops the tracks the edit dropped (a face\'s weights) and keeps a track keyed meanwhile; null when the solid is gone', () => {
      const face = project(setSolidShape(base, id, 0, { kind: 'sample', sample: 'face', detail: 1 }));
      const key = { id: 'k', timeSec: 0, value: 1, interpolation: 'linear' as const, handleType: 'vector' as const, inHandle: null, outHandle: null };
      const withW = { ...face, tracks: { ...face.tracks, w: { id: 'w', target: { collection: 'solids' as const, recordId: id, field: 'weights.0' }, keys: [key] } } };
      const after = project(setSolidShape(withW, id, 0, { kind: 'sample', sample: 'blob', detail: 2 }));
      const current = { ...withW, tracks: { ...withW.tracks, n: { id: 'n', target: { collection: 'solids' as const, recordId: id, field: 't' }, keys: [key] } } };
      const replayed = replaySolidEdit(current, withW, after, id)!;
      expect(Object.keys(replayed.tracks).sort()).toEqual([...Object.keys(base.tracks), 'n'].sort());
      expect(firstSolid(replayed)!.weights).toEqual([]);
      expect(replaySolidEdit({ ...current, solids: {} }, withW, after, id)).toBeNull();
    });
  });
});

describe('document/evaluate/solid', () => {
  describe('solidResultOf', () => {
    it('radial: both shapes as one UV sphere of rays (2 + L M vertices, 2 L M triangles)', () => {
      const solid = firstSolid(solidSampleProject())!;
      const made = solidResultOf(solid);
      if (!made.ok) throw new Error(made.refusal);
      const { latitudes: L, longitudes: M } = solid;
      expect(made.value.keys.map((k) => k.length)).toEqual([3 * (2 + L * M), 3 * (2 + L * M)]);
      expect(made.value.indices.length).toBe(3 * 2 * L * M);
    });

    it('is memoized on the shapes: a new t is the same correspondence; a new method another', () => {
      const p = solidSampleProject(), id = firstSolid(p)!.id;
      const moved = project(setSolidOptions(p, id, { t: 0.9 }));
      expect(solidResultOf(firstSolid(moved)!)).toBe(solidResultOf(firstSolid(p)!));
      expect(solidResultOf(firstSolid(project(setSolidMethod(p, id, 'axial')))!)).not.toBe(solidResultOf(firstSolid(p)!));
    });

    it('sphere merge of the sphere and the cube: every original vertex kept, new vertices after the first shape\'s', () => {
      const p = project(setSolidMethod(emptySolidProject(), firstSolid(emptySolidProject())!.id, 'sphere'));
      const made = solidResultOf(firstSolid(p)!);
      if (!made.ok) throw new Error(made.refusal);
      const a = shapeSample('sphere', 2).mesh;
      expect(made.value.firstNew).toBe(a.positions.length / 3);
      expect(Array.from(made.value.keys[0]!.subarray(0, a.positions.length))).toEqual(Array.from(a.positions));
      expect(made.value.keys[1]!.length).toBe(made.value.keys[0]!.length);
      // the new ones proper are the crossings: the merged count less both originals' (the first gains the second's and them)
      const b = shapeSample('cube', 2).mesh, total = made.value.keys[0]!.length / 3;
      expect(made.value.created).toBe(total - a.positions.length / 3 - b.positions.length / 3);
      expect(made.value.created).toBeGreaterThan(0);
      expect(made.value.addedTo).toEqual([total - a.positions.length / 3, total - b.positions.length / 3]);
      // rays: every vertex a sample, none an original's
      const radial = solidResultOf(firstSolid(emptySolidProject())!);
      if (!radial.ok) throw new Error(radial.refusal);
      expect(radial.value.created).toBe(radial.value.keys[0]!.length / 3);
      expect(radial.value.addedTo).toBeNull();
    });
  });

  describe('solidResultOf (axial, sheets)', () => {
    const pair = (a: 'vase' | 'sphere', b: 'bent-tube' | 'cube', method: 'axial' | 'sheets') => {
      const base = emptySolidProject(), id = firstSolid(base)!.id;
      let p = project(setSolidShape(base, id, 0, { kind: 'sample', sample: a, detail: 1 }));
      p = project(setSolidShape(p, id, 1, { kind: 'sample', sample: b, detail: 1 }));
      const made = solidResultOf(firstSolid(project(setSolidMethod(p, id, method)))!);
      if (!made.ok) throw new Error(made.refusal);
      return made.value;
    };
    it('axial: the vase and the bent tube along their own axes, slices x rays vertices each, the axes kept for the view', () => {
      const c = pair('vase', 'bent-tube', 'axial');
      expect(c.keys.map((k) => k.length)).toEqual([3 * 32 * 48, 3 * 32 * 48]);
      expect(c.axes[0]).toEqual(shapeSample('vase', 1).axis);
      expect(c.axes[1]).toEqual(shapeSample('bent-tube', 1).axis);
    });
    // sheets and the sphere merge of the pair take seconds on a loaded machine: a longer limit (nothing is timed)
    it('sheets: one topology, the first shape\'s vertices first and unchanged, fewer vertices than the sphere merge', () => {
      const c = pair('sphere', 'cube', 'sheets');
      const a = shapeSample('sphere', 1).mesh;
      expect(c.firstNew).toBe(a.positions.length / 3);
      expect(Array.from(c.keys[0]!.subarray(0, a.positions.length))).toEqual(Array.from(a.positions));
      expect(c.keys[1]!.length).toBe(c.keys[0]!.length);
      const b = shapeSample('cube', 1).mesh, total = c.keys[0]!.length / 3;
      expect(c.addedTo).toEqual([total - a.positions.length / 3, total - b.positions.length / 3]);
      expect(c.created).toBeLessThanOrEqual(Math.min(...c.addedTo!));
      const merged = solidResultOf({ ...firstSolid(emptySolidProject())!, method: 'sphere', shapes: firstSolid(emptySolidProject())!.shapes.map((s) => ({ ...s, source: { ...s.source, detail: 1 } as typeof s.source })) });
      if (!merged.ok) throw new Error(merged.refusal);
      expect(c.keys[0]!.length).toBeLessThan(merged.value.keys[0]!.length);
      expect(c.created).toBeLessThan(merged.value.created);
    }, 30_000);
  });

  describe('primeSolidCorrespondence', () => {
    it('takes what a worker sent (a structured clone of solidToTransfer) as the shapes\' correspondence: the same positions at every t', () => {
      const p = solidSampleProject(), solid = firstSolid(p)!;
      const here = solidResultOf(solid);
      const copy = structuredClone(solid.shapes);      // the worker's own records
      const sent = structuredClone(solidToTransfer(here));
      const solid2 = { ...solid, shapes: copy };
      expect(solidResultIfMade(solid2)).toBeUndefined();
      let heard = 0;
      const stop = onSolidCorrespondence(() => { heard++; });
      const taken = primeSolidCorrespondence(copy, solid.method, solid.latitudes, solid.longitudes, solid.slices, solid.rays, sent);
      stop();
      expect(heard).toBe(1);
      expect(solidResultIfMade(solid2)).toBe(taken);
      expect(solidResultOf(solid2)).toBe(taken);
      if (!here.ok || !taken.ok) throw new Error('refused');
      const a = new Float64Array(here.value.keys[0]!.length), b = new Float64Array(a.length);
      for (const t of [0, 0.3, 1]) expect(Array.from(solidPositionsAt(taken.value, t, [], b))).toEqual(Array.from(solidPositionsAt(here.value, t, [], a)));
      expect(primeSolidCorrespondence(copy, 'radial', 2, 3, 2, 3, { ok: false, refusal: 'no' })).toEqual({ ok: false, refusal: 'no' });
    });
  });

  describe('solidAt and solidPositionsAt', () => {
    it('t keyed 0 -> 1: the first shape at the start, the last at the end, halfway between in the middle', () => {
      const p = solidSampleProject(), solid = firstSolid(p)!;
      const made = solidResultOf(solid);
      if (!made.ok) throw new Error(made.refusal);
      const out = new Float64Array(made.value.keys[0]!.length);
      const at = (sec: number) => { const s = solidAt(p, solid, sec); return Array.from(solidPositionsAt(made.value, s.t, s.weights, out)); };
      expect(at(0)).toEqual(Array.from(made.value.keys[0]!));
      expect(at(p.durationSec)).toEqual(Array.from(made.value.keys[1]!));
      const mid = at(p.durationSec / 2);
      mid.forEach((x, i) => expect(x).toBeCloseTo((made.value.keys[0]![i]! + made.value.keys[1]![i]!) / 2, 12));
      // the solid's t is its own evaluation's, not projectAt's
      expect(projectAt(p, 1).solids).toBe(p.solids);
      expect(evaluateProject(p).project).toBe(p);
    });

    it('blend: the face with weight 1 of a target is that target', () => {
      const face = { kind: 'sample' as const, sample: 'face' as const, detail: 1 };
      let p = addSolid(emptySolidProject(), { name: 'Face', method: 'blend', keyT: false, sources: [face] }).project;
      const id = Object.keys(p.solids)[1]!;
      p = project(setSolidWeight(p, id, 0, 1));
      const solid = p.solids[id]!, made = solidResultOf(solid);
      if (!made.ok) throw new Error(made.refusal);
      const target = shapeSample('face', 1).targets![0]!.positions;
      const got = solidPositionsAt(made.value, solid.t, solid.weights, new Float64Array(target.length));
      got.forEach((x, i) => expect(x).toBeCloseTo(target[i]!, 12));
    });
  });
});

describe('document/schema/solid (key shapes)', () => {
  describe('resolveKeyTimes', () => {
    it('automatic: the first at 0, the last at 1, the ones between evenly between their set neighbours', () => {
      expect(resolveKeyTimes([], 3)).toEqual([0, 0.5, 1]);
      expect(resolveKeyTimes([], 1)).toEqual([0]);
      expect(resolveKeyTimes([null, 0.8], 4)).toEqual([0, 0.8, 0.9, 1]);
      expect(resolveKeyTimes([0.2, null, null, 0.5], 4).map((x) => +x.toFixed(12))).toEqual([0.2, 0.3, 0.4, 0.5]);
    });
  });
  describe('solidSchema', () => {
    it('opens a solid written before key times (no keyTimes, no temporal): all automatic, Catmull-Rom', () => {
      const p = JSON.parse(serializeProject(solidSampleProject()));
      for (const s of Object.values(p.solids) as Array<Record<string, unknown>>) { delete s.keyTimes; delete s.temporal; }
      const opened = validateProject(p);
      if (!opened.ok) throw new Error('refused');
      expect(firstSolid(opened.project)!.keyTimes).toEqual([]);
      expect(firstSolid(opened.project)!.temporal).toBe('catmull-rom');
    });
  });
});

describe('document/commands/solid (key shapes)', () => {
  const base = solidSampleProject();
  const id = firstSolid(base)!.id;
  const vase = { kind: 'sample' as const, sample: 'vase' as const, detail: 1 };
  const three = project(addSolidShape(base, id, vase));

  describe('addSolidShape, removeSolidShape, moveSolidShape', () => {
    it('appends a key, removes one with its key time, moves one while the key times stay with the places', () => {
      expect(firstSolid(three)!.shapes.map((s) => s.source.kind === 'sample' && s.source.sample)).toEqual(['blob', 'cube', 'vase']);
      let p = project(setSolidKeyTime(three, id, 1, 0.3));
      p = project(moveSolidShape(p, id, 2, 0));
      expect(firstSolid(p)!.shapes.map((s) => s.source.kind === 'sample' && s.source.sample)).toEqual(['vase', 'blob', 'cube']);
      expect(firstSolid(p)!.keyTimes).toEqual([null, 0.3]);
      p = project(removeSolidShape(p, id, 1));
      expect(firstSolid(p)!.shapes.length).toBe(2);
      expect(firstSolid(p)!.keyTimes).toEqual([null]);
      expect(moveSolidShape(p, id, 0, 2)).toEqual({ refusal: 'place 3 is not in the sequence (1 to 2)' });
      expect(removeSolidShape(p, id, 5)).toEqual({ refusal: 'shape 6 is not there (the solid has 2)' });
    });
    it('a face moved from first place takes its weights with it; the sphere merge refuses a third shape in words', () => {
      const face = { kind: 'sample' as const, sample: 'face' as const, detail: 1 };
      const p = project(addSolidShape(project(setSolidShape(base, id, 0, face)), id, face));
      expect(firstSolid(p)!.weights).toEqual([0, 0, 0]);
      // face, cube, face: the cube first has no targets; the face back first has its three
      const moved = project(moveSolidShape(p, id, 0, 1));
      expect(firstSolid(moved)!.weights).toEqual([]);
      expect(firstSolid(project(moveSolidShape(moved, id, 1, 0)))!.weights).toEqual([0, 0, 0]);
      expect(setSolidMethod(three, id, 'sphere')).toEqual({ refusal: 'shapes must hold exactly two shapes for the sphere method (it merges a pair)' });
    });
  });

  describe('setSolidKeyTime', () => {
    it('refuses a key time out of [0, 1] or out of order in words naming the shape; null is automatic again', () => {
      expect(setSolidKeyTime(three, id, 1, 1.5)).toEqual({ refusal: "shape 2's key time must lie in [0, 1]" });
      expect(setSolidKeyTime(three, id, 1, 1)).toEqual({ refusal: "shape 3's key time (1) must come after shape 2's (1): the keys run in their order along t" });
      expect(setSolidKeyTime(project(setSolidKeyTime(three, id, 2, 0.6)), id, 1, 0.7)).toEqual({ refusal: "shape 3's key time (0.6) must come after shape 2's (0.7): the keys run in their order along t" });
      const set = project(setSolidKeyTime(three, id, 1, 0.25));
      expect(firstSolid(set)!.keyTimes).toEqual([null, 0.25]);
      expect(firstSolid(project(setSolidKeyTime(set, id, 1, null)))!.keyTimes).toEqual([]);
    });
  });
});

describe('document/evaluate/solid (key shapes)', () => {
  describe('solidPositionsAt', () => {
    const base = solidSampleProject();
    const id = firstSolid(base)!.id;
    const three = project(setSolidKeyTime(project(addSolidShape(base, id, { kind: 'sample', sample: 'sphere', detail: 2 })), id, 1, 0.25));
    const solid = firstSolid(three)!;
    const made = solidResultOf(solid);
    if (!made.ok) throw new Error(made.refusal);
    const c = made.value, out = new Float64Array(c.keys[0]!.length);
    it('runs through every key at its key time, the ends before and after', () => {
      const timing = solidTiming(solid);
      expect(timing.times).toEqual([0, 0.25, 1]);
      for (const [t, k] of [[0, 0], [0.25, 1], [1, 2]] as const) {
        solidPositionsAt(c, t, [], out, timing).forEach((x, i) => expect(x).toBeCloseTo(c.keys[k]![i]!, 12));
      }
    });
    it('linear: halfway between two keys is their average; Catmull-Rom there is not (the third key bends it)', () => {
      const lin = Array.from(solidPositionsAt(c, 0.125, [], out, { ...solidTiming(solid), temporal: 'linear' }));
      lin.forEach((x, i) => expect(x).toBeCloseTo((c.keys[0]![i]! + c.keys[1]![i]!) / 2, 12));
      const cr = solidPositionsAt(c, 0.125, [], out, solidTiming(solid));
      const off = Math.max(...lin.map((x, i) => Math.abs(x - cr[i]!)));
      expect(off).toBeGreaterThan(1e-3);
    });
  });
});

describe('document/commands/solid (center and axis)', () => {
  const base = solidSampleProject();
  const id = firstSolid(base)!.id;

  describe('setSolidCenter', () => {
    it('rays from a typed center: the +z pole sample straight above it; a center outside refused in words naming the shape and the ray', () => {
      const moved = withCorrespondence(setSolidCenter(base, id, 1, [0.2, 1.1, -0.1]), id);
      const p = project(moved), made = solidResultOf(firstSolid(p)!);
      if (!made.ok) throw new Error(made.refusal);
      // vertex 0 is the ray along +z from the center: x and y are the center's
      expect(made.value.keys[1]![0]).toBeCloseTo(0.2, 12);
      expect(made.value.keys[1]![1]).toBeCloseTo(1.1, 12);
      expect(Array.from(made.value.centers[1]!)).toEqual([0.2, 1.1, -0.1]);
      const outside = withCorrespondence(setSolidCenter(base, id, 0, [6, 1, 0]), id);
      expect(outside).toEqual({ refusal: expect.stringMatching(/^Radial rays refused: shape 1 \(Blob\): .*ray/) });
      expect(firstSolid(project(setSolidCenter(p, id, 1, null)))!.shapes[1]!.center).toBeNull();
      expect(setSolidCenter(base, id, 4, [0, 0, 0])).toEqual({ refusal: 'shape 5 is not there (the solid has 2)' });
    });
  });

  describe('setSolidAxis', () => {
    const vase = { kind: 'sample' as const, sample: 'vase' as const, detail: 1 };
    const axial = project(setSolidMethod(project(setSolidShape(project(setSolidShape(base, id, 0, vase)), id, 1, vase)), id, 'axial'));
    it('slices along a typed axis; the orientation turns ray 0 of the first slice toward it', () => {
      for (const [orientation, zero] of [[[0, 0, 1], 0], [[1, 0, 0], 2]] as const) {
        const p = project(withCorrespondence(setSolidAxis(axial, id, 1, [[0, 0.3, 0], [0, 2.7, 0]], [...orientation]), id));
        const made = solidResultOf(firstSolid(p)!);
        if (!made.ok) throw new Error(made.refusal);
        expect(made.value.axes[1]).toEqual([[0, 0.3, 0], [0, 2.7, 0]]);
        const v0 = made.value.keys[1]!;
        // the first slice at the axis start, ray 0 along the orientation: the other horizontal coordinate 0
        expect(v0[1]).toBeCloseTo(0.3, 9);
        expect(Math.abs(v0[zero]!)).toBeLessThan(1e-9);
        expect(Math.abs(v0[2 - zero]!)).toBeGreaterThan(0.3);
      }
    });
    it('refuses an axis that starts where it ends and a zero orientation in words; a slice not star-shaped from the axis is the method\'s refusal', () => {
      expect(setSolidAxis(axial, id, 0, [[0, 1, 0], [0, 1, 0]])).toEqual({ refusal: 'shape 1 axis must not start where it ends' });
      expect(setSolidAxis(axial, id, 0, null, [0, 0, 0])).toEqual({ refusal: 'shape 1 orientation must not be the zero vector' });
      // an axis outside the vase: its slices do not hold their axis point
      expect(withCorrespondence(setSolidAxis(axial, id, 1, [[3, 0.3, 0], [3, 2.7, 0]]), id)).toEqual({ refusal: expect.stringMatching(/^Axial slices refused: shape 2 \(Vase\)/) });
    });
  });
});

describe('document/evaluate/solid (progress)', () => {
  describe('solidCorrespondence', () => {
    it('the sphere merge of the mug: its embedding, then the merge, the fraction rising to 1; remembered like one made without', () => {
      const base = emptySolidProject(), id = firstSolid(base)!.id;
      const p = project(setSolidMethod(project(setSolidShape(base, id, 0, { kind: 'sample', sample: 'mug', detail: 1 })), id, 'sphere'));
      const solid = structuredClone(firstSolid(p)!);
      const heard: Array<[string, number]> = [];
      const made = solidCorrespondence(solid.shapes, solid.method, solid.latitudes, solid.longitudes, solid.slices, solid.rays, (stage, f) => heard.push([stage, f]));
      expect(made.ok).toBe(true);
      expect(solidResultOf(solid)).toBe(made);
      const stages = [...new Set(heard.map(([stage]) => stage))];
      expect(stages).toEqual(['embedding shape 1 on the sphere', 'merging on the sphere']);
      heard.forEach(([, f], k) => { expect(f).toBeGreaterThanOrEqual(k > 0 ? heard[k - 1]![1] : 0); expect(f).toBeLessThanOrEqual(1); });
      // the embedding is the first half, the merge the second
      expect(Math.max(...heard.filter(([s]) => s.startsWith('embedding')).map(([, f]) => f))).toBeCloseTo(0.5, 12);
      expect(heard[heard.length - 1]![1]).toBe(1);
    }, 30_000);
  });
});
