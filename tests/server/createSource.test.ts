import { describe, expect, it } from 'vitest';
import { createSourceFromSpec } from '../../server/createSource';
import { createMemoryLog } from './bridgeTestKit';

describe('createSourceFromSpec', () => {
  it('must make replay, stdin and none sources', async () => {
    const log = createMemoryLog().log;
    const replay = await createSourceFromSpec('replay:tests/fixtures/tiny/tiny.skel.jsonl', { loop: false, log });
    expect(replay?.header.source).toBe('replay of tests/fixtures/tiny/tiny.skel.jsonl');
    expect((await createSourceFromSpec('stdin', { loop: true, log }))?.header.source).toBe('stdin');
    expect(await createSourceFromSpec('none', { loop: true, log })).toBeNull();
  });

  it('must fall back to the default recording or the tiny fixture', async () => {
    const memory = createMemoryLog();
    const source = await createSourceFromSpec(undefined, { loop: true, log: memory.log });
    expect(source?.header.source).toMatch(/^replay of .*tests\/fixtures\/(default|tiny\/tiny)\.skel\.jsonl$/);
  });

  it('must turn a NiTE2 source module that cannot be loaded into a clear SourceError', async () => {
    const log = createMemoryLog().log;
    await expect(createSourceFromSpec('nite2:/opt/libNiTE2.so', { loop: true, log, niteModule: './sources/NoSuchNiteSource' })).rejects.toMatchObject({
      name: 'SourceError',
      code: 'SOURCE_FAILED',
      message: expect.stringMatching(/^the NiTE2 source is not available: server\/sources\/NiteSource\.ts could not be loaded/) as string,
    });
    await expect(createSourceFromSpec('nite2', { loop: true, log, niteModule: './log' })).rejects.toMatchObject({ code: 'SOURCE_FAILED', message: 'server/sources/NiteSource.ts does not export createNiteSource(libraryPath?)' });
  });
});
