import type { WorkerLike } from './synthesisWorkerClient';

/**
 * Starts the synthesis worker. The `new URL(…, import.meta.url)` form is what vite recognises
 * to bundle the worker as its own module chunk; keep it literal.
 */
export function createSynthesisWorker(): WorkerLike {
  return new Worker(new URL('../worker/synthesis.worker.ts', import.meta.url), { type: 'module', name: 'hoten synthesis' });
}

/** The segment database shipped in public/, next to index.html (the worker downloads it: init with its URL). */
export const SEGMENT_DATABASE_URL = 'segments.bin';
