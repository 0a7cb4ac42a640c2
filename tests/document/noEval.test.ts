import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { z } from 'zod';
import { describe, expect, it } from 'vitest';
import { parseProject } from '../../src/document/index';

describe('document/schema/noEval', () => {
  describe('zod configuration', () => {
    it('checks projects without compiling code (zod jitless), so a strict Content-Security-Policy allows it', () => {
      const text = readFileSync(new URL('../../public/samples/sample-flight.inbetween.json', import.meta.url), 'utf8');
      expect(parseProject(text).ok).toBe(true);
      expect(z.config().jitless).toBe(true);
    });

    it('is imported before any schema is made: every schema module imports common.ts, whose first import it is', () => {
      const dir = new URL('../../src/document/schema/', import.meta.url).pathname;
      const common = readFileSync(join(dir, 'common.ts'), 'utf8');
      expect(common.match(/^import .*$/m)?.[0]).toBe("import './noEval';");
      const schemas = readdirSync(dir).filter((f) => f.endsWith('.ts') && !['common.ts', 'noEval.ts', 'index.ts'].includes(f));
      const usesZod = schemas.filter((f) => readFileSync(join(dir, f), 'utf8').includes("from 'zod'"));
      expect(usesZod.length).toBeGreaterThan(5);
      for (const file of usesZod) expect(readFileSync(join(dir, file), 'utf8'), file).toMatch(/from '\.\/common'/);
    });
  });
});
