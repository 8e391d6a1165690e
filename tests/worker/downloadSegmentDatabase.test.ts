import { describe, expect, it } from 'vitest';
import { DatabaseDownloadError, downloadSegmentDatabase } from '../../src/worker/downloadSegmentDatabase';

const URL_OF_DATABASE = 'http://127.0.0.1:8080/segments.bin';

describe('downloadSegmentDatabase', () => {
  it('must give the body of a successful response', async () => {
    const body = Uint8Array.of(1, 2, 3, 4);
    const requested: string[] = [];
    const database = await downloadSegmentDatabase(URL_OF_DATABASE, async (input) => {
      requested.push(String(input));
      return new Response(body);
    });
    expect(requested).toEqual([URL_OF_DATABASE]);
    expect(Array.from(new Uint8Array(database))).toEqual([1, 2, 3, 4]);
  });

  it('must fail with DATABASE_UNAVAILABLE and the status for an HTTP error', async () => {
    const error = await downloadSegmentDatabase(URL_OF_DATABASE, async () => new Response('missing', { status: 404 })).catch((caught: unknown) => caught);
    expect(error).toBeInstanceOf(DatabaseDownloadError);
    expect(error).toMatchObject({ code: 'DATABASE_UNAVAILABLE', message: expect.stringMatching(/HTTP 404.*npm run build/) });
  });

  it('must fail with DATABASE_UNAVAILABLE, keeping the cause, when the network fails', async () => {
    const cause = new TypeError('Failed to fetch');
    const error = await downloadSegmentDatabase(URL_OF_DATABASE, async () => Promise.reject(cause)).catch((caught: unknown) => caught);
    expect(error).toMatchObject({ code: 'DATABASE_UNAVAILABLE', message: expect.stringContaining('Failed to fetch'), cause });
  });
});
