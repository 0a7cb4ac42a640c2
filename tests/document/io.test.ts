import { describe, expect, it } from 'vitest';
import { parseProject, PROJECT_VERSION, sampleProject, serializeProject, validateProject } from '../../src/document/index';

describe('document/io', () => {
  describe('parseProject', () => {
    it('reads back what serializeProject wrote', () => {
      const project = sampleProject();
      const result = parseProject(serializeProject(project));
      expect(result).toEqual({ ok: true, project });
    });

    it('refuses text that is not JSON', () => {
      const result = parseProject('{ "version": 1,');
      expect(result.ok).toBe(false);
      expect(!result.ok && result.error).toMatch(/not valid JSON/);
    });

    it('names the first bad field', () => {
      const bad = JSON.parse(serializeProject(sampleProject()));
      bad.path.keys[3].position[1] = 'up';
      const result = parseProject(JSON.stringify(bad));
      expect(result).toMatchObject({ ok: false, field: 'path.keys[3].position[1]' });
    });

    it('refuses timing that would need negative speed', () => {
      const bad = sampleProject();
      bad.timing.distanceKeys = [[0, 0], [0.5, 0.8], [0.7, 0.6], [1, 1]];
      expect(validateProject(bad)).toMatchObject({ ok: false, field: 'timing.distanceKeys[2][1]' });
      const negative = sampleProject();
      negative.timing.velocityKeys = [[0, 0], [0.5, -1], [1, 0]];
      expect(validateProject(negative)).toMatchObject({ ok: false, field: 'timing.velocityKeys[1][1]' });
    });

    it('refuses k2 before k1, non-finite numbers and unknown curve kinds', () => {
      const a = sampleProject();
      a.timing.preset.k1 = 0.9;
      a.timing.preset.k2 = 0.1;
      expect(validateProject(a)).toMatchObject({ ok: false, field: 'timing.preset.k2' });
      const b = JSON.parse(serializeProject(sampleProject()));
      b.path.kind = 'nurbs';
      expect(validateProject(b)).toMatchObject({ ok: false, field: 'path.kind' });
      const c = sampleProject();
      c.timing.durationSec = Number.POSITIVE_INFINITY;
      expect(validateProject(c)).toMatchObject({ ok: false, field: 'timing.durationSec' });
    });

    it('refuses a file from a newer editor, and one without a version', () => {
      const newer = { ...sampleProject(), version: PROJECT_VERSION + 1 };
      const result = validateProject(newer);
      expect(result).toMatchObject({ ok: false, field: 'version' });
      expect(!result.ok && result.error).toMatch(/newer than this editor/);
      expect(validateProject({ name: 'x' })).toMatchObject({ ok: false, field: 'version' });
      // valid JSON that is some other file says so in words, not in schema terms
      const other = validateProject({ scenes: [], asset: { generator: 'three' } });
      expect(!other.ok && other.error).toMatch(/not an inbetween project/);
      expect(validateProject([1, 2])).toMatchObject({ ok: false, field: '(root)' });
    });
  });
});

describe('document/io (bad lists)', () => {
  describe('validateProject', () => {
    it('refuses empty speed-key lists with a message instead of throwing', () => {
      for (const list of ['distanceKeys', 'velocityKeys'] as const) {
        const bad = sampleProject();
        bad.timing[list] = [];
        expect(validateProject(bad)).toMatchObject({ ok: false, field: `timing.${list}` });
      }
    });
  });
});

describe('document/migrations', () => {
  describe('migrate', () => {
    it('opens a version-1 file (before orientation keys) with an empty rotation track', () => {
      const current = sampleProject();
      const { rotation: _rotation, ...rest } = current;
      const v1 = { ...rest, version: 1 };
      const result = validateProject(JSON.parse(JSON.stringify(v1)));
      expect(result.ok).toBe(true);
      expect(result.ok && result.project.rotation).toEqual({ method: 'bezier', timing: 'keys', keys: [] });
      expect(result.ok && result.project.version).toBe(PROJECT_VERSION);
    });
  });
});
