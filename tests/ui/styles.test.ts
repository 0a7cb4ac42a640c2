import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { editorCss } from '../../src/ui/shell/styles';

const UI = new URL('../../src/ui/', import.meta.url).pathname;

function files(dir: string, ending: RegExp): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? files(path, ending) : ending.test(name) ? [path] : [];
  });
}

describe('ui/shell/styles', () => {
  describe('editorCss', () => {
    it('holds every stylesheet under src/ui, after the reset', () => {
      const css = editorCss();
      const sheets = files(UI, /\.css$/);
      expect(sheets.length).toBeGreaterThan(3);
      for (const sheet of sheets) expect(css, sheet).toContain(readFileSync(sheet, 'utf8').trim().split('\n')[0]!);
      expect(css.indexOf('.inbetween-root { all: initial')).toBe(0);
    });

    it('orders the families\' sheets by path, then the shell\'s styles.css, then its others, whatever order the files come in', () => {
      const css = editorCss({ '../techniques/b/b.css': 'B', './player.css': 'P', './styles.css': 'S', '../techniques/a/a.css': 'A' });
      expect(css.split('\n').filter((l) => /^[ABPS]$/.test(l))).toEqual(['A', 'B', 'S', 'P']);
    });
  });

  describe('stylesheet imports', () => {
    it('no module under src/ui imports a .css file itself (its rules would land in every page that loads the editor, and a strict CSP blocks the <style>)', () => {
      const importing = files(UI, /\.(ts|tsx)$/).filter((file) => /^\s*import\s+['"][^'"]+\.css['"]/m.test(readFileSync(file, 'utf8')));
      expect(importing).toEqual([]);
    });
  });
});
