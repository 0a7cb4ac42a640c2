import { describe, expect, it } from 'vitest';
import { migrate, morphSchema, PROJECT_VERSION, sampleProject, serializeProject, validateProject } from '../../../src/document/index';

const grid = (w: number, h: number) => [0, 0, w, 0, 0, h, w, h];     // 1 x 1 cells: the four corners
const morph = {
  id: 'm1', name: 'M', width: 64, height: 48, imageA: { kind: 'sample', sample: 'fox' }, imageB: { kind: 'sample', sample: 'owl' },
  mode: 'features', cols: 1, rows: 1, gridA: grid(64, 48), gridB: grid(64, 48),
  lines: [{ id: 'l1', a: [[1, 2], [10, 2]], b: [[3, 4], [3, 20]] }], a: 2, b: 1, p: 0.5, t: 0.25, dissolve: 'linear',
};

describe('document/schema/morph', () => {
  describe('morphSchema', () => {
    it('takes a morph of pictures, grids and line pairs', () => {
      expect(morphSchema.safeParse(morph).success).toBe(true);
    });

    it('refuses a grid off the border or of the wrong length, a line of no length, a bad data URL, with the place named', () => {
      const issue = (change: object) => {
        const r = morphSchema.safeParse({ ...morph, ...change });
        return r.success ? null : `${r.error.issues[0]!.path.join('.')}: ${r.error.issues[0]!.message}`;
      };
      expect(issue({ gridA: [0, 0, 60, 0, 0, 48, 64, 48] })).toMatch(/^gridA: .*right border/);
      expect(issue({ gridB: [0, 0, 64, 0] })).toMatch(/^gridB: must hold 2 x \(1 \+ 1\) x \(1 \+ 1\) = 8 numbers/);
      expect(issue({ lines: [{ id: 'l1', a: [[1, 2], [1, 2]], b: [[3, 4], [3, 20]] }] })).toBe('lines.0.a: must have a length (its two ends are one point)');
      expect(issue({ imageA: { kind: 'embedded', fileName: 'x.gif', dataUrl: 'data:image/gif;base64,R0lG' } })).toBe('imageA.dataUrl: must be a PNG or JPEG data URL');
      expect(issue({ t: 1.5 })).toBe('t: must lie in [0, 1]');
      expect(issue({ a: 0 })).toBe('a: must be greater than 0');
    });
  });
});

describe('document/migrations', () => {
  describe('migrate (6 -> 7)', () => {
    it('opens a version-6 file with an empty morphs collection, everything else as it was', () => {
      const v7 = JSON.parse(serializeProject(sampleProject()));
      expect(v7.version).toBe(PROJECT_VERSION);
      const { morphs: _, ...rest } = v7;
      const v6 = { ...rest, version: 6 };
      const migrated = migrate(v6) as Record<string, unknown>;
      expect(migrated).toEqual({ ...v7, morphs: {} });
      const opened = validateProject(v6);
      expect(opened.ok).toBe(true);
    });
  });
});
