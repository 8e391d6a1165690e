import { join } from 'node:path';
import { type BridgeHandle, startBridge } from '../../server/bridge';
import { createReplaySource } from '../../server/sources/ReplaySource';
import { REPO_ROOT } from './appBuild';

export interface PageBridge {
  readonly handle: BridgeHandle;
  /** The bridge's log lines (kept for failure messages instead of printed). */
  readonly log: string[];
  close(): Promise<void>;
}

/**
 * Starts the bridge in this process on a free port, serving the built app and replaying a
 * recording (looped) to the default room.
 *
 * @param fixture path relative to the repository, e.g. tests/fixtures/default.skel.jsonl.
 */
export async function startPageBridge(staticRoot: string, fixture: string, options: { privacy?: boolean } = {}): Promise<PageBridge> {
  const log: string[] = [];
  const handle = await startBridge({
    port: 0,
    staticRoot,
    source: createReplaySource(join(REPO_ROOT, fixture), { loop: true }),
    privacy: options.privacy ?? false,
    log: (line) => log.push(line),
  });
  return { handle, log, close: () => handle.close() };
}
