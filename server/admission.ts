import type { IncomingMessage } from 'node:http';
import type { Duplex } from 'node:stream';
import { DEFAULT_ROOM, SOCKET_PATH } from '../src/protocol/protocolLimits';
import type { HostPolicy } from './hostPolicy';
import type { Log } from './log';
import { isLoopbackAddress } from './loopback';
import { REFUSAL_HEADERS, securityHeaders } from './securityHeaders';
import type { RequestHandler } from './staticFiles';

/**
 * The one place a request is let in or turned away, before anything is served: the Host of
 * every HTTP request and WebSocket upgrade (421 when the bridge does not answer to it), then,
 * for an upgrade, its path, room parameter and Origin (403 for another site's page). Every
 * response that is served carries the security headers.
 */

/** What an admitted upgrade brings to the connection. */
export interface UpgradeTicket {
  /** The room asked for; null when `room` was given more than once. */
  roomName: string | null;
  /**
   * The client is on the bridge's own machine: a loopback address and no proxy in between
   * (a reverse proxy on this machine makes every remote viewer look local, so a request that
   * carries forwarding headers never counts as local).
   */
  local: boolean;
  /** The page was served by this bridge (or the client is no web page at all); see HostPolicy.isOwnPage. */
  ownPage: boolean;
  /** Remote address, IPv4-mapped addresses as plain IPv4. */
  address: string;
  /** The Origin header, when a browser sent one (for the log of privacy changes). */
  origin: string | undefined;
}

export interface AdmissionCounters {
  refusedHosts: number;
  refusedOrigins: number;
}

export interface Admission {
  /** Wraps the static handler: refuses a wrong Host, adds the security headers to everything served. */
  guardRequests(handler: RequestHandler): RequestHandler;
  /** Admits an upgrade (returns its ticket) or writes the refusal to the socket (returns null). */
  admitUpgrade(request: IncomingMessage, socket: Duplex): UpgradeTicket | null;
  readonly counters: AdmissionCounters;
}

const FORWARDING_HEADERS = ['forwarded', 'x-forwarded-for', 'x-forwarded-host', 'x-real-ip'];

function plainAddress(address: string | undefined): string {
  if (address === undefined) return '';
  return address.startsWith('::ffff:') ? address.slice(7) : address;
}

const STATUS_TEXT: Readonly<Record<number, string>> = { 400: 'Bad Request', 403: 'Forbidden', 404: 'Not Found', 421: 'Misdirected Request' };

function refuseUpgrade(socket: Duplex, status: number, reason: string): void {
  const body = `${reason}\n`;
  const headers = Object.entries(REFUSAL_HEADERS).map(([name, value]) => `${name}: ${value}\r\n`).join('');
  socket.end(`HTTP/1.1 ${status} ${STATUS_TEXT[status]}\r\nConnection: close\r\nContent-Type: text/plain; charset=utf-8\r\n${headers}Content-Length: ${Buffer.byteLength(body)}\r\n\r\n${body}`);
}

/**
 * Creates the admission of one bridge. `connectSources` are the normalised `--allow-connect`
 * origins for the page's policy; `log` hears each refusal (pass a throttled one).
 */
export function createAdmission(hostPolicy: HostPolicy, connectSources: readonly string[], log: Log): Admission {
  const counters: AdmissionCounters = { refusedHosts: 0, refusedOrigins: 0 };

  const refusedHost = (reason: string): void => {
    counters.refusedHosts++;
    log(`refused a request: ${reason} (${counters.refusedHosts} refused Hosts so far)`);
  };

  return {
    counters,
    guardRequests(handler) {
      return (request, response) => {
        const verdict = hostPolicy.checkHost(request.headers.host);
        if (!verdict.ok) {
          refusedHost(verdict.reason);
          const body = `${verdict.reason}\n`;
          response.writeHead(421, { ...REFUSAL_HEADERS, 'Content-Type': 'text/plain; charset=utf-8', 'Content-Length': Buffer.byteLength(body), Connection: 'close' });
          response.end(request.method === 'HEAD' ? undefined : body);
          return;
        }
        const host = request.headers.host as string;
        for (const [name, value] of Object.entries(securityHeaders(host, connectSources))) response.setHeader(name, value);
        handler(request, response);
      };
    },
    admitUpgrade(request, socket) {
      const verdict = hostPolicy.checkHost(request.headers.host);
      if (!verdict.ok) {
        refusedHost(verdict.reason);
        refuseUpgrade(socket, 421, verdict.reason);
        return null;
      }
      const url = URL.canParse(request.url ?? '/', 'http://bridge.invalid') ? new URL(request.url ?? '/', 'http://bridge.invalid') : null;
      if (url === null) {
        refuseUpgrade(socket, 400, 'the request URL cannot be parsed');
        return null;
      }
      if (url.pathname !== SOCKET_PATH) {
        refuseUpgrade(socket, 404, `the WebSocket endpoint is ${SOCKET_PATH}`);
        return null;
      }
      const origin = request.headers.origin;
      if (!hostPolicy.isOriginAllowed(origin)) {
        counters.refusedOrigins++;
        log(`refused a WebSocket from a page of another site (${counters.refusedOrigins} refused origins so far)`);
        refuseUpgrade(socket, 403, 'pages of this origin may not connect; start the bridge with --allow-origin ORIGIN to allow it');
        return null;
      }
      const rooms = url.searchParams.getAll('room');
      const forwarded = FORWARDING_HEADERS.some((name) => request.headers[name] !== undefined);
      return {
        roomName: rooms.length === 0 ? DEFAULT_ROOM : rooms.length === 1 ? rooms[0] : null,
        local: isLoopbackAddress(request.socket.remoteAddress) && !forwarded,
        ownPage: hostPolicy.isOwnPage(origin),
        address: plainAddress(request.socket.remoteAddress),
        origin,
      };
    },
  };
}
