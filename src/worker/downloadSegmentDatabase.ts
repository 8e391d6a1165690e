import { CodedError } from '../errors/CodedError';

/** A failed download of segments.bin; `message` says what failed and what to do. */
export class DatabaseDownloadError extends CodedError<'DATABASE_UNAVAILABLE'> {
  constructor(message: string, options?: { cause?: unknown }) {
    super('DatabaseDownloadError', 'DATABASE_UNAVAILABLE', message, options);
  }
}

/**
 * Downloads the segment database (public/segments.bin) as an ArrayBuffer. Runs in the worker
 * (and in Node tests: `fetchImpl` stands in for the global fetch).
 *
 * @param url absolute URL (the page resolves it against its base URL).
 * @throws DatabaseDownloadError (code DATABASE_UNAVAILABLE) for a network error or an HTTP error status.
 */
export async function downloadSegmentDatabase(url: string, fetchImpl: typeof fetch = fetch): Promise<ArrayBuffer> {
  let response: Response;
  try {
    response = await fetchImpl(url);
  } catch (error) {
    throw new DatabaseDownloadError(`could not download the motion database ${url}: ${error instanceof Error ? error.message : String(error)}. Check that the bridge is running and reload`, { cause: error });
  }
  if (!response.ok) {
    throw new DatabaseDownloadError(`could not download the motion database ${url}: HTTP ${response.status}. The app build is incomplete: run npm run build (or npm start) again`);
  }
  try {
    return await response.arrayBuffer();
  } catch (error) {
    throw new DatabaseDownloadError(`the download of the motion database ${url} broke off: ${error instanceof Error ? error.message : String(error)}. Reload the page`, { cause: error });
  }
}
