import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    testTimeout: 30_000,
    hookTimeout: 60_000,
    // Two cores: the browser tests and the bridge tests each start processes of their own.
    fileParallelism: true,
    maxWorkers: 2,
  },
});
