import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { REPO_ROOT } from './repoPaths';

/** Builds the app with vite into `outDir` (the benchmarks' own build); throws with vite's exit status when it fails. */
export function buildApp(outDir: string, log: (line: string) => void): void {
  const viteBin = join(dirname(createRequire(import.meta.url).resolve('vite/package.json')), 'bin', 'vite.js');
  log(`building the app into ${outDir} ...`);
  const result = spawnSync(process.execPath, [viteBin, 'build', '--outDir', outDir, '--emptyOutDir', '--logLevel', 'error'], { cwd: REPO_ROOT, stdio: ['ignore', process.stderr, process.stderr] });
  if (result.error !== undefined) throw new Error(`vite could not be run: ${result.error.message}`);
  if (result.status !== 0) throw new Error(`vite build failed (exit ${result.status}); see the output above`);
}
