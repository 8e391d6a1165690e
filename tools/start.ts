import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runBridgeCli } from '../server/main';

/**
 * npm start [-- bridge flags]: builds the browser app with vite when dist/ is missing or
 * older than its sources, then runs the bridge (server/main.ts) in this process with the
 * given flags. Without an app to build (no index.html yet) or when the build fails, the
 * bridge still starts and serves a short note at '/'.
 */

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const BUILT_INDEX = join(ROOT, 'dist', 'index.html');
/** Inputs of the build: a change to any of them makes dist/ stale. */
const BUILD_INPUTS = ['index.html', 'vite.config.ts', 'src', 'public'];

const log = (line: string): void => void process.stderr.write(`[start] ${line}\n`);

/** Newest modification time (ms) of a file or of any file below a directory; 0 if absent. */
function newestModification(path: string): number {
  if (!existsSync(path)) return 0;
  const info = statSync(path);
  if (!info.isDirectory()) return info.mtimeMs;
  let newest = info.mtimeMs;
  for (const entry of readdirSync(path)) newest = Math.max(newest, newestModification(join(path, entry)));
  return newest;
}

/** True when dist/ is missing or older than one of the build inputs. */
function buildIsStale(): boolean {
  if (!existsSync(BUILT_INDEX)) return true;
  const builtAt = statSync(BUILT_INDEX).mtimeMs;
  return BUILD_INPUTS.some((input) => newestModification(join(ROOT, input)) > builtAt);
}

/** Runs `vite build` (vite's own CLI, without npx) with its output on stderr; true on success. */
function buildApp(): boolean {
  // vite's exports do not include its bin; find it next to its package.json.
  const vitePackage = createRequire(import.meta.url).resolve('vite/package.json');
  const viteBin = join(dirname(vitePackage), 'bin', 'vite.js');
  log('building the app (vite build) ...');
  const result = spawnSync(process.execPath, [viteBin, 'build'], { cwd: ROOT, stdio: ['ignore', process.stderr, process.stderr] });
  if (result.error !== undefined) log(`vite could not be run: ${result.error.message}`);
  return result.status === 0;
}

async function start(): Promise<void> {
  const args = process.argv.slice(2);
  const wantsStatic = !args.some((arg) => arg === '--no-static' || arg.startsWith('--static') || arg === '--help' || arg === '-h');
  if (wantsStatic) {
    if (!existsSync(join(ROOT, 'index.html'))) {
      log('no index.html at the repository root yet, so there is no app to build; starting the bridge without it');
      args.push('--no-static');
    } else if (buildIsStale()) {
      if (!buildApp()) {
        log('the app did not build (see the vite output above); starting the bridge without it');
        args.push('--no-static');
      }
    } else {
      log('dist/ is up to date');
    }
  }
  const handle = await runBridgeCli(args);
  if (handle === null && process.exitCode === undefined) process.exitCode = 0;
}

void start();
