import type { Server } from 'node:http';
import type { Socket } from 'node:net';
import { isLoopbackAddress } from './loopback';

/**
 * TCP-level limits of the bridge's server: at most `maxConnections` sockets at once and at
 * most `maxConnectionsPerAddress` from one remote address other than loopback (a socket over either cap is closed
 * at once, before any byte is read), and a socket that sends nothing at all within
 * `firstByteTimeoutMs` is closed. Node's own timeouts cover the rest (slow headers:
 * headersTimeout; slow bodies: requestTimeout; idle keep-alive: keepAliveTimeout), but none
 * of them closes a connection that never sends a byte.
 */

export interface ConnectionGuardOptions {
  maxConnections: number;
  maxConnectionsPerAddress: number;
  /**
   * Whether loopback addresses count against maxConnectionsPerAddress. Off by default: behind a
   * reverse proxy on this machine every viewer arrives from 127.0.0.1, and a program on this
   * machine is out of the threat model (docs/security.md); the total cap still holds.
   */
  capLoopback: boolean;
  firstByteTimeoutMs: number;
  /** How often silent sockets are looked for, ms. */
  sweepIntervalMs: number;
}

export interface ConnectionGuard {
  /** Sockets open now. */
  readonly open: number;
  /** Sockets closed at once for a cap, and silent ones closed by the first-byte timeout. */
  readonly refused: number;
  readonly silentClosed: number;
  stop(): void;
}

/** IPv4-mapped addresses count as the IPv4 address they carry. */
function addressKey(socket: Socket): string {
  const address = socket.remoteAddress ?? '';
  return address.startsWith('::ffff:') ? address.slice(7) : address;
}

/** Attaches the limits to `server`; `onRefused` hears each refusal (for a throttled log line). */
export function guardConnections(server: Server, options: ConnectionGuardOptions, onRefused: (reason: string) => void): ConnectionGuard {
  const perAddress = new Map<string, number>();
  const silent = new Map<Socket, number>();
  let open = 0;
  let refused = 0;
  let silentClosed = 0;

  server.on('connection', (socket: Socket) => {
    const key = addressKey(socket);
    const fromAddress = perAddress.get(key) ?? 0;
    const addressCapped = options.capLoopback || !isLoopbackAddress(key);
    if (open >= options.maxConnections || (addressCapped && fromAddress >= options.maxConnectionsPerAddress)) {
      refused++;
      onRefused(open >= options.maxConnections ? `more than ${options.maxConnections} connections` : `more than ${options.maxConnectionsPerAddress} connections from one address`);
      socket.destroy();
      return;
    }
    open++;
    perAddress.set(key, fromAddress + 1);
    silent.set(socket, Date.now());
    socket.once('close', () => {
      open--;
      silent.delete(socket);
      const left = (perAddress.get(key) ?? 1) - 1;
      if (left === 0) perAddress.delete(key);
      else perAddress.set(key, left);
    });
  });

  const sweep = setInterval(() => {
    const deadline = Date.now() - options.firstByteTimeoutMs;
    for (const [socket, openedAt] of silent) {
      // bytesRead counts what the HTTP parser consumed too, so it works on sockets Node reads natively.
      if (socket.bytesRead > 0) silent.delete(socket);
      else if (openedAt <= deadline) {
        silent.delete(socket);
        silentClosed++;
        socket.destroy();
      }
    }
  }, options.sweepIntervalMs);
  sweep.unref();

  return {
    get open() {
      return open;
    },
    get refused() {
      return refused;
    },
    get silentClosed() {
      return silentClosed;
    },
    stop: () => clearInterval(sweep),
  };
}
