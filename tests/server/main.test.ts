import { spawn, type ChildProcess } from 'node:child_process';
import { afterAll, describe, expect, it } from 'vitest';
import { readRecordingFile } from '../../src/recording/readRecordingFile';
import { createTempDir } from '../recording/testFiles';
import { connectClient } from './bridgeTestKit';

const temp = createTempDir('main');
afterAll(() => temp.cleanup());

/** Runs server/main.ts in a child process (as `npm run bridge` does, through tsx). */
function runBridge(args: string[]): { child: ChildProcess; stdout: () => string; stderr: () => string; exited: Promise<number | null> } {
  const child = spawn(process.execPath, ['--import', 'tsx', 'server/main.ts', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  let err = '';
  child.stdout?.on('data', (data: Buffer) => (out += data.toString()));
  child.stderr?.on('data', (data: Buffer) => (err += data.toString()));
  const exited = new Promise<number | null>((resolve) => child.on('close', (code) => resolve(code)));
  return { child, stdout: () => out, stderr: () => err, exited };
}

async function listeningPort(stdout: () => string, exited: Promise<unknown>): Promise<number> {
  for (let i = 0; i < 200; i++) {
    const match = /listening on http:\/\/127\.0\.0\.1:(\d+)\//.exec(stdout());
    if (match !== null) return Number(match[1]);
    const done = await Promise.race([exited.then(() => true), new Promise((resolve) => setTimeout(() => resolve(false), 50))]);
    if (done === true) break;
  }
  throw new Error(`bridge did not start: ${stdout()}`);
}

describe('server/main.ts', () => {
  it('must print the port for --port 0, serve frames, and exit 0 on SIGTERM after closing sockets with 1001', async () => {
    const run = runBridge(['--port', '0', '--source', 'replay:tests/fixtures/tiny/tiny.skel.jsonl', '--privacy']);
    const port = await listeningPort(run.stdout, run.exited);
    const viewer = await connectClient(`ws://127.0.0.1:${port}/ws`);
    const frame = (await viewer.waitFor((m) => m.type === 'frame')) as { frame: { users: { joints: unknown[] }[] } };
    expect(frame.frame.users[0].joints[8]).toBeNull();
    run.child.kill('SIGTERM');
    expect(await viewer.closed).toEqual({ code: 1001, reason: 'bridge shutting down' });
    expect(await run.exited).toBe(0);
    expect(run.stderr()).toContain('SIGTERM: shutting down');
  });

  it('must record a non-looping replay and exit at its end with --exit-on-end', async () => {
    const file = `${temp.dir}/cli.skel.jsonl`;
    const run = runBridge(['--port', '0', '--source', 'replay:tests/fixtures/tiny/two-users-truth.skel.jsonl', '--no-loop', '--exit-on-end', '--privacy', '--record', file]);
    expect(await run.exited).toBe(0);
    const recorded = await readRecordingFile(file);
    expect(recorded.frames).toHaveLength(3);
    expect(recorded.frames.every((frame) => frame.users.every((user) => user.truth === undefined && user.joints[12] === null))).toBe(true);
  });

  it('must exit 1 naming file:line:field for an invalid replay, and 2 for bad flags', async () => {
    const bad = temp.write('bad.skel.jsonl', '{"format":"skeleton-recording","version":1,"fps":0}\n');
    const invalid = runBridge(['--port', '0', '--source', `replay:${bad}`]);
    expect(await invalid.exited).toBe(1);
    expect(invalid.stderr()).toContain(`SOURCE_INVALID: ${bad}:1: fps: expected a positive number`);
    const usage = runBridge(['--port', 'many']);
    expect(await usage.exited).toBe(2);
    expect(usage.stderr()).toContain('--port: expected an integer');
  });
});
