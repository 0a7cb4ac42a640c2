import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium } from '@playwright/test';
import { publint } from 'publint';
import { formatMessage } from 'publint/utils';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
// the browser tests' Chromium and its flags (CHROMIUM_PATH, Debian's, or Playwright's own)
import e2e from '../../e2e/playwright.config';
// the same evaluation in the repository: here 'inbetween/document' resolves to src/
import { evaluateAt, TIMES_SEC } from './fixtures/evaluate.mjs';

/**
 * The package as a user gets it: `npm pack` (which builds dist-lib/ first), the tarball
 * installed in a scratch folder outside the repository, then used from plain Node, from a
 * TypeScript file and from a vite build; each result against the repository's own.
 * Run by `npm test` (scripts/test.mjs) or `npm run test:pack`, not by `npx vitest run`.
 */
const repo = resolve(import.meta.dirname, '../..');
const fixtures = join(import.meta.dirname, 'fixtures');
const PROJECTS = ['sample-flight.inbetween.json', 'through-a-pinch.inbetween.json'];
let scratch = '';
let tarball = '';
let installed = '';

function run(command: string, args: string[], cwd: string): string {
  // as a user runs it: not with vitest's NODE_ENV=test
  const { NODE_ENV: _, ...env } = process.env;
  return execFileSync(command, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], env: { ...env, npm_config_update_notifier: 'false' } });
}

beforeAll(() => {
  scratch = mkdtempSync(join(tmpdir(), 'inbetween-pack-'));
  // prepack builds dist-lib/ first (npm run build:lib)
  run('npm', ['pack', '--pack-destination', scratch], repo);
  tarball = join(scratch, readdirSync(scratch).find((f) => f.endsWith('.tgz'))!);
  const user = join(scratch, 'user');
  mkdirSync(user);
  writeFileSync(join(user, 'package.json'), JSON.stringify({ name: 'a-user', private: true, type: 'module' }));
  // from the npm cache where it has gl-matrix and zod (the registry only if it has not)
  run('npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', '--no-package-lock', tarball], user);
  installed = join(user, 'node_modules', 'inbetween');
  for (const file of readdirSync(fixtures)) copyFileSync(join(fixtures, file), join(user, file));
  for (const project of PROJECTS) copyFileSync(join(repo, 'public/samples', project), join(user, project));
}, 120_000);

afterAll(() => {
  if (scratch) rmSync(scratch, { recursive: true, force: true });
});

/** A vite production build of a one-script page in the user's folder; its JS chunks. */
async function buildPage(script: string): Promise<{ code: string; file: string }> {
  const user = join(scratch, 'user');
  const page = join(user, `${script}.html`);
  writeFileSync(page, `<!doctype html><title>${script}</title><script type="module" src="./${script}.mjs"></script>`);
  const outDir = join(user, `dist-${script}`);
  await build({
    root: user, configFile: false, logLevel: 'silent', publicDir: false,
    build: { outDir, emptyOutDir: true, modulePreload: { polyfill: false }, rolldownOptions: { input: page } },
  });
  const assets = join(outDir, 'assets');
  const chunks = readdirSync(assets).filter((f) => f.endsWith('.js'));
  expect(chunks).toHaveLength(1);
  return { code: readFileSync(join(assets, chunks[0]!), 'utf8'), file: join(assets, chunks[0]!) };
}

describe('package', () => {
  describe('npm pack', () => {
    it('holds the built library and package.json, and no sources', () => {
      const files = run('tar', ['-tzf', tarball], scratch).trim().split('\n').map((f) => f.replace(/^package\//, ''));
      expect(files).toContain('package.json');
      expect(files).toContain('dist-lib/engine/index.js');
      expect(files).toContain('dist-lib/engine/index.d.ts');
      expect(files).toContain('dist-lib/document/index.js');
      expect(files).toContain('dist-lib/widget/index.js');
      expect(files).toContain('dist-lib/widget/index.d.ts');
      // and the widget's workers (the 3D shape merge runs in one), beside it as its own script
      expect(files.filter((f) => !/^(dist-lib\/(engine|document)\/.+\.(js|d\.ts)|dist-lib\/(widget|ui)\/.+\.d\.ts|dist-lib\/widget\/index\.js|dist-lib\/assets\/[\w-]+\.worker-[\w-]+\.js|package\.json|README\.md)$/.test(f))).toEqual([]);
    });

    it('depends on gl-matrix and zod only (no three, no React)', () => {
      const manifest = JSON.parse(readFileSync(join(installed, 'package.json'), 'utf8'));
      expect(Object.keys(manifest.dependencies).sort()).toEqual(['gl-matrix', 'zod']);
      expect(readdirSync(join(scratch, 'user', 'node_modules')).filter((f) => !f.startsWith('.')).sort()).toEqual(['gl-matrix', 'inbetween', 'zod']);
    });

    it('passes publint (exports, types, files, module format)', async () => {
      const { messages, pkg } = await publint({ pkgDir: installed, level: 'suggestion', strict: true });
      expect(messages.map((m) => formatMessage(m, pkg) ?? m.code)).toEqual([]);
    });
  });

  describe('plain Node', () => {
    it.each(PROJECTS)('evaluates %s at each time exactly as the repository does', (project) => {
      const fromPackage = JSON.parse(run(process.execPath, ['cli.mjs', project], join(scratch, 'user')));
      const here = JSON.parse(JSON.stringify(evaluateAt(readFileSync(join(repo, 'public/samples', project), 'utf8'), TIMES_SEC)));
      expect(fromPackage).toEqual(here);
      // it moved: the samples differ over time (a project evaluated to nothing would also be equal)
      expect(fromPackage[0]).not.toEqual(fromPackage[1]);
    });

    it('imports the engine alone with its named exports', () => {
      const out = run(process.execPath, ['--input-type=module', '-e',
        "import * as e from 'inbetween/engine'; const c = e.createCurve({ kind: 'polyline', points: [[0,0,0],[3,4,0]] }); console.log(JSON.stringify([Object.keys(e).length, e.arcLength(c)]))"], join(scratch, 'user'));
      const [count, length] = JSON.parse(out);
      expect(count).toBeGreaterThan(100);
      expect(length).toBeCloseTo(5, 12);
    });
  });

  describe('TypeScript', () => {
    it('type-checks a user file against the .d.ts (nodenext), wrong uses refused', () => {
      const tsc = join(repo, 'node_modules/typescript/bin/tsc');
      const out = (() => {
        try {
          return run(process.execPath, [tsc, '--noEmit', '--strict', '--skipLibCheck', '--module', 'nodenext', '--moduleResolution', 'nodenext',
            '--target', 'es2022', '--types', '', '--ignoreConfig', 'consumer.ts'], join(scratch, 'user'));
        } catch (error) {
          return String((error as { stdout?: string }).stdout ?? error);
        }
      })();
      expect(out.trim()).toBe('');
    });
  });

  describe('vite build', () => {
    it('bundles a page that evaluates a saved project at each time as the repository does', async () => {
      copyFileSync(join(scratch, 'user', PROJECTS[1]!), join(scratch, 'user', 'project.json'));
      const { file } = await buildPage('page');
      await import(`${file}?${Date.now()}`);
      const here = JSON.parse(JSON.stringify(evaluateAt(readFileSync(join(repo, 'public/samples', PROJECTS[1]!), 'utf8'), TIMES_SEC)));
      expect(JSON.parse(JSON.stringify((globalThis as { inbetweenResult?: unknown }).inbetweenResult))).toEqual(here);
    });

    it('bundles slerp alone in a few kilobytes (the rest of the engine shaken out)', async () => {
      const { code, file } = await buildPage('slerp');
      await import(file);
      const q = (globalThis as { inbetweenSlerp?: number[] }).inbetweenSlerp!;
      // halfway to a quarter turn about y: an eighth of a turn
      expect(q[1]).toBeCloseTo(Math.sin(Math.PI / 8), 14);
      expect(q[3]).toBeCloseTo(Math.cos(Math.PI / 8), 14);
      const gzip = gzipSync(code).length;
      console.log(`slerp alone from inbetween/engine: ${code.length} B minified, ${gzip} B gzip`);
      expect(code).not.toMatch(/createCurve|catmull|InvalidInputError\b.*arcLength/);
      expect(gzip).toBeLessThan(4096);
    });
  });

  describe('widget', () => {
    it('runs from the installed file in a page with no bundler, under a strict CSP: an editor, a player and the 3D shape editor with its worker, no violation', async () => {
      const user = join(scratch, 'user');
      writeFileSync(join(user, 'host.html'), `<!doctype html><title>a user's page</title><link rel="stylesheet" href="/host.css">
<script type="module" src="/node_modules/inbetween/dist-lib/widget/index.js"></script>
<inbetween-editor id="editor" project="/${PROJECTS[0]}"></inbetween-editor>
<inbetween-editor id="player" readonly project="/${PROJECTS[1]}"></inbetween-editor>
<inbetween-editor id="shape" workspace="shape"></inbetween-editor>`);
      writeFileSync(join(user, 'host.css'), 'inbetween-editor { height: 640px; }');
      const types: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.json': 'application/json' };
      const server = createServer((request, response) => {
        const file = join(user, normalize(decodeURIComponent(new URL(request.url!, 'http://x').pathname)));
        try {
          const body = readFileSync(file);
          response.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream',
            'content-security-policy': "default-src 'self'; script-src 'self'; style-src 'self'" });
          response.end(body);
        } catch {
          response.writeHead(404).end();
        }
      });
      await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
      const browser = await chromium.launch(e2e.use?.launchOptions);
      try {
        const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
        const errors: string[] = [];
        page.on('pageerror', (error) => errors.push(error.message));
        // every file the widget asks for is there (its worker script beside it, found from the installed file)
        const missing: string[] = [];
        page.on('response', (response) => { if (response.status() >= 400) missing.push(`${response.status()} ${response.url()}`); });
        await page.addInitScript(() => {
          const seen: string[] = [];
          Object.assign(window, { violations: seen });
          document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI}`), true);
        });
        const { port } = server.address() as { port: number };
        await page.goto(`http://127.0.0.1:${port}/host.html`);
        for (const id of ['editor', 'player']) {
          await page.waitForFunction((which) => (document.getElementById(which)?.shadowRoot?.querySelector('[data-testid=preview-canvas]') as HTMLCanvasElement | null)?.width! > 100, id, { timeout: 30_000 });
        }
        const seen = await page.evaluate(async () => {
          const editor = document.getElementById('editor') as HTMLElementTagNameMap['inbetween-editor'];
          const player = document.getElementById('player') as HTMLElementTagNameMap['inbetween-editor'];
          const times: number[] = [];
          player.addEventListener('time', (e) => times.push((e as CustomEvent<{ timeSec: number }>).detail.timeSec));
          player.seek(1.5);
          return {
            editor: [editor.getProject()?.name, !!editor.shadowRoot!.querySelector('.topbar')],
            player: [player.getProject()?.name, !!player.shadowRoot!.querySelector('[data-testid=player]'), !!player.shadowRoot!.querySelector('.topbar')],
            times,
            violations: (window as unknown as { violations: string[] }).violations,
          };
        });
        expect(seen).toEqual({ editor: ['Sample flight', true], player: [expect.any(String), true, false], times: [1.5], violations: [] });
        // the 3D shape editor's correspondences come from its worker: the blob into the cube, 1,154 vertices by rays
        await page.waitForFunction(() => /1,154/.test(document.getElementById('shape')?.shadowRoot?.querySelector('[data-testid=solid-count-radial]')?.textContent ?? ''), undefined, { timeout: 30_000 });
        expect(await page.evaluate(() => (window as unknown as { violations: string[] }).violations)).toEqual([]);
        expect(missing).toEqual([]);
        expect(errors).toEqual([]);
      } finally {
        await browser.close();
        server.close();
      }
    });
  });
});
