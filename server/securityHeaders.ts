/**
 * The headers every HTTP response of the bridge carries. The Content-Security-Policy lets the
 * page run only the app's own scripts and worker (no inline script, no eval; WebAssembly for the
 * camera source's pose estimator), talk only to its
 * own origin and its own WebSocket, and load avatars only from its own origin or from a file
 * the user picked or dropped (blob:, data:). Sources given with `--allow-connect` (another
 * bridge for ?server=, a server holding avatars for ?avatar=) are added to connect-src and
 * img-src. No other site may frame the page (its privacy switch could be clicked through a
 * frame) or read its responses.
 */

/** Checks one `--allow-connect` value: an origin (scheme://host[:port]) of http, https, ws or wss. Returns the normalised origin, or null. */
export function parseConnectSource(text: string): string | null {
  if (!URL.canParse(text.trim())) return null;
  const url = new URL(text.trim());
  if (!['http:', 'https:', 'ws:', 'wss:'].includes(url.protocol) || url.host === '') return null;
  if ((url.pathname !== '/' && url.pathname !== '') || url.search !== '' || url.hash !== '' || url.username !== '' || url.password !== '') return null;
  return `${url.protocol}//${url.host}`;
}

/**
 * The Content-Security-Policy for a page reached as `host` (an allowed Host header value,
 * e.g. "127.0.0.1:8080"), with `extraSources` (normalised `--allow-connect` origins).
 */
export function contentSecurityPolicy(host: string, extraSources: readonly string[] = []): string {
  const extra = extraSources.length === 0 ? '' : ` ${extraSources.join(' ')}`;
  return [
    "default-src 'none'",
    // The camera source's pose estimator compiles its own WebAssembly (no eval of scripts).
    "script-src 'self' 'wasm-unsafe-eval'",
    "worker-src 'self'",
    // 'self' covers ws: on the same host in current browsers; naming it keeps older ones working.
    `connect-src 'self' ws://${host} wss://${host} blob: data:${extra}`,
    `img-src 'self' blob: data:${extra}`,
    // ?source=video plays a file from here (or an --allow-connect origin); a camera is a stream, not a URL.
    `media-src 'self' blob:${extra}`,
    "style-src 'self'",
    "font-src 'self'",
    "manifest-src 'self'",
    "base-uri 'none'",
    "form-action 'none'",
    "frame-ancestors 'none'",
  ].join('; ');
}

/** Every security header for a response to a request whose Host was `host`. */
export function securityHeaders(host: string, extraSources: readonly string[] = []): Record<string, string> {
  return {
    'Content-Security-Policy': contentSecurityPolicy(host, extraSources),
    'X-Content-Type-Options': 'nosniff',
    'Referrer-Policy': 'no-referrer',
    'Cross-Origin-Opener-Policy': 'same-origin',
    'Cross-Origin-Resource-Policy': 'same-origin',
    'X-Frame-Options': 'DENY',
  };
}

/** Headers for a refusal sent before the Host is known to be ours: no policy to name a host in. */
export const REFUSAL_HEADERS: Readonly<Record<string, string>> = Object.freeze({
  'Content-Security-Policy': "default-src 'none'; frame-ancestors 'none'",
  'X-Content-Type-Options': 'nosniff',
  'Referrer-Policy': 'no-referrer',
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Resource-Policy': 'same-origin',
  'X-Frame-Options': 'DENY',
});
