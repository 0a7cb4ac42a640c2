import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

export default defineConfig({
  // the package's own names resolve to the sources (its exports point at the built dist-lib/)
  resolve: {
    alias: {
      'inbetween/engine': fileURLToPath(new URL('./src/engine/index.ts', import.meta.url)),
      'inbetween/document': fileURLToPath(new URL('./src/document/index.ts', import.meta.url)),
      'inbetween/widget': fileURLToPath(new URL('./src/widget/index.ts', import.meta.url)),
    },
  },
  test: {
    include: ['tests/**/*.test.ts', 'tests/**/*.test.tsx'],
    // the packed package's test (npm pack, an install, builds) runs on its own: npm run test:pack
    exclude: ['tests/package/**', '**/node_modules/**'],
    environment: 'node',
    // the test files share each worker's modules instead of loading the engine and the document
    // again for every file: 157 s -> 69 s here, of which imports 43 s -> 8 s. Every file passes
    // both ways (a test may lean on no state another left; npx vitest run --isolate checks it)
    isolate: false,
    // a guard against a hang, not a measure: the big samples (the dense tube, the morph pictures)
    // take 1-2 s alone and over 5 s with the machine's two cores shared by four jobs
    testTimeout: 20_000,
    // the editor's stylesheets as text (src/ui/shell/styles.ts imports them ?inline)
    css: { include: [/src\/ui\/.+\.css/] },
  },
});
