import { readdirSync, readFileSync, statSync } from 'node:fs';
import { basename, join } from 'node:path';
import { importBvh, type BvhImportResult } from './bvhImport';
import { MotionImportError } from './MotionImportError';

export interface BvhFolderOptions {
  /** Clip names (file names without .bvh) to leave out, e.g. clips held out for evaluation. */
  exclude?: readonly string[];
  /** Per-file source frame rate overrides, by clip name. */
  fpsOverrides?: Readonly<Record<string, number>>;
  dropTPose?: 'auto' | boolean;
  fps?: number;
}

/**
 * Imports every *.bvh file of a folder (sorted by name, so the result is deterministic).
 * Node only (reads files). Throws MotionImportError naming the file on the first bad one.
 */
export function loadBvhFolder(folder: string, options: BvhFolderOptions = {}): BvhImportResult[] {
  let names: string[];
  try {
    if (!statSync(folder).isDirectory()) throw new Error('not a directory');
    names = readdirSync(folder).filter((name) => name.toLowerCase().endsWith('.bvh')).sort();
  } catch (error) {
    throw new MotionImportError('BVH_PARSE_FAILED', `${folder}: cannot read the motion folder (${(error as Error).message}); give a folder of .bvh files with --bvh DIR`);
  }
  if (names.length === 0) throw new MotionImportError('BVH_NO_FRAMES', `${folder}: no .bvh files found`);
  const exclude = new Set(options.exclude ?? []);
  for (const name of exclude) {
    if (!names.includes(`${name}.bvh`)) throw new MotionImportError('BVH_PARSE_FAILED', `${folder}: --exclude names ${name}, which is not a .bvh file there`);
  }
  return names
    .filter((file) => !exclude.has(basename(file, '.bvh')))
    .map((file) => {
      const name = basename(file, '.bvh');
      return importBvh(readFileSync(join(folder, file), 'utf8'), { name, sourceFps: options.fpsOverrides?.[name], dropTPose: options.dropTPose, fps: options.fps });
    });
}
