import { describe, expect, it } from 'vitest';
import { type NiteSearchContext, niteLibraryCandidates } from '../../../server/nite2/niteLibraryCandidates';

function context(env: Record<string, string> = {}, directories: string[] = []): NiteSearchContext {
  return { cwd: '/home/user/hoten', env, isDirectory: (path) => directories.includes(path) };
}

describe('niteLibraryCandidates', () => {
  it('must try only an explicit file path, made absolute', () => {
    expect(niteLibraryCandidates('/opt/NiTE/Redist/libNiTE2.so', context())).toEqual([{ path: '/opt/NiTE/Redist/libNiTE2.so', kind: 'file' }]);
    expect(niteLibraryCandidates('./NiTE/libNiTE2.so', context())).toEqual([{ path: '/home/user/hoten/NiTE/libNiTE2.so', kind: 'file' }]);
  });

  it('must look for libNiTE2.so inside an explicit folder', () => {
    expect(niteLibraryCandidates('/opt/NiTE/Redist', context({}, ['/opt/NiTE/Redist']))).toEqual([{ path: '/opt/NiTE/Redist/libNiTE2.so', kind: 'file' }]);
  });

  it('must hand a bare explicit name to the dynamic loader', () => {
    expect(niteLibraryCandidates('libNiTE2.so', context())).toEqual([{ path: 'libNiTE2.so', kind: 'loader' }]);
  });

  it('must search the loader, $NITE2_REDIST64, the working directory and system folders by default', () => {
    const paths = niteLibraryCandidates(undefined, context({ NITE2_REDIST64: '/opt/NiTE-2.2/Redist' })).map((candidate) => candidate.path);
    expect(paths).toEqual([
      'libNiTE2.so',
      '/opt/NiTE-2.2/Redist/libNiTE2.so',
      '/home/user/hoten/libNiTE2.so',
      '/home/user/hoten/NiTE2/libNiTE2.so',
      '/home/user/hoten/Redist/libNiTE2.so',
      '/usr/local/lib/libNiTE2.so',
      '/usr/lib/libNiTE2.so',
      '/usr/lib/x86_64-linux-gnu/libNiTE2.so',
    ]);
  });
});
