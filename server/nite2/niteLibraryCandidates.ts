import { isAbsolute, join, resolve } from 'node:path';

/** Name of NiTE2's shared library on Linux. */
export const NITE_LIBRARY_NAME = 'libNiTE2.so';

/** One place to look for libNiTE2.so. */
export interface NiteLibraryCandidate {
  /** Passed to dlopen as is. */
  path: string;
  /**
   * 'file': an absolute path, checked for existence first; 'loader': a bare name resolved by
   * the dynamic loader (LD_LIBRARY_PATH, /etc/ld.so.cache, /lib, /usr/lib).
   */
  kind: 'file' | 'loader';
}

/** What the search depends on, injectable so tests do not depend on the machine. */
export interface NiteSearchContext {
  cwd: string;
  env: Readonly<Record<string, string | undefined>>;
  /** Whether `path` is a directory (an explicit path may name NiTE's Redist folder). */
  isDirectory(path: string): boolean;
}

/**
 * The places to look for libNiTE2.so, in order. With an explicit path (`--source nite2:PATH`)
 * only that path is tried: a file, a folder holding libNiTE2.so, or a bare name for the
 * loader. Without one: the loader's search, then $NITE2_REDIST64 and $NITE2_REDIST (set by
 * NiTE's own install script), the working directory and the folders of NiTE's package
 * layout under it, then the system library folders.
 */
export function niteLibraryCandidates(explicitPath: string | undefined, context: NiteSearchContext): NiteLibraryCandidate[] {
  if (explicitPath !== undefined && explicitPath !== '') {
    if (!explicitPath.includes('/')) return [{ path: explicitPath, kind: 'loader' }];
    const absolute = isAbsolute(explicitPath) ? explicitPath : resolve(context.cwd, explicitPath);
    const path = context.isDirectory(absolute) ? join(absolute, NITE_LIBRARY_NAME) : absolute;
    return [{ path, kind: 'file' }];
  }
  const files: string[] = [];
  for (const variable of ['NITE2_REDIST64', 'NITE2_REDIST']) {
    const folder = context.env[variable];
    if (folder !== undefined && folder !== '') files.push(join(resolve(context.cwd, folder), NITE_LIBRARY_NAME));
  }
  files.push(
    join(context.cwd, NITE_LIBRARY_NAME),
    join(context.cwd, 'NiTE2', NITE_LIBRARY_NAME),
    join(context.cwd, 'Redist', NITE_LIBRARY_NAME),
    join('/usr/local/lib', NITE_LIBRARY_NAME),
    join('/usr/lib', NITE_LIBRARY_NAME),
    join('/usr/lib/x86_64-linux-gnu', NITE_LIBRARY_NAME),
  );
  const unique = [...new Set(files)];
  return [{ path: NITE_LIBRARY_NAME, kind: 'loader' }, ...unique.map((path): NiteLibraryCandidate => ({ path, kind: 'file' }))];
}
