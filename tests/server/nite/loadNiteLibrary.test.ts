import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadNiteLibrary } from '../../../server/nite2/loadNiteLibrary';
import { SourceError } from '../../../server/sources/SkeletonSource';

function loadError(run: () => unknown): SourceError {
  try {
    run();
  } catch (error) {
    if (error instanceof SourceError) return error;
    throw error;
  }
  throw new Error('expected a SourceError');
}

describe('loadNiteLibrary', () => {
  it('must report NITE_LIBRARY_MISSING with every path tried, the reasons and the install guide', () => {
    const cwd = mkdtempSync(join(tmpdir(), 'hoten-nite-search-'));
    const context = { cwd, env: { NITE2_REDIST64: join(cwd, 'Redist64') }, isDirectory: () => false };
    // The loader is stubbed so the result does not depend on what this machine has installed.
    const error = loadError(() =>
      loadNiteLibrary(undefined, context, () => {
        throw new Error('cannot open shared object file: No such file or directory');
      }),
    );
    rmSync(cwd, { recursive: true, force: true });
    expect(error.code).toBe('NITE_LIBRARY_MISSING');
    for (const path of ['libNiTE2.so (dynamic loader search', join(cwd, 'Redist64', 'libNiTE2.so'), join(cwd, 'NiTE2', 'libNiTE2.so'), '/usr/lib/libNiTE2.so']) {
      expect(error.message).toContain(path);
    }
    expect(error.message).toContain('cannot open shared object file');
    expect(error.message).toContain('docs/nite2.md');
  });

  it('must report NITE_LIBRARY_MISSING for a library without the NiTE2 calls', () => {
    const error = loadError(() => loadNiteLibrary('libc.so.6'));
    expect(error.code).toBe('NITE_LIBRARY_MISSING');
    expect(error.message).toContain('libc.so.6');
    expect(error.message).toContain('niteInitialize');
  });
});
