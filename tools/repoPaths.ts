import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The repository root (tools/ is one level below it). */
export const REPO_ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
/** The shared motion capture beside the repository (read-only; CI has it too). */
export const DEFAULT_BVH_FOLDER = resolve(REPO_ROOT, '../shared/mocap/cmu');
/** The shipped segment database. */
export const DEFAULT_DATABASE = resolve(REPO_ROOT, 'public/segments.bin');
