import { spawn } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync } from 'node:fs';
import { mkdir, readdir, readFile, rename, rm, stat, writeFile } from 'node:fs/promises';
import { join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

/**
 * A fresh `vite build` of the app for the browser tests, made once per change of the sources:
 * the output lives in tests/.tmp/e2e-app-<hash of index.html, src/ and public/>, so every test
 * file (each in its own worker) reuses it, and a lock directory makes sure only one of them
 * builds while the others wait.
 */

export const REPO_ROOT = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const TMP_ROOT = join(REPO_ROOT, 'tests/.tmp');
const INPUTS = ['index.html', 'vite.config.ts', 'src', 'public'];
const BUILD_TIMEOUT_MS = 120_000;
const DONE_MARKER = '.build-complete';

async function listFiles(path: string): Promise<string[]> {
  const info = await stat(path);
  if (!info.isDirectory()) return [path];
  const entries = await readdir(path, { withFileTypes: true });
  const nested = await Promise.all(entries.map((entry) => listFiles(join(path, entry.name))));
  return nested.flat();
}

/** Hash of every input file's path and content. */
async function inputHash(): Promise<string> {
  const hash = createHash('sha256');
  const files = (await Promise.all(INPUTS.map((input) => listFiles(join(REPO_ROOT, input))))).flat().sort();
  for (const file of files) {
    hash.update(relative(REPO_ROOT, file));
    hash.update('\0');
    hash.update(await readFile(file));
  }
  return hash.digest('hex').slice(0, 16);
}

function runViteBuild(outDir: string): Promise<void> {
  return new Promise((resolvePromise, reject) => {
    const vite = join(REPO_ROOT, 'node_modules/vite/bin/vite.js');
    const child = spawn(process.execPath, [vite, 'build', '--outDir', outDir, '--emptyOutDir', '--logLevel', 'warn'], { cwd: REPO_ROOT, stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (chunk: Buffer) => (output += chunk.toString()));
    child.stderr.on('data', (chunk: Buffer) => (output += chunk.toString()));
    const timer = setTimeout(() => child.kill('SIGKILL'), BUILD_TIMEOUT_MS);
    child.on('error', (error) => {
      clearTimeout(timer);
      reject(error);
    });
    child.on('close', (code, signal) => {
      clearTimeout(timer);
      if (code === 0) resolvePromise();
      else reject(new Error(`vite build failed (${signal ?? `exit ${code}`}):\n${output}`));
    });
  });
}

async function sleep(ms: number): Promise<void> {
  await new Promise((resolveSleep) => setTimeout(resolveSleep, ms));
}

/**
 * Returns the directory of an up-to-date build of the app, building it if needed.
 * HOTEN_E2E_APP_DIR=dir tests an existing build instead (e.g. a release's dist/).
 */
export async function buildAppOnce(): Promise<string> {
  const given = process.env.HOTEN_E2E_APP_DIR;
  if (given !== undefined && given !== '') {
    if (!existsSync(join(given, 'index.html'))) throw new Error(`HOTEN_E2E_APP_DIR=${given} has no index.html; build the app there first (npx vite build --outDir ${given})`);
    return resolve(given);
  }
  await mkdir(TMP_ROOT, { recursive: true });
  const outDir = join(TMP_ROOT, `e2e-app-${await inputHash()}`);
  const lock = `${outDir}.lock`;
  const deadline = Date.now() + BUILD_TIMEOUT_MS + 10_000;
  for (;;) {
    if (existsSync(join(outDir, DONE_MARKER))) return outDir;
    try {
      await mkdir(lock);
      break;
    } catch (error) {
      if ((error as NodeJS.ErrnoException).code !== 'EEXIST') throw error;
      // Another test file is building; a lock older than the build timeout is left from a killed run.
      const age = Date.now() - (await stat(lock).catch(() => ({ mtimeMs: Date.now() }))).mtimeMs;
      if (age > BUILD_TIMEOUT_MS) await rm(lock, { recursive: true, force: true });
      if (Date.now() > deadline) throw new Error(`timed out waiting for another test file to build the app (lock ${lock})`);
      await sleep(200);
    }
  }
  try {
    if (existsSync(join(outDir, DONE_MARKER))) return outDir;
    const partial = `${outDir}.partial`;
    await rm(partial, { recursive: true, force: true });
    await runViteBuild(partial);
    await writeFile(join(partial, DONE_MARKER), new Date().toISOString());
    await rm(outDir, { recursive: true, force: true });
    await rename(partial, outDir);
    await removeOldBuilds(outDir);
    return outDir;
  } finally {
    await rm(lock, { recursive: true, force: true });
  }
}

/** Keeps tests/.tmp small: other e2e builds not touched for an hour are removed. */
async function removeOldBuilds(keep: string): Promise<void> {
  for (const name of await readdir(TMP_ROOT)) {
    const path = join(TMP_ROOT, name);
    if (!name.startsWith('e2e-app-') || path === keep || name.endsWith('.lock')) continue;
    const info = await stat(path).catch(() => null);
    if (info !== null && Date.now() - info.mtimeMs > 3_600_000) await rm(path, { recursive: true, force: true });
  }
}
