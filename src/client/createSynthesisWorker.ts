import type { WorkerLike } from './synthesisWorkerClient';

/**
 * Starts the synthesis worker. The `new URL(…, import.meta.url)` form is what vite recognises
 * to bundle the worker as its own module chunk; keep it literal.
 */
export function createSynthesisWorker(): WorkerLike {
  return new Worker(new URL('../worker/synthesis.worker.ts', import.meta.url), { type: 'module', name: 'hoten synthesis' });
}

/** The segment database shipped in public/, next to index.html. */
export const SEGMENT_DATABASE_URL = 'segments.bin';

/**
 * Downloads public/segments.bin as an ArrayBuffer (to be transferred to the worker).
 *
 * @throws Error whose message says what failed and what to do.
 */
export async function fetchSegmentDatabase(baseUrl: string): Promise<ArrayBuffer> {
  const url = new URL(SEGMENT_DATABASE_URL, baseUrl);
  let response: Response;
  try {
    response = await fetch(url);
  } catch (error) {
    throw new Error(`Could not download the motion database ${url.href}: ${error instanceof Error ? error.message : String(error)}. Check that the bridge is running and reload.`, { cause: error });
  }
  if (!response.ok) {
    throw new Error(`Could not download the motion database ${url.href}: HTTP ${response.status}. The app build is incomplete: run npm run build (or npm start) again.`);
  }
  return response.arrayBuffer();
}
