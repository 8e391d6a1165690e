import type { IncomingMessage } from 'node:http';

/**
 * Which browser pages may open the WebSocket. A browser sends `Origin`; other clients send
 * none and are allowed. Without an allow-list, pages served by the bridge itself and pages on
 * loopback hosts (the vite dev server) are allowed, so a random web site open in the same
 * browser cannot read the skeleton stream from a bridge on 127.0.0.1.
 */

const LOOPBACK_HOSTS = new Set(['localhost', '127.0.0.1', '[::1]']);

/** True when the upgrade request's Origin may connect. `allowed` holds origins like "https://example.org", or "*". */
export function isOriginAllowed(request: IncomingMessage, allowed: readonly string[]): boolean {
  const origin = request.headers.origin;
  if (origin === undefined) return true;
  if (allowed.includes('*') || allowed.includes(origin)) return true;
  let url: URL;
  try {
    url = new URL(origin);
  } catch {
    // An Origin that is not a URL (e.g. "null" from a sandboxed page) matches no rule.
    return false;
  }
  if (url.host === request.headers.host) return true;
  return LOOPBACK_HOSTS.has(url.hostname) || url.hostname.startsWith('127.');
}
