import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve, dirname, sep } from 'node:path';
import { describe, expect, it } from 'vitest';

/**
 * The layers of DESIGN.md: arrows point down only (engine <- document <- preview/ui <-
 * widget/app), and each layer may use only the packages listed for it.
 */
const LAYERS = ['engine', 'document', 'preview', 'ui', 'widget', 'app'] as const;
type Layer = (typeof LAYERS)[number];

const ALLOWED_LAYERS: Record<Layer, readonly Layer[]> = {
  engine: ['engine'],
  document: ['document', 'engine'],
  preview: ['preview', 'document', 'engine'],
  ui: ['ui', 'preview', 'document', 'engine'],
  widget: ['widget', 'ui', 'preview', 'document', 'engine'],
  app: ['app', 'ui', 'preview', 'document', 'engine'],
};
const ALLOWED_PACKAGES: Record<Layer, readonly string[]> = {
  engine: ['gl-matrix'],
  document: ['zod'],
  preview: ['three', 'fflate', 'webm-muxer'],
  ui: ['react', 'react-dom'],
  widget: ['react', 'react-dom'],
  app: ['react', 'react-dom'],
};

const SRC = resolve(__dirname, '../src');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return /\.(ts|tsx)$/.test(name) ? [path] : [];
  });
}

/** Every module specifier a file imports or re-exports, static or dynamic. */
export function importsOf(source: string): string[] {
  const found: string[] = [];
  const patterns = [
    /^\s*(?:import|export)\s[^'"]*?\bfrom\s*['"]([^'"]+)['"]/gm,
    /^\s*import\s*['"]([^'"]+)['"]/gm,
    /\bimport\(\s*['"]([^'"]+)['"]\s*\)/g,
  ];
  for (const pattern of patterns) for (const match of source.matchAll(pattern)) found.push(match[1]!);
  return found;
}

function packageName(specifier: string): string {
  const parts = specifier.split('/');
  return specifier.startsWith('@') ? parts.slice(0, 2).join('/') : parts[0]!;
}

function layerOf(file: string): Layer | null {
  const first = relative(SRC, file).split(sep)[0];
  return (LAYERS as readonly string[]).includes(first!) ? (first as Layer) : null;
}

/**
 * Within ui/: the shell knows the registry, not the families; a technique folder imports
 * no other technique folder and not the shell; the kit, shared by all, imports neither.
 * Within document/: evaluate/ derives from the schema (and the sample meshes it names) with the
 * engine, and needs no history, session, autosave, files or commands.
 */
export function innerViolation(file: string, specifier: string): string | null {
  if (!specifier.startsWith('.')) return null;
  const parts = (path: string) => relative(SRC, path).replace(/\.(tsx?|css)$/, '').split(sep);
  const from = parts(file);
  const to = parts(resolve(dirname(file), specifier));
  if (from[0] === 'ui') {
    const part = from[1], target = to[0] === 'ui' ? to[1] : null;
    if (part === 'techniques' && target === 'techniques' && to[2] !== from[2]) return `technique ${from[2]} imports technique ${to[2]}`;
    if (part === 'techniques' && target === 'shell') return `technique ${from[2]} imports the shell`;
    if (part === 'techniques' && target === 'registry') return `technique ${from[2]} imports the registry`;
    if (part === 'shell' && target === 'techniques') return `the shell imports technique ${to[2]} (it should know the registry only)`;
    if (part === 'kit' && (target === 'techniques' || target === 'shell' || target === 'registry')) return `the kit imports ${target}`;
  }
  if (from[0] === 'document' && from[1] === 'evaluate' && to[0] === 'document') {
    const allowed = ['evaluate', 'schema', 'ids', 'meshes'];
    if (!allowed.includes(to[1]!)) return `document/evaluate imports document/${to[1]} (it derives from the schema alone)`;
  }
  return null;
}

/** The rule broken by `specifier` imported from `file`, or null. */
export function violation(file: string, specifier: string): string | null {
  const layer = layerOf(file);
  if (!layer) return null;
  if (specifier.startsWith('.')) {
    if (specifier.endsWith('.css')) return layer === 'engine' || layer === 'document' ? `${layer} imports a stylesheet` : null;
    const target = layerOf(resolve(dirname(file), specifier));
    if (!target) return `${layer} imports ${specifier}, outside the layers`;
    return ALLOWED_LAYERS[layer].includes(target) ? null : `${layer} imports ${target} (${specifier}): arrows point down only`;
  }
  const name = packageName(specifier);
  return ALLOWED_PACKAGES[layer].includes(name) ? null : `${layer} imports the package ${name}`;
}

describe('architecture', () => {
  describe('violation', () => {
    it('refuses imports that point up the layers or reach for other packages', () => {
      const engineFile = join(SRC, 'engine/curves/x.ts');
      expect(violation(engineFile, '../../ui/Editor')).toMatch(/engine imports ui/);
      expect(violation(engineFile, 'three')).toMatch(/package three/);
      expect(violation(engineFile, 'gl-matrix')).toBeNull();
      expect(violation(engineFile, '../errors')).toBeNull();
      expect(violation(join(SRC, 'document/a.ts'), '../preview/pathPreview')).toMatch(/document imports preview/);
      expect(violation(join(SRC, 'preview/a.ts'), 'react')).toMatch(/package react/);
      expect(violation(join(SRC, 'ui/a.tsx'), '../app/main')).toMatch(/ui imports app/);
      expect(violation(join(SRC, 'widget/a.ts'), '../app/main')).toMatch(/widget imports app/);
    });

    it('refuses imports across technique folders, and from the shell or the kit into them', () => {
      const technique = join(SRC, 'ui/techniques/path/PathView.tsx');
      expect(innerViolation(technique, '../camera/TargetOverlay')).toMatch(/technique path imports technique camera/);
      expect(innerViolation(technique, '../../shell/Editor')).toMatch(/imports the shell/);
      expect(innerViolation(technique, '../../kit/format')).toBeNull();
      expect(innerViolation(technique, './KeyInspector')).toBeNull();
      expect(innerViolation(join(SRC, 'ui/shell/Editor.tsx'), '../techniques/path/index')).toMatch(/the shell imports technique path/);
      expect(innerViolation(join(SRC, 'ui/shell/Editor.tsx'), '../registry')).toBeNull();
      expect(innerViolation(join(SRC, 'ui/kit/x.ts'), '../registry')).toMatch(/the kit imports registry/);
      expect(innerViolation(join(SRC, 'document/evaluate/path.ts'), '../history')).toMatch(/evaluate imports document\/history/);
      expect(innerViolation(join(SRC, 'document/evaluate/path.ts'), '../schema/index')).toBeNull();
    });

    it('finds static, re-exported, side-effect and dynamic imports', () => {
      expect(importsOf(`import a from 'x';\nexport { b } from "./y";\nimport './z.css';\nconst m = import('w');`).sort())
        .toEqual(['./y', './z.css', 'w', 'x']);
    });
  });

  describe('src', () => {
    const files = sourceFiles(SRC);

    it('has every layer of DESIGN.md', () => {
      for (const layer of LAYERS) expect(files.some((f) => layerOf(f) === layer), layer).toBe(true);
    });

    it('has no import that breaks the layer rules', () => {
      const broken = files.flatMap((file) =>
        importsOf(readFileSync(file, 'utf8')).map((s) => violation(file, s)).filter(Boolean).map((v) => `${relative(SRC, file)}: ${v}`));
      expect(broken).toEqual([]);
    });

    it('keeps technique folders apart, the shell family-free and evaluate/ on the schema alone', () => {
      const broken = files.flatMap((file) =>
        importsOf(readFileSync(file, 'utf8')).map((s) => innerViolation(file, s)).filter(Boolean).map((v) => `${relative(SRC, file)}: ${v}`));
      expect(broken).toEqual([]);
    });

    it('has one registry entry a technique folder, each exporting its family from index.ts', () => {
      const techniques = readdirSync(join(SRC, 'ui/techniques')).filter((name) => statSync(join(SRC, 'ui/techniques', name)).isDirectory());
      const registry = readFileSync(join(SRC, 'ui/registry.ts'), 'utf8');
      for (const name of techniques) {
        expect(statSync(join(SRC, 'ui/techniques', name, 'index.ts')).isFile(), name).toBe(true);
        expect(registry, name).toContain(`./techniques/${name}/index`);
      }
    });

    it('keeps the engine free of clocks, randomness and the DOM', () => {
      const offenders = files.filter((f) => layerOf(f) === 'engine')
        .filter((f) => /Math\.random\(|performance\.now\(|Date\.now\(|\bwindow\.|\bdocument\./.test(readFileSync(f, 'utf8')))
        .map((f) => relative(SRC, f));
      expect(offenders).toEqual([]);
    });
  });
});
