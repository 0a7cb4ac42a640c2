import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseProject, PROJECT_VERSION, sampleProject, serializeProject, validateProject, type Project } from '../../src/document/index';
import { C, O, P, withTiming } from './helpers';

const fixture = (name: string): string => readFileSync(resolve(__dirname, '../fixtures/projects', name), 'utf8');
const raw = (): Record<string, any> => JSON.parse(serializeProject(sampleProject()));

describe('document/io', () => {
  describe('parseProject', () => {
    it('reads back what serializeProject wrote', () => {
      const project = sampleProject();
      expect(parseProject(serializeProject(project))).toEqual({ ok: true, project });
    });

    it('refuses text that is not JSON', () => {
      const result = parseProject('{ "version": 1,');
      expect(result.ok).toBe(false);
      expect(!result.ok && result.error).toMatch(/not valid JSON/);
    });

    it('names the first bad field', () => {
      const bad = raw();
      bad.paths[P].keys[3].position[1] = 'up';
      expect(parseProject(JSON.stringify(bad))).toMatchObject({ ok: false, field: `paths.${P}.keys[3].position[1]` });
    });

    it('refuses timing that would need negative speed', () => {
      const back = withTiming(sampleProject(), (t) => ({ ...t, distanceKeys: [[0, 0], [0.5, 0.8], [0.7, 0.6], [1, 1]].map(([tt, s], i) => ({ id: `d${i + 1}`, t: tt!, s: s! })) }));
      expect(validateProject(back)).toMatchObject({ ok: false, field: `objects.${O}.timing.distanceKeys[2].s` });
      const negative = withTiming(sampleProject(), (t) => ({ ...t, velocityKeys: [{ id: 'v1', t: 0, v: 0 }, { id: 'v2', t: 0.5, v: -1 }, { id: 'v3', t: 1, v: 0 }] }));
      expect(validateProject(negative)).toMatchObject({ ok: false, field: `objects.${O}.timing.velocityKeys[1].v` });
    });

    it('refuses k2 before k1, non-finite numbers and unknown curve kinds', () => {
      const a = withTiming(sampleProject(), (t) => ({ ...t, preset: { ...t.preset, k1: 0.9, k2: 0.1 } }));
      expect(validateProject(a)).toMatchObject({ ok: false, field: `objects.${O}.timing.preset.k2` });
      const b = raw();
      b.paths[P].kind = 'nurbs';
      expect(validateProject(b)).toMatchObject({ ok: false, field: `paths.${P}.kind` });
      expect(validateProject({ ...sampleProject(), durationSec: Number.POSITIVE_INFINITY })).toMatchObject({ ok: false, field: 'durationSec' });
    });

    it('refuses repeated key ids, a record filed under another id, and references to nothing', () => {
      const repeated = raw();
      repeated.paths[P].keys[2].id = 'k1';
      expect(validateProject(repeated)).toMatchObject({ ok: false, field: `paths.${P}.keys[2].id` });
      const misfiled = raw();
      misfiled.paths[P].id = 'other';
      expect(validateProject(misfiled)).toMatchObject({ ok: false, field: `paths.${P}.id` });
      const dangling = raw();
      dangling.objects[O].pathId = 'nowhere';
      expect(validateProject(dangling)).toMatchObject({ ok: false, field: `objects.${O}.pathId` });
      const riderless = raw();
      riderless.cameras[C].rides = 'nobody';
      expect(validateProject(riderless)).toMatchObject({ ok: false, field: `cameras.${C}.rides` });
      const reserved = raw();
      reserved.morphs = { m1: { id: 'm1' } };
      expect(validateProject(reserved).ok).toBe(false);
    });

    it('refuses a file from a newer editor, and one without a version', () => {
      const result = validateProject({ ...sampleProject(), version: PROJECT_VERSION + 1 });
      expect(result).toMatchObject({ ok: false, field: 'version' });
      expect(!result.ok && result.error).toMatch(/newer than this editor/);
      expect(validateProject({ name: 'x' })).toMatchObject({ ok: false, field: 'version' });
      // valid JSON that is some other file says so in words, not in schema terms
      const other = validateProject({ scenes: [], asset: { generator: 'three' } });
      expect(!other.ok && other.error).toMatch(/not an inbetween project/);
      expect(validateProject([1, 2])).toMatchObject({ ok: false, field: '(root)' });
    });

    it('refuses empty speed-key lists with a message instead of throwing', () => {
      for (const list of ['distanceKeys', 'velocityKeys'] as const) {
        const bad = withTiming(sampleProject(), (t) => ({ ...t, [list]: [] }));
        expect(validateProject(bad)).toMatchObject({ ok: false, field: `objects.${O}.timing.${list}` });
      }
    });
  });
});

describe('document/migrations', () => {
  describe('migrate', () => {
    // the files were written by the editor of each version (tests/fixtures/projects)
    const current = sampleProject();
    const open = (name: string): Project => {
      const result = parseProject(fixture(name));
      if (!result.ok) throw new Error(`${name}: ${result.error}`);
      return result.project;
    };

    it('opens a version-3 file as the same flight in records keyed by id', () => {
      const v3 = JSON.parse(fixture('v3-sample.json'));
      const project = open('v3-sample.json');
      expect(project.version).toBe(PROJECT_VERSION);
      expect(project.durationSec).toBe(v3.timing.durationSec);
      expect(project.paths[P]!.keys.map((k) => k.id)).toEqual(['k1', 'k2', 'k3', 'k4', 'k5', 'k6']);
      expect(project.paths[P]!.keys.map((k) => k.position)).toEqual(v3.path.keys.map((k: { position: number[] }) => k.position));
      expect(project.objects[O]!.timing.distanceKeys).toEqual(v3.timing.distanceKeys.map(([t, s]: number[], i: number) => ({ id: `d${i + 1}`, t, s })));
      expect(project.objects[O]!.rotation.keys.map((k) => [k.id, k.timeSec])).toEqual(v3.rotation.keys.map((k: { timeSec: number }, i: number) => [`r${i + 1}`, k.timeSec]));
      expect(project.cameras[C]!.rides).toBe(O);
      expect(project.cameras[C]!.lookAt.path.map((k) => k.position)).toEqual(v3.camera.lookAt.path);
      // the sample written by version 3 is today's sample, moved into records
      expect(project).toEqual(current);
    });

    it('opens a version-2 file (before the camera) with the default camera', () => {
      const project = open('v2-sample.json');
      expect(project.cameras[C]).toEqual(current.cameras[C]);
      expect(project.objects[O]!.rotation).toEqual(current.objects[O]!.rotation);
    });

    it('opens a version-1 file (before orientation keys) with an empty rotation track', () => {
      const project = open('v1-sample.json');
      expect(project.objects[O]!.rotation).toEqual({ method: 'bezier', eulerOrder: 'YXZ', timing: 'keys', keys: [] });
      expect(project.paths[P]).toEqual(current.paths[P]);
    });

    it('opens a version-3 demo with a distance-time timing', () => {
      const project = open('v3-helix-demo.json');
      expect(project.objects[O]!.timing.mode).toBe('distance-time');
      expect(project.paths[P]!.keys).toHaveLength(25);
      expect(project.cameras[C]!.lookAt).toMatchObject({ kind: 'point', point: [0, 3.8, 0] });
    });

    it('names the bad field of a broken version-3 file in the new layout', () => {
      const v3 = JSON.parse(fixture('v3-sample.json'));
      v3.path.keys[1].position = [0, 'x', 0];
      expect(validateProject(v3)).toMatchObject({ ok: false, field: `paths.${P}.keys[1].position[1]` });
      const noPath = JSON.parse(fixture('v3-sample.json'));
      delete noPath.path;
      expect(validateProject(noPath).ok).toBe(false);
    });
  });
});

describe('document/io (words)', () => {
  describe('validateProject', () => {
    it('says what a field must be and what it is, in words', () => {
      const bad = raw();
      bad.fps = 'fast';
      expect(validateProject(bad)).toMatchObject({ ok: false, field: 'fps', error: 'fps: must be a number, not text' });
      const missing = raw();
      delete missing.name;
      expect(validateProject(missing)).toMatchObject({ ok: false, field: 'name', error: 'name: is missing (it must be text)' });
    });
  });
});
