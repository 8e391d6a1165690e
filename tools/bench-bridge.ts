import { fork, type ChildProcess } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { monitorEventLoopDelay, type IntervalHistogram } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { WebSocket } from 'ws';
import { startBridge } from '../server/bridge';
import { createSyntheticSource } from '../server/syntheticSource';
import { percentile } from '../src/math/statistics';

/**
 * npm run bench:bridge [-- --json] [--seconds S] [--levels 1,100,500] [--viewer-processes 2]
 *
 * Measures the bridge relaying a synthetic 30 fps source to N loopback viewers. Three kinds
 * of process, so the bridge's CPU can be read on its own:
 *   - this one (orchestrator): forks the others, aligns their clocks, prints the result;
 *   - one bridge process: startBridge + the synthetic source; reports process.cpuUsage();
 *   - viewer processes (two by default): the ws clients, split evenly, timing every frame.
 *
 * Latency = receive time − emit time. Every process reads the same system clock,
 * performance.timeOrigin + performance.now() (wall clock with sub-ms resolution); the
 * remaining offset between processes is measured over IPC (half the shortest round trip,
 * typically < 0.1 ms) and removed. Emit time is the moment the source hands the frame to
 * the bridge, so latency covers validation, privacy check, serialisation, the send loop over
 * all viewers, the kernel, and the viewer process's own event loop.
 */

type Message = Record<string, unknown> & { type: string };
const clock = (): number => performance.timeOrigin + performance.now();
const log = (line: string): void => void process.stderr.write(`[bench] ${line}\n`);

/** Event-loop delay of this process (p99, max in ms) since the last reset: how late callbacks ran. */
function loopDelay(histogram: IntervalHistogram): { p99: number; max: number } {
  const result = { p99: histogram.percentile(99) / 1e6, max: histogram.max / 1e6 };
  histogram.reset();
  return result;
}

// ---- bridge process --------------------------------------------------------------------

async function runBridgeWorker(): Promise<void> {
  let emitDurations: number[] = [];
  const source = createSyntheticSource({ fps: 30, clock, onEmitted: (ms) => emitDurations.push(ms) });
  const bridge = await startBridge({ port: 0, source, maxViewers: 5000, heartbeatMs: 60_000, log: (line) => log(`bridge: ${line}`) });
  const delays = monitorEventLoopDelay({ resolution: 1 });
  delays.enable();
  process.send?.({ type: 'ready', port: bridge.port, startedAt: source.startedAt });
  process.on('message', (message: Message) => {
    if (message.type === 'clock') process.send?.({ type: 'clock', now: clock() });
    if (message.type === 'mark') {
      const sorted = Float64Array.from(emitDurations).sort();
      emitDurations = [];
      const sendLoop = { p50: percentileMs(sorted, 50), p99: percentileMs(sorted, 99) };
      process.send?.({ type: 'mark', cpu: process.cpuUsage(), wall: performance.now(), stats: bridge.stats(), loopDelay: loopDelay(delays), sendLoop });
    }
    if (message.type === 'stop') void bridge.close().then(() => process.exit(0));
  });
}

// ---- viewer process --------------------------------------------------------------------

async function runViewerWorker(): Promise<void> {
  let clients: WebSocket[] = [];
  let emitBase = Number.NaN;
  let recording = false;
  let latencies: number[] = [];
  let gaps = 0;
  let cpuAtStart = process.cpuUsage();
  const delays = monitorEventLoopDelay({ resolution: 1 });
  delays.enable();
  const T_KEY = Buffer.from('"frame":{"t":');
  const SEQ_KEY = Buffer.from('"seq":');

  const open = (url: string): Promise<WebSocket> =>
    new Promise((resolve, reject) => {
      const ws = new WebSocket(url, { perMessageDeflate: false });
      let lastSeq = -1;
      ws.on('error', reject);
      ws.on('open', () => resolve(ws));
      ws.on('message', (data: Buffer) => {
        const receivedAt = clock();
        const at = data.indexOf(T_KEY);
        if (at < 0) return;
        // Only t and seq are read, from short slices: decoding or parsing the whole message
        // would load the 2 cores the bridge runs on and inflate the latency being measured.
        const t = Number.parseFloat(data.toString('latin1', at + T_KEY.length, at + T_KEY.length + 24));
        const seqAt = data.indexOf(SEQ_KEY) + SEQ_KEY.length;
        const seq = Number.parseInt(data.toString('latin1', seqAt, seqAt + 16), 10);
        if (recording) {
          latencies.push(receivedAt - (emitBase + t));
          if (lastSeq >= 0 && seq > lastSeq + 1) gaps += seq - lastSeq - 1;
        }
        lastSeq = seq;
      });
    });

  process.on('message', (message: Message) => {
    void (async () => {
      switch (message.type) {
        case 'clock':
          return process.send?.({ type: 'clock', now: clock() });
        case 'connect': {
          const count = message.count as number;
          // Batches of 50 keep the accept backlog from overflowing.
          for (let i = 0; i < count; i += 50) clients.push(...(await Promise.all(Array.from({ length: Math.min(50, count - i) }, () => open(message.url as string)))));
          return process.send?.({ type: 'connected' });
        }
        case 'record':
          cpuAtStart = process.cpuUsage();
          emitBase = message.emitBase as number;
          latencies = [];
          gaps = 0;
          delays.reset();
          recording = true;
          return;
        case 'report':
          recording = false;
          return process.send?.({ type: 'report', latencies, gaps, loopDelay: loopDelay(delays), cpu: process.cpuUsage(cpuAtStart) });
        case 'disconnect':
          await Promise.all(clients.map((ws) => new Promise<void>((resolve) => (ws.readyState === WebSocket.CLOSED ? resolve() : (ws.once('close', () => resolve()), ws.close())))));
          clients = [];
          return process.send?.({ type: 'disconnected' });
        case 'exit':
          process.exit(0);
      }
    })().catch((error: unknown) => {
      // A viewer that cannot connect (refused, reset) ends the run with a line, not a stack trace.
      process.stderr.write(`bench:bridge: a viewer process failed: ${error instanceof Error ? error.message : String(error)}\n`);
      process.exit(1);
    });
  });
}

// ---- orchestrator ----------------------------------------------------------------------

function request(child: ChildProcess, message: Message, reply: string): Promise<Message> {
  return new Promise((resolve) => {
    const onMessage = (received: Message): void => {
      if (received.type !== reply) return;
      child.off('message', onMessage);
      resolve(received);
    };
    child.on('message', onMessage);
    child.send(message);
  });
}

/** Offset of the child's clock from ours, ms: the sample with the shortest round trip wins. */
async function clockOffset(child: ChildProcess): Promise<number> {
  let best = { rtt: Infinity, offset: 0 };
  for (let i = 0; i < 30; i++) {
    const sentAt = clock();
    const reply = await request(child, { type: 'clock' }, 'clock');
    const receivedAt = clock();
    if (receivedAt - sentAt < best.rtt) best = { rtt: receivedAt - sentAt, offset: (reply.now as number) - (sentAt + receivedAt) / 2 };
  }
  return best.offset;
}

/** p in [0, 100] of sorted samples (math/statistics.ts's convention); NaN when empty. */
function percentileMs(sorted: Float64Array, p: number): number {
  return percentile(sorted, p / 100) ?? Number.NaN;
}

/** Busy and total CPU time of the whole machine so far, ms (Linux /proc/stat), or null elsewhere. */
function machineCpu(): { busy: number; total: number } | null {
  if (!existsSync('/proc/stat')) return null;
  const fields = readFileSync('/proc/stat', 'utf8').split('\n')[0].trim().split(/\s+/).slice(1).map(Number);
  const total = fields.reduce((sum, value) => sum + value, 0);
  // Fields: user nice system idle iowait irq softirq steal ...; idle + iowait is not busy. Jiffies are 10 ms.
  return { busy: (total - fields[3] - fields[4]) * 10, total: total * 10 };
}

const round = (value: number, decimals: number): number => Math.round(value * 10 ** decimals) / 10 ** decimals;

interface LevelResult {
  p50_ms: number;
  p99_ms: number;
  cpu_percent: number;
  dropped_frames: number;
}

async function runOrchestrator(argv: string[]): Promise<void> {
  const flag = (name: string): string | undefined => {
    const index = argv.indexOf(name);
    return index >= 0 ? argv[index + 1] : undefined;
  };
  const json = argv.includes('--json');
  const seconds = Number(flag('--seconds') ?? '6');
  const levels = (flag('--levels') ?? '1,100,500').split(',').map(Number);
  const viewerProcesses = Number(flag('--viewer-processes') ?? '2');
  const self = fileURLToPath(import.meta.url);
  const spawnWorker = (role: string): ChildProcess => {
    const child = fork(self, ['--worker', role], { stdio: ['ignore', 'ignore', 'inherit', 'ipc'] });
    // A worker that fails (its own line is on stderr) ends the run, instead of leaving it waiting.
    child.once('exit', (code) => {
      if (code !== 0 && code !== null) {
        log(`the ${role} process exited with code ${code}; stopping`);
        process.exit(1);
      }
    });
    return child;
  };

  const bridge = spawnWorker('bridge');
  const ready = await new Promise<Message>((resolve) => bridge.once('message', resolve));
  const url = `ws://127.0.0.1:${ready.port as number}/ws`;
  const viewers = Array.from({ length: viewerProcesses }, () => spawnWorker('viewers'));
  const bridgeOffset = await clockOffset(bridge);
  const viewerOffsets = await Promise.all(viewers.map(clockOffset));
  log(`clock offsets from this process: bridge ${bridgeOffset.toFixed(3)} ms, viewers ${viewerOffsets.map((o) => o.toFixed(3)).join(', ')} ms`);

  const results: Record<string, LevelResult> = {};
  for (const level of levels) {
    const shares = viewers.map((_, i) => Math.floor(level / viewers.length) + (i < level % viewers.length ? 1 : 0));
    await Promise.all(viewers.map((child, i) => (shares[i] > 0 ? request(child, { type: 'connect', url, count: shares[i] }, 'connected') : undefined)));
    await new Promise((resolve) => setTimeout(resolve, 1000));
    const before = await request(bridge, { type: 'mark' }, 'mark');
    const machineBefore = machineCpu();
    // The synthetic source's t = 0 on the bridge clock, moved onto each viewer's clock.
    viewers.forEach((child, i) => child.send({ type: 'record', emitBase: (ready.startedAt as number) - bridgeOffset + viewerOffsets[i] }));
    await new Promise((resolve) => setTimeout(resolve, seconds * 1000));
    const reports = await Promise.all(viewers.map((child) => request(child, { type: 'report' }, 'report')));
    const after = await request(bridge, { type: 'mark' }, 'mark');
    const machineAfter = machineCpu();
    await Promise.all(viewers.map((child) => request(child, { type: 'disconnect' }, 'disconnected')));

    const samples = Float64Array.from(reports.flatMap((report) => report.latencies as number[])).sort();
    const cpuBefore = before.cpu as NodeJS.CpuUsage;
    const cpuAfter = after.cpu as NodeJS.CpuUsage;
    const cpuMs = (cpuAfter.user - cpuBefore.user + cpuAfter.system - cpuBefore.system) / 1000;
    const wallMs = (after.wall as number) - (before.wall as number);
    const dropped = (after.stats as { droppedFrames: number }).droppedFrames - (before.stats as { droppedFrames: number }).droppedFrames;
    const gaps = reports.reduce((sum, report) => sum + (report.gaps as number), 0);
    const delayText = (d: unknown): string => {
      const { p99, max } = d as { p99: number; max: number };
      return `p99 ${p99.toFixed(1)}/max ${max.toFixed(1)} ms`;
    };
    const sendLoop = after.sendLoop as { p50: number; p99: number };
    log(`${level} viewers: bridge work per frame (validate, serialise, send to all) p50 ${sendLoop.p50.toFixed(2)} ms, p99 ${sendLoop.p99.toFixed(2)} ms`);
    if (machineBefore !== null && machineAfter !== null) {
      const viewerCpuMs = reports.reduce((sum, report) => sum + ((report.cpu as NodeJS.CpuUsage).user + (report.cpu as NodeJS.CpuUsage).system) / 1000, 0);
      const busyMs = machineAfter.busy - machineBefore.busy;
      const capacityMs = machineAfter.total - machineBefore.total;
      // What the rest of the machine used meanwhile: it competes with the bridge for the cores.
      const othersPercent = (100 * (busyMs - cpuMs - viewerCpuMs)) / capacityMs;
      log(`${level} viewers: machine ${cpus().length} cores ${round((100 * busyMs) / capacityMs, 0)}% busy; bridge ${round((100 * cpuMs) / capacityMs, 0)}%, viewer processes ${round((100 * viewerCpuMs) / capacityMs, 0)}%, everything else ${round(Math.max(0, othersPercent), 0)}% of all cores`);
    }
    log(`${level} viewers: event-loop delay bridge ${delayText(after.loopDelay)}, viewers ${reports.map((report) => delayText(report.loopDelay)).join('; ')}`);
    results[String(level)] = { p50_ms: round(percentileMs(samples, 50), 3), p99_ms: round(percentileMs(samples, 99), 3), cpu_percent: round((100 * cpuMs) / wallMs, 1), dropped_frames: dropped };
    log(`${level} viewers: ${samples.length} frames received, p50 ${results[level].p50_ms} ms, p99 ${results[level].p99_ms} ms, max ${round(samples[samples.length - 1] ?? NaN, 3)} ms, bridge CPU ${results[level].cpu_percent}% of one core, dropped ${dropped}, seq gaps seen by viewers ${gaps}`);
  }

  bridge.send({ type: 'stop' });
  for (const child of viewers) child.send({ type: 'exit' });
  const output = { viewers: results };
  if (json) process.stdout.write(`${JSON.stringify(output)}\n`);
  else {
    process.stdout.write('viewers   p50 ms   p99 ms   bridge CPU %   dropped\n');
    for (const [level, result] of Object.entries(results)) {
      process.stdout.write(`${level.padStart(7)} ${String(result.p50_ms).padStart(8)} ${String(result.p99_ms).padStart(8)} ${String(result.cpu_percent).padStart(14)} ${String(result.dropped_frames).padStart(9)}\n`);
    }
  }
}

const workerIndex = process.argv.indexOf('--worker');
const role = workerIndex >= 0 ? process.argv[workerIndex + 1] : undefined;
// A worker whose orchestrator is gone (crashed, interrupted) must not linger.
if (role !== undefined) process.on('disconnect', () => process.exit(0));
const main = role === 'bridge' ? runBridgeWorker() : role === 'viewers' ? runViewerWorker() : runOrchestrator(process.argv.slice(2));
main.catch((error: unknown) => {
  log(error instanceof Error ? (error.stack ?? error.message) : String(error));
  process.exit(1);
});
