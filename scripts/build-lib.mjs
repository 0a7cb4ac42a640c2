#!/usr/bin/env node
// npm run build:lib: the library in dist-lib/ — `inbetween/engine` and `inbetween/document` as
// ES modules (vite.lib.config.ts, one file per source file) with their .d.ts (tsc,
// tsconfig.lib.json). Then two checks that fail the build: the modules import nothing but
// each other, gl-matrix and zod (the engine: gl-matrix only); and every relative import in a
// .d.ts names its file (./curves/index.js, not ./curves), as Node's own resolution
// (moduleResolution node16/nodenext) needs.
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const out = join(root, 'dist-lib');
const started = performance.now();

rmSync(out, { recursive: true, force: true });
await build({ configFile: join(root, 'vite.lib.config.ts'), root, logLevel: 'warn' });
const tsc = spawnSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(root, 'tsconfig.lib.json')], { stdio: 'inherit' });
if (tsc.status !== 0) fail('the declarations (tsc -p tsconfig.lib.json) did not build');

function filesIn(dir) {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? filesIn(path) : [path];
  });
}

function fail(message) {
  console.error(`build:lib: ${message}`);
  process.exit(1);
}

// import/export statements (`... from './x'`, `import './x'`) and import('./x') type queries
const SPECIFIER = /(^\s*(?:import|export)\b[^;'"]*?\bfrom\s*|^\s*import\s*|\bimport\(\s*)(['"])([^'"\n]+)\2/gm;
const allowed = { engine: ['gl-matrix'], document: ['gl-matrix', 'zod'] };
const files = filesIn(out);
let declarations = 0;
for (const file of files) {
  const area = relative(out, file).split(/[\\/]/)[0];
  const text = readFileSync(file, 'utf8');
  if (file.endsWith('.js')) {
    for (const [, , , specifier] of text.matchAll(SPECIFIER)) {
      if (specifier.startsWith('.')) {
        const target = relative(out, resolve(dirname(file), specifier)).split(/[\\/]/)[0];
        if (target !== area && !(area === 'document' && target === 'engine')) fail(`${relative(root, file)} imports ${specifier} (outside what ${area} may import)`);
        continue;
      }
      const name = specifier.startsWith('@') ? specifier.split('/').slice(0, 2).join('/') : specifier.split('/')[0];
      if (!allowed[area]?.includes(name)) fail(`${relative(root, file)} imports ${specifier}: the ${area} may import only ${allowed[area]?.join(' and ')}`);
    }
  } else if (file.endsWith('.d.ts')) {
    declarations += 1;
    const fixed = text.replace(SPECIFIER, (whole, lead, quote, specifier) => {
      if (!specifier.startsWith('.') || specifier.endsWith('.js')) return whole;
      const base = resolve(dirname(file), specifier);
      if (existsSync(`${base}.d.ts`)) return `${lead}${quote}${specifier}.js${quote}`;
      if (existsSync(join(base, 'index.d.ts'))) return `${lead}${quote}${specifier}/index.js${quote}`;
      fail(`${relative(root, file)} imports ${specifier}, which has no declaration file`);
      return whole;
    });
    if (fixed !== text) writeFileSync(file, fixed);
  }
}
const modules = files.filter((f) => f.endsWith('.js')).length;
console.log(`build:lib: dist-lib/ ${modules} modules, ${declarations} declaration files (${Math.round(performance.now() - started)} ms)`);
