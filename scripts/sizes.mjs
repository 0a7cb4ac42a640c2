#!/usr/bin/env node
// Bundle sizes, minified and gzipped, after `vite build` and `build:lib` (npm run build runs
// all three): what the editor page and the widget page load (dist/, from vite's manifest:
// the entry's chunks and CSS, the ones it loads later apart), what a user's bundler takes
// from the library (dist-lib/) for the whole engine, the whole document, and slerp alone, and
// the widget's one file.
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const kB = (bytes) => `${(bytes / 1024).toFixed(1)} kB`;
const rows = [];
const scratch = mkdtempSync(join(tmpdir(), 'inbetween-sizes-'));

/** An entry's files in dist/: its static imports and CSS now, its dynamic imports later. */
function pageSize(manifest, entry) {
  const now = new Set();
  const later = new Set();
  const visit = (key, into) => {
    const chunk = manifest[key];
    if (!chunk || into.has(chunk.file)) return;
    into.add(chunk.file);
    for (const css of chunk.css ?? []) into.add(css);
    for (const next of chunk.imports ?? []) visit(next, into);
    for (const next of chunk.dynamicImports ?? []) visit(next, later);
  };
  visit(entry, now);
  const bytes = (files) => [...files].filter((f) => !now.has(f) || files === now).map((f) => readFileSync(join(root, 'dist', f)));
  const sum = (buffers) => ({ raw: buffers.reduce((a, b) => a + b.length, 0), gzip: buffers.reduce((a, b) => a + gzipSync(b).length, 0) });
  return { now: sum(bytes(now)), later: sum(bytes(later)) };
}

/** What a user's production bundle holds for `source` (an ES module importing from dist-lib/). */
async function bundled(source) {
  const entry = join(scratch, `entry-${rows.length}.mjs`);
  writeFileSync(entry, source);
  const output = await build({
    root, configFile: false, logLevel: 'silent', publicDir: false,
    // an app's build (lib mode would keep the whitespace), the entry's exports kept as used
    build: { write: false, minify: true, modulePreload: { polyfill: false }, rolldownOptions: { input: entry, preserveEntrySignatures: 'strict' } },
  });
  const code = [output].flat().flatMap((o) => o.output).filter((c) => c.type === 'chunk').map((c) => c.code).join('\n');
  return { raw: Buffer.byteLength(code), gzip: gzipSync(code).length };
}

const manifestFile = join(root, 'dist/.vite/manifest.json');
if (existsSync(manifestFile)) {
  const manifest = JSON.parse(readFileSync(manifestFile, 'utf8'));
  for (const [label, entry] of [['editor (index.html)', 'index.html'], ['widget page (widget.html)', 'widget.html']]) {
    if (!manifest[entry]) continue;
    const { now, later } = pageSize(manifest, entry);
    rows.push([label, now, later.raw ? `+ ${kB(later.gzip)} gzip loaded later` : '']);
  }
} else {
  console.log('sizes: no dist/.vite/manifest.json (run vite build first)');
}

const lib = (area) => join(root, 'dist-lib', area, 'index.js');
if (existsSync(lib('engine'))) {
  rows.push(['inbetween/engine, all of it', await bundled(`export * from ${JSON.stringify(lib('engine'))};`), 'with gl-matrix']);
  rows.push(['inbetween/engine, slerp alone', await bundled(`export { slerp } from ${JSON.stringify(lib('engine'))};`), 'what tree-shaking leaves']);
  rows.push(['inbetween/document, all of it', await bundled(`export * from ${JSON.stringify(lib('document'))};`), 'with the engine, gl-matrix, zod']);
  const widget = readFileSync(lib('widget'));
  rows.push(['inbetween/widget', { raw: widget.length, gzip: gzipSync(widget).length }, 'one file: editor, player, React, three']);
} else {
  console.log('sizes: no dist-lib/ (run npm run build:lib first)');
}

rmSync(scratch, { recursive: true, force: true });
console.log('\nbundle sizes (minified; gzip):');
for (const [label, size, note] of rows) console.log(`  ${label.padEnd(32)} ${kB(size.raw).padStart(10)}  ${kB(size.gzip).padStart(9)} gzip  ${note}`);
