import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { SAMPLE_FILES } from '../../scripts/samples';
import { parseProject } from '../../src/document/index';

describe('public/samples', () => {
  describe.each(Object.keys(SAMPLE_FILES))('%s', (name) => {
    it('is what the code makes (run npm run samples after changing it) and opens (a project), is an OBJ (a mesh) or a PNG (a picture)', () => {
      const made = SAMPLE_FILES[name]!();
      if (made instanceof Uint8Array) {
        // a picture: the same bytes (the PNG header first)
        const bytes = new Uint8Array(readFileSync(resolve(__dirname, '../../public/samples', name)));
        expect(Buffer.from(bytes).equals(Buffer.from(made))).toBe(true);
        expect(Array.from(bytes.subarray(0, 4))).toEqual([0x89, 0x50, 0x4e, 0x47]);
        return;
      }
      const text = readFileSync(resolve(__dirname, '../../public/samples', name), 'utf8');
      expect(text).toBe(made);
      if (name.endsWith('.inbetween.json')) expect(parseProject(text).ok).toBe(true);
      else expect(text).toMatch(/^# .*\no .*\nv /);
    });
  });
});
