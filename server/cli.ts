import { parseArgs } from 'node:util';
import { BRIDGE_DEFAULTS } from './bridgeDefaults';
import { parseAllowedHost } from './hostPolicy';
import { parseConnectSource } from './securityHeaders';

/**
 * Command-line flags of the bridge (`npm run bridge -- ...`, `npm start -- ...`).
 */
export interface BridgeCliOptions {
  /** replay:FILE | stdin | nite2[:PATH] | none; undefined means the default replay. */
  source?: string;
  loop: boolean;
  record?: string;
  privacy: boolean;
  publishToken?: string;
  host: string;
  port: number;
  maxViewers: number;
  staticRoot?: string;
  /** Serve no app at all (only the short note at '/'), e.g. after a failed build. */
  noStatic: boolean;
  allowedOrigins: string[];
  /** Names the bridge answers to besides loopback and --host (a LAN name, a reverse proxy). */
  allowedHosts: string[];
  /** Origins the page may load from or connect to besides its own (Content-Security-Policy). */
  allowConnect: string[];
  exitOnEnd: boolean;
}

export type CliParseResult = { kind: 'run'; options: BridgeCliOptions } | { kind: 'help' } | { kind: 'error'; message: string };

/** The --help text. */
export const BRIDGE_USAGE = `Usage: npm run bridge -- [options]      (npm start -- [options] builds the app first)

  --source SPEC          replay:FILE | stdin | nite2[:LIBRARY_PATH] | none
                         default: replay:tests/fixtures/default.skel.jsonl
  --no-loop              play a replay once instead of looping
  --record FILE          write the source's frames, after the privacy filter, to FILE
  --privacy              send only head, neck, shoulders, elbows and hands; the rest is null
  --publish-token TOKEN  let remote clients with this token publish to a room
                         (or set HOTEN_PUBLISH_TOKEN, which keeps it out of the process list)
  --host HOST            interface to listen on (default 127.0.0.1: this machine only)
  --port PORT            TCP port (default 8080; 0 picks a free one and prints it)
  --allowed-host NAME    also answer to NAME or NAME:PORT, e.g. a LAN name or a reverse
                         proxy's name (repeatable); other names get 421 (docs/security.md)
  --max-viewers N        most WebSocket connections at once (default 1000)
  --static DIR           directory of the built app (default dist/ when it exists)
  --no-static            serve no app, only a short note at /
  --allow-origin ORIGIN  also let pages of ORIGIN open the socket, e.g. the vite dev server
                         http://127.0.0.1:5173 (repeatable; * accepts any page)
  --allow-connect ORIGIN let the page load avatars from, or connect to, ORIGIN
                         (e.g. https://models.example; repeatable)
  --exit-on-end          exit when the source has no more frames
  --help                 show this text

WebSocket: ws://HOST:PORT/ws?room=NAME (protocol: docs/protocol.md)
`;

function parseInteger(text: string, flag: string, min: number, max: number): number | string {
  if (!/^\d+$/.test(text)) return `${flag}: expected an integer, got "${text}"`;
  const value = Number(text);
  if (value < min || value > max) return `${flag}: expected ${min}..${max}, got ${value}`;
  return value;
}

/** Parses the bridge's argv (without node and the script). Never throws. */
export function parseBridgeArgs(argv: readonly string[], env: NodeJS.ProcessEnv = {}): CliParseResult {
  let values: ReturnType<typeof parse>['values'];
  try {
    values = parse(argv).values;
  } catch (error) {
    return { kind: 'error', message: error instanceof Error ? error.message : String(error) };
  }
  if (values.help === true) return { kind: 'help' };
  const port = parseInteger(values.port ?? String(BRIDGE_DEFAULTS.port), '--port', 0, 65535);
  if (typeof port === 'string') return { kind: 'error', message: port };
  const maxViewers = parseInteger(values['max-viewers'] ?? String(BRIDGE_DEFAULTS.maxViewers), '--max-viewers', 1, 100_000);
  if (typeof maxViewers === 'string') return { kind: 'error', message: maxViewers };
  const source = values.source;
  if (source !== undefined && !/^(replay:.+|stdin|none|nite2(:.+)?)$/.test(source)) {
    return { kind: 'error', message: `--source: expected replay:FILE, stdin, nite2[:PATH] or none, got "${source}"` };
  }
  const publishToken = values['publish-token'] ?? (env.HOTEN_PUBLISH_TOKEN !== undefined && env.HOTEN_PUBLISH_TOKEN !== '' ? env.HOTEN_PUBLISH_TOKEN : undefined);
  if (publishToken !== undefined && (publishToken.length < 1 || publishToken.length > 256)) {
    return { kind: 'error', message: '--publish-token: expected 1 to 256 characters' };
  }
  const allowedHosts = values['allowed-host'] ?? [];
  const badHost = allowedHosts.find((name) => parseAllowedHost(name) === null);
  if (badHost !== undefined) return { kind: 'error', message: `--allowed-host: expected NAME or NAME:PORT (e.g. studio.lan or studio.lan:8080), got "${badHost}"` };
  const allowConnect = values['allow-connect'] ?? [];
  const badSource = allowConnect.find((origin) => parseConnectSource(origin) === null);
  if (badSource !== undefined) return { kind: 'error', message: `--allow-connect: expected an origin like https://models.example or ws://10.0.0.5:8080, got "${badSource}"` };
  return {
    kind: 'run',
    options: {
      source,
      loop: values['no-loop'] !== true,
      record: values.record,
      privacy: values.privacy === true,
      publishToken,
      host: values.host ?? BRIDGE_DEFAULTS.host,
      port,
      maxViewers,
      staticRoot: values.static,
      noStatic: values['no-static'] === true,
      allowedOrigins: values['allow-origin'] ?? [],
      allowedHosts,
      allowConnect,
      exitOnEnd: values['exit-on-end'] === true,
    },
  };
}

function parse(argv: readonly string[]) {
  return parseArgs({
    args: [...argv],
    strict: true,
    allowPositionals: false,
    options: {
      source: { type: 'string' },
      'no-loop': { type: 'boolean' },
      record: { type: 'string' },
      privacy: { type: 'boolean' },
      'publish-token': { type: 'string' },
      host: { type: 'string' },
      port: { type: 'string' },
      'max-viewers': { type: 'string' },
      static: { type: 'string' },
      'no-static': { type: 'boolean' },
      'allow-origin': { type: 'string', multiple: true },
      'allowed-host': { type: 'string', multiple: true },
      'allow-connect': { type: 'string', multiple: true },
      'exit-on-end': { type: 'boolean' },
      help: { type: 'boolean', short: 'h' },
    },
  });
}
