#!/usr/bin/env node
// npm run build:lib: the package's files in dist-lib/, each entry with its .d.ts (tsc,
// tsconfig.lib.json):
//   engine/, document/  `inbetween/engine` and `inbetween/document` as ES modules, one file per
//                       source file, so a user's bundler drops what is not imported; gl-matrix
//                       and zod stay imports (the package's dependencies); not minified.
//   widget/index.js     `inbetween/widget`: <inbetween-editor> and mount() in one minified file
//                       with React and three inside, for a page with no bundler of its own.
// Then checks that fail the build: the modules import nothing but each other, gl-matrix and
// zod (the engine: gl-matrix only; the widget: nothing); every .d.ts a user can reach is
// kept, the rest (the editor's React components) removed, and none of them names React or
// three; every relative import in a .d.ts names its file (./curves/index.js, not ./curves), as
// Node's own resolution (moduleResolution node16/nodenext) needs.
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import react from '@vitejs/plugin-react';
import { build } from 'vite';

// the production builds of React and of the JSX transform, whatever the shell's NODE_ENV says
process.env.NODE_ENV = 'production';
const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const out = join(root, 'dist-lib');
const started = performance.now();
const fail = (message) => {
  console.error(`build:lib: ${message}`);
  process.exit(1);
};

rmSync(out, { recursive: true, force: true });
const common = { root, configFile: false, logLevel: 'warn', publicDir: false };
await build({
  ...common,
  build: {
    outDir: out, emptyOutDir: false, minify: false, sourcemap: false, target: 'es2022',
    lib: { entry: { 'engine/index': 'src/engine/index.ts', 'document/index': 'src/document/index.ts' }, formats: ['es'] },
    rolldownOptions: {
      external: [/^gl-matrix(\/|$)/, /^zod(\/|$)/],
      output: { preserveModules: true, preserveModulesRoot: 'src', entryFileNames: '[name].js' },
    },
  },
});
await build({
  ...common,
  plugins: [react()],
  mode: 'production',
  define: { 'process.env.NODE_ENV': '"production"' },
  // the widget's worker (the 3D shape merge) found beside the widget file wherever a page serves the package
  base: './',
  build: {
    // an app's build of one entry (lib mode would keep the whitespace), its exports kept
    outDir: out, emptyOutDir: false, minify: true, sourcemap: false, target: 'es2022', modulePreload: { polyfill: false },
    chunkSizeWarningLimit: 2000,
    rolldownOptions: { input: { 'widget/index': 'src/widget/index.ts' }, preserveEntrySignatures: 'strict', output: { entryFileNames: '[name].js', codeSplitting: false } },
  },
});
const tsc = spawnSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(root, 'tsconfig.lib.json')], { stdio: 'inherit' });
if (tsc.status !== 0) fail('the declarations (tsc -p tsconfig.lib.json) did not build');

function filesIn(dir) {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? filesIn(path) : [path];
  });
}

// import/export statements (`... from './x'`, `import './x'`) and import('./x') type queries
const SPECIFIER = /(^\s*(?:import|export)\b[^;'"]*?\bfrom\s*|^\s*import\s*|\bimport\(\s*)(['"])([^'"\n]+)\2/gm;
const packageOf = (specifier) => (specifier.startsWith('@') ? specifier.split('/').slice(0, 2).join('/') : specifier.split('/')[0]);

// the modules
const allowed = { engine: ['gl-matrix'], document: ['gl-matrix', 'zod'], widget: [] };
const modules = filesIn(out).filter((f) => f.endsWith('.js'));
for (const file of modules) {
  const area = relative(out, file).split(/[\\/]/)[0];
  for (const [, , , specifier] of readFileSync(file, 'utf8').matchAll(SPECIFIER)) {
    if (specifier.startsWith('.')) {
      const target = relative(out, resolve(dirname(file), specifier)).split(/[\\/]/)[0];
      if (area === 'widget' || (target !== area && !(area === 'document' && target === 'engine'))) fail(`${relative(root, file)} imports ${specifier} (outside what ${area} may import)`);
    } else if (!allowed[area]?.includes(packageOf(specifier))) {
      fail(`${relative(root, file)} imports ${specifier}: the ${area} may import only ${allowed[area]?.join(' and ') || 'nothing'}`);
    }
  }
}

// the declarations: a user reaches what the three entries' .d.ts import, and nothing else
const declarationOf = (file, specifier) => {
  const base = resolve(dirname(file), specifier.replace(/\.js$/, ''));
  if (existsSync(`${base}.d.ts`)) return [`${base}.d.ts`, `${specifier.replace(/\.js$/, '')}.js`];
  if (existsSync(join(base, 'index.d.ts'))) return [join(base, 'index.d.ts'), `${specifier.replace(/\/$/, '')}/index.js`];
  return fail(`${relative(root, file)} imports ${specifier}, which has no declaration file`);
};
const reached = new Set();
const visit = (file) => {
  if (reached.has(file)) return;
  reached.add(file);
  const text = readFileSync(file, 'utf8');
  const fixed = text.replace(SPECIFIER, (whole, lead, quote, specifier) => {
    if (!specifier.startsWith('.')) {
      if (['react', 'react-dom', 'three', '@types/react', '@types/three'].includes(packageOf(specifier))) fail(`${relative(root, file)} (which a user's types reach) imports ${specifier}`);
      return whole;
    }
    const [target, named] = declarationOf(file, specifier);
    visit(target);
    return `${lead}${quote}${named}${quote}`;
  });
  if (fixed !== text) writeFileSync(file, fixed);
};
for (const entry of ['engine', 'document', 'widget']) visit(join(out, entry, 'index.d.ts'));
let removed = 0;
for (const file of filesIn(out).filter((f) => f.endsWith('.d.ts') && !reached.has(f))) {
  rmSync(file);
  removed += 1;
}
const prune = (dir) => {
  for (const name of readdirSync(dir)) if (statSync(join(dir, name)).isDirectory()) prune(join(dir, name));
  if (readdirSync(dir).length === 0) rmSync(dir, { recursive: true });
};
prune(out);
const widgetKb = Math.round(statSync(join(out, 'widget/index.js')).size / 1024);
console.log(`build:lib: dist-lib/ ${modules.length} modules (widget/index.js ${widgetKb} kB), ${reached.size} declaration files (${removed} unreachable ones left out), ${Math.round(performance.now() - started)} ms`);
