import { defineConfig } from 'vite';

/**
 * The library build (`npm run build:lib`): `inbetween/engine` and `inbetween/document` as
 * plain ES modules in dist-lib/, one output file per source file (preserveModules), so a
 * bundler drops whatever a user does not import; gl-matrix and zod stay imports (they are
 * the package's dependencies). Not minified: the user's bundler minifies.
 */
export default defineConfig({
  publicDir: false,
  build: {
    outDir: 'dist-lib',
    emptyOutDir: false,
    minify: false,
    sourcemap: false,
    target: 'es2022',
    lib: { entry: { 'engine/index': 'src/engine/index.ts', 'document/index': 'src/document/index.ts' }, formats: ['es'] },
    rolldownOptions: {
      external: [/^gl-matrix(\/|$)/, /^zod(\/|$)/],
      output: { preserveModules: true, preserveModulesRoot: 'src', entryFileNames: '[name].js' },
    },
  },
});
