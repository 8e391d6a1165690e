import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { SENSOR_JOINTS } from '../../src/skeleton/sensorJoints';

/** Helpers for tests that need recording files on disk: a temporary directory and valid lines. */

export const HEADER_LINE = JSON.stringify({ format: 'skeleton-recording', version: 1, fps: 30, units: 'mm', joints: SENSOR_JOINTS, source: 'test' });

/** A valid frame line at time `t` ms with one tracked user. */
export function frameLine(t: number, frame: number): string {
  const joint = [10 + frame, 1500, 2000, 1, 0, 0, 0, 1, 1];
  return JSON.stringify({ t, frame, users: [{ id: 1, state: 'tracked', joints: Array.from({ length: 15 }, () => joint) }] });
}

/** Creates a temporary directory; `cleanup` removes it. */
export function createTempDir(prefix: string): { dir: string; write(name: string, text: string): string; cleanup(): void } {
  const dir = mkdtempSync(join(tmpdir(), `hoten-${prefix}-`));
  return {
    dir,
    write(name, text) {
      const file = join(dir, name);
      writeFileSync(file, text);
      return file;
    },
    cleanup() {
      rmSync(dir, { recursive: true, force: true });
    },
  };
}
