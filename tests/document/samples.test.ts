import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { SAMPLE_FILES } from '../../scripts/samples';
import { parseProject } from '../../src/document/index';

describe('public/samples', () => {
  describe.each(Object.keys(SAMPLE_FILES))('%s', (name) => {
    it('is what the code makes (run npm run samples after changing it) and opens (a project) or is an OBJ (a mesh)', () => {
      const text = readFileSync(resolve(__dirname, '../../public/samples', name), 'utf8');
      expect(text).toBe(SAMPLE_FILES[name]!());
      if (name.endsWith('.inbetween.json')) expect(parseProject(text).ok).toBe(true);
      else expect(text).toMatch(/^# .*\no .*\nv /);
    });
  });
});
