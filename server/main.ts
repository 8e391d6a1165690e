import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { startBridge, type BridgeHandle } from './bridge';
import { BRIDGE_USAGE, parseBridgeArgs } from './cli';
import { createSourceFromSpec, repoRoot } from './createSource';
import { stderrLog } from './log';
import { SourceError } from './sources/SkeletonSource';

/**
 * The bridge as a program: flags → source → startBridge, and a clean shutdown on SIGINT or
 * SIGTERM (sockets closed with 1001, source stopped, recording flushed, exit 0).
 * Exit codes: 0 after a clean shutdown, 1 when the bridge cannot start, 2 for bad flags.
 */

const LOOPBACK = new Set(['127.0.0.1', 'localhost', '::1']);

/** Runs the bridge with `argv` (flags only). Resolves once it is listening; the process then runs until a signal. */
export async function runBridgeCli(argv: readonly string[]): Promise<BridgeHandle | null> {
  const parsed = parseBridgeArgs(argv, process.env);
  if (parsed.kind === 'help') {
    process.stdout.write(BRIDGE_USAGE);
    return null;
  }
  if (parsed.kind === 'error') {
    process.stderr.write(`${parsed.message}\n\n${BRIDGE_USAGE}`);
    process.exitCode = 2;
    return null;
  }
  const options = parsed.options;
  const log = stderrLog;
  const distDir = join(repoRoot(), 'dist');
  const staticRoot = options.noStatic ? null : (options.staticRoot ?? (existsSync(join(distDir, 'index.html')) ? distDir : null));
  if (staticRoot === null) log(options.noStatic ? 'serving no app (--no-static); a short note at /' : 'no built app (dist/index.html); serving a short note at /');
  if (!LOOPBACK.has(options.host)) log(`listening on ${options.host}: reachable from other machines`);

  let handle: BridgeHandle | undefined;
  let stopping = false;
  let endedBeforeListening = false;
  async function shutdown(reason: string): Promise<void> {
    if (handle === undefined) {
      endedBeforeListening = true;
      return;
    }
    if (stopping) return;
    stopping = true;
    log(`${reason}: shutting down`);
    await handle.close();
    process.exit(0);
  }
  try {
    const source = await createSourceFromSpec(options.source, { loop: options.loop, log });
    handle = await startBridge({
      host: options.host,
      port: options.port,
      staticRoot,
      source,
      privacy: options.privacy,
      recordPath: options.record,
      publishToken: options.publishToken,
      maxViewers: options.maxViewers,
      allowedOrigins: options.allowedOrigins,
      allowedHosts: options.allowedHosts,
      allowConnect: options.allowConnect,
      onSourceEnd: options.exitOnEnd ? () => void shutdown('source ended') : undefined,
      log,
    });
  } catch (error) {
    const code = error instanceof SourceError ? error.code : ((error as NodeJS.ErrnoException).code ?? 'START_FAILED');
    process.stderr.write(`bridge: ${code}: ${error instanceof Error ? error.message : String(error)}\n`);
    process.exitCode = 1;
    return null;
  }
  const privacyNote = options.privacy ? ', privacy on' : '';
  log(`source ${options.source ?? 'default replay'}${privacyNote}${options.record !== undefined ? `, recording to ${options.record}` : ''}`);
  process.stdout.write(`listening on ${handle.url} (WebSocket ${handle.socketUrl})\n`);
  const onSignal = (signal: NodeJS.Signals): void => {
    // A second signal while shutting down means "now".
    if (stopping) process.exit(130);
    void shutdown(signal);
  };
  process.on('SIGINT', onSignal);
  process.on('SIGTERM', onSignal);
  if (endedBeforeListening) void shutdown('source ended');
  return handle;
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  void runBridgeCli(process.argv.slice(2));
}
