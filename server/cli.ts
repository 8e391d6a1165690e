import { parseArgs } from 'node:util';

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
  --max-viewers N        most connections at once (default 1000)
  --static DIR           directory of the built app (default dist/ when it exists)
  --no-static            serve no app, only a short note at /
  --allow-origin ORIGIN  also accept browser pages from ORIGIN (repeatable; * accepts any)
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
  const port = parseInteger(values.port ?? '8080', '--port', 0, 65535);
  if (typeof port === 'string') return { kind: 'error', message: port };
  const maxViewers = parseInteger(values['max-viewers'] ?? '1000', '--max-viewers', 1, 100_000);
  if (typeof maxViewers === 'string') return { kind: 'error', message: maxViewers };
  const source = values.source;
  if (source !== undefined && !/^(replay:.+|stdin|none|nite2(:.+)?)$/.test(source)) {
    return { kind: 'error', message: `--source: expected replay:FILE, stdin, nite2[:PATH] or none, got "${source}"` };
  }
  const publishToken = values['publish-token'] ?? (env.HOTEN_PUBLISH_TOKEN !== undefined && env.HOTEN_PUBLISH_TOKEN !== '' ? env.HOTEN_PUBLISH_TOKEN : undefined);
  if (publishToken !== undefined && (publishToken.length < 1 || publishToken.length > 256)) {
    return { kind: 'error', message: '--publish-token: expected 1 to 256 characters' };
  }
  return {
    kind: 'run',
    options: {
      source,
      loop: values['no-loop'] !== true,
      record: values.record,
      privacy: values.privacy === true,
      publishToken,
      host: values.host ?? '127.0.0.1',
      port,
      maxViewers,
      staticRoot: values.static,
      noStatic: values['no-static'] === true,
      allowedOrigins: values['allow-origin'] ?? [],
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
      'exit-on-end': { type: 'boolean' },
      help: { type: 'boolean', short: 'h' },
    },
  });
}
