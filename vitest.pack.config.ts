import { defineConfig } from 'vitest/config';
import unit from './vitest.config.ts';

/** The packed package's test (tests/package): npm pack, an install in a scratch folder, builds. */
export default defineConfig({
  resolve: unit.resolve,
  test: { include: ['tests/package/**/*.test.ts'], environment: 'node', testTimeout: 60_000, hookTimeout: 120_000 },
});
