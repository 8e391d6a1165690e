import { isIP } from 'node:net';
import { networkInterfaces } from 'node:os';

/**
 * Which names the bridge answers to (the `Host` of every HTTP request and WebSocket upgrade)
 * and which browser pages may open its socket (`Origin`).
 *
 * DNS rebinding lets a hostile site's name resolve to 127.0.0.1, so its pages reach the
 * bridge with `Host` and `Origin` both naming that site. Checking the name against a fixed
 * set defeats it: the bridge answers only to loopback names on its own port, to the address
 * it listens on, and to names the user allowed (`--allowed-host`). An IP literal cannot be
 * rebound, so this machine's own addresses are safe to answer to when it listens on all
 * interfaces.
 */

/** A parsed `Host` or origin authority: lower-case name (IPv6 in brackets) and effective port. */
export interface Authority {
  name: string;
  port: number;
}

/** A name given with `--allowed-host`: `name` (any port) or `name:port`. */
interface AllowedName {
  name: string;
  port: number | null;
}

export interface HostPolicyOptions {
  /** The port the bridge listens on (after 0 was resolved). */
  port: number;
  /** The interface it listens on (--host). */
  listenHost: string;
  /** `--allowed-host` values: NAME or NAME:PORT (a LAN name, a reverse proxy's public name). */
  allowedHosts?: readonly string[];
  /** `--allow-origin` values: pages of these origins may open the socket ("*": any page). */
  allowedOrigins?: readonly string[];
  /** This machine's interface addresses, for a bridge listening on 0.0.0.0 or ::. Default: os.networkInterfaces(). */
  interfaceAddresses?: () => readonly string[];
}

export type HostVerdict = { ok: true; authority: Authority } | { ok: false; reason: string };

export interface HostPolicy {
  /** Whether a request with this `Host` header is served. */
  checkHost(hostHeader: string | undefined): HostVerdict;
  /** Whether a WebSocket upgrade with this `Origin` is accepted (undefined: not a browser, accepted). */
  isOriginAllowed(origin: string | undefined): boolean;
  /**
   * Whether the page that opened a socket was served by this bridge: no Origin (not a web
   * page at all), or an origin whose name and port the bridge answers to. A page allowed only
   * through `--allow-origin` is another site's page and is not the bridge's own.
   */
  isOwnPage(origin: string | undefined): boolean;
}

const DEFAULT_PORTS: Readonly<Record<string, number>> = { 'http:': 80, 'ws:': 80, 'https:': 443, 'wss:': 443 };

/** Parses a Host header value ("name", "name:port", "[v6]", "[v6]:port"); null when it is not one. */
export function parseAuthority(text: string, defaultPort = 80): Authority | null {
  const value = text.trim().toLowerCase();
  if (value === '' || value.length > 255) return null;
  let name: string;
  let portText: string | undefined;
  if (value.startsWith('[')) {
    const end = value.indexOf(']');
    if (end < 0) return null;
    name = value.slice(0, end + 1);
    const rest = value.slice(end + 1);
    if (rest !== '' && !rest.startsWith(':')) return null;
    portText = rest === '' ? undefined : rest.slice(1);
    if (isIP(name.slice(1, -1)) !== 6) return null;
  } else {
    const colon = value.lastIndexOf(':');
    if (value.indexOf(':') !== colon) return null;
    name = colon < 0 ? value : value.slice(0, colon);
    portText = colon < 0 ? undefined : value.slice(colon + 1);
    if (!/^[a-z0-9._-]+$/.test(name)) return null;
  }
  if (name.endsWith('.') && !name.startsWith('[')) name = name.slice(0, -1);
  if (name === '') return null;
  if (portText === undefined) return { name, port: defaultPort };
  if (!/^\d{1,5}$/.test(portText)) return null;
  const port = Number(portText);
  return port >= 1 && port <= 65535 ? { name, port } : null;
}

/** True for localhost, 127.0.0.0/8 and [::1]. */
export function isLoopbackName(name: string): boolean {
  if (name === 'localhost' || name === '[::1]') return true;
  return isIP(name) === 4 && name.startsWith('127.');
}

/** Parses one `--allowed-host` value; null when it is neither NAME nor NAME:PORT. */
export function parseAllowedHost(text: string): AllowedName | null {
  // Default port 0 marks "no port given": an explicit port is always 1..65535.
  const authority = parseAuthority(text, 0);
  if (authority === null) return null;
  return { name: authority.name, port: authority.port === 0 ? null : authority.port };
}

function bracketed(host: string): string {
  return isIP(host) === 6 ? `[${host}]` : host.toLowerCase();
}

function defaultInterfaceAddresses(): string[] {
  return Object.values(networkInterfaces())
    .flatMap((entries) => entries ?? [])
    .map((entry) => entry.address);
}

/** Creates the policy for one bridge. Throws a plain Error naming a malformed `--allowed-host` value. */
export function createHostPolicy(options: HostPolicyOptions): HostPolicy {
  const allowedNames: AllowedName[] = [];
  for (const text of options.allowedHosts ?? []) {
    const parsed = parseAllowedHost(text);
    if (parsed === null) throw new Error(`--allowed-host: "${text}" is not a host name or name:port`);
    allowedNames.push(parsed);
  }
  const allowedOrigins = options.allowedOrigins ?? [];
  const listenName = bracketed(options.listenHost);
  const listensEverywhere = options.listenHost === '0.0.0.0' || options.listenHost === '::' || options.listenHost === '';
  const interfaceAddresses = options.interfaceAddresses ?? defaultInterfaceAddresses;
  let ownAddresses: Set<string> | undefined;

  const answersTo = (authority: Authority): boolean => {
    for (const allowed of allowedNames) {
      if (allowed.name === authority.name && (allowed.port === null || allowed.port === authority.port)) return true;
    }
    if (authority.port !== options.port) return false;
    if (isLoopbackName(authority.name) || authority.name === listenName) return true;
    if (!listensEverywhere || isIP(authority.name.replace(/^\[|\]$/g, '')) === 0) return false;
    ownAddresses ??= new Set(interfaceAddresses().map(bracketed));
    return ownAddresses.has(authority.name);
  };

  const originAuthority = (origin: string): Authority | null => {
    if (!URL.canParse(origin)) return null;
    const url = new URL(origin);
    const defaultPort = DEFAULT_PORTS[url.protocol];
    if (defaultPort === undefined) return null;
    return parseAuthority(url.host, defaultPort);
  };

  const isOwnPage = (origin: string | undefined): boolean => {
    if (origin === undefined) return true;
    const authority = originAuthority(origin);
    return authority !== null && answersTo(authority);
  };

  return {
    checkHost(hostHeader) {
      if (hostHeader === undefined || hostHeader === '') return { ok: false, reason: 'the request has no Host header' };
      const authority = parseAuthority(hostHeader);
      if (authority === null) return { ok: false, reason: 'the Host header is not a host name' };
      if (!answersTo(authority)) {
        return { ok: false, reason: `this bridge does not answer to "${hostHeader.slice(0, 100)}"; open it as http://127.0.0.1:${options.port}/, or start it with --allowed-host NAME` };
      }
      return { ok: true, authority };
    },
    isOriginAllowed(origin) {
      if (origin !== undefined && (allowedOrigins.includes('*') || allowedOrigins.includes(origin))) return true;
      return isOwnPage(origin);
    },
    isOwnPage,
  };
}
