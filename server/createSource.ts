import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Log } from './log';
import { createReplaySource } from './sources/ReplaySource';
import { SourceError, type SkeletonSource } from './sources/SkeletonSource';
import { createStdinSource } from './sources/StdinSource';

/**
 * Turns a --source spec into a SkeletonSource: replay:FILE, stdin, nite2[:PATH] or none.
 */

/** Repository root, for the default recording. */
const REPO_ROOT = fileURLToPath(new URL('..', import.meta.url)).replace(/\/$/, '');
/** The default replay, produced by the simulator (npm run build:fixtures). */
export const DEFAULT_RECORDING = 'tests/fixtures/default.skel.jsonl';
/** Used while the default recording does not exist yet: a few hand-made frames. */
export const FALLBACK_RECORDING = 'tests/fixtures/tiny/tiny.skel.jsonl';

interface NiteSourceModule {
  createNiteSource(libraryPath?: string): SkeletonSource;
}

function isNiteSourceModule(value: unknown): value is NiteSourceModule {
  return typeof value === 'object' && value !== null && typeof (value as NiteSourceModule).createNiteSource === 'function';
}

/** Loads the live NiTE2 source; its module is optional, so a missing one is a clear SourceError. */
async function loadNiteSource(libraryPath: string | undefined, specifier: string): Promise<SkeletonSource> {
  let loaded: unknown;
  try {
    loaded = await import(specifier);
  } catch (error) {
    throw new SourceError('SOURCE_FAILED', `the NiTE2 source is not available: server/sources/NiteSource.ts could not be loaded (${error instanceof Error ? error.message : String(error)})`);
  }
  if (!isNiteSourceModule(loaded)) throw new SourceError('SOURCE_FAILED', 'server/sources/NiteSource.ts does not export createNiteSource(libraryPath?)');
  return loaded.createNiteSource(libraryPath);
}

export interface CreateSourceOptions {
  loop: boolean;
  log: Log;
  /**
   * Module of the NiTE2 source, relative to this file. A computed specifier, so the type
   * checker does not require the optional module to exist; tests point it elsewhere.
   */
  niteModule?: string;
}

/** Creates the source a --source spec names (undefined: the default replay); null for "none". */
export async function createSourceFromSpec(spec: string | undefined, options: CreateSourceOptions): Promise<SkeletonSource | null> {
  const niteModule = options.niteModule ?? './sources/NiteSource';
  if (spec === undefined) {
    const defaultPath = join(REPO_ROOT, DEFAULT_RECORDING);
    if (existsSync(defaultPath)) return createReplaySource(defaultPath, { loop: options.loop });
    options.log(`${DEFAULT_RECORDING} does not exist yet (npm run build:fixtures makes it); replaying ${FALLBACK_RECORDING}`);
    return createReplaySource(join(REPO_ROOT, FALLBACK_RECORDING), { loop: options.loop });
  }
  if (spec === 'none') return null;
  if (spec === 'stdin') return createStdinSource();
  if (spec.startsWith('replay:')) return createReplaySource(spec.slice('replay:'.length), { loop: options.loop });
  if (spec === 'nite2') return loadNiteSource(undefined, niteModule);
  if (spec.startsWith('nite2:')) return loadNiteSource(spec.slice('nite2:'.length), niteModule);
  throw new SourceError('SOURCE_FAILED', `unknown source "${spec}"`);
}

/** The repository root directory, without a trailing slash. */
export function repoRoot(): string {
  return REPO_ROOT;
}
