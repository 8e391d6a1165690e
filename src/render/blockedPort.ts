/**
 * Ports browsers refuse to connect to, whatever listens there: the Fetch standard's "bad
 * ports" (https://fetch.spec.whatwg.org/#port-blocking), which Chrome reports as
 * net::ERR_UNSAFE_PORT and Firefox as "This address is restricted". Downloads and WebSockets
 * to them fail before any packet is sent, so to the page they look like a server that is not
 * running. Pure.
 */
const BAD_PORTS: ReadonlySet<number> = new Set([
  0, 1, 7, 9, 11, 13, 15, 17, 19, 20, 21, 22, 23, 25, 37, 42, 43, 53, 69, 77, 79, 87, 95, 101, 102, 103, 104, 109, 110, 111, 113, 115, 117, 119, 123, 135, 137, 139, 143,
  161, 179, 389, 427, 465, 512, 513, 514, 515, 526, 530, 531, 532, 540, 548, 554, 556, 563, 587, 601, 636, 989, 990, 993, 995, 1719, 1720, 1723, 2049, 3659, 4045, 4190,
  5060, 5061, 6000, 6566, 6665, 6666, 6667, 6668, 6669, 6679, 6697, 10080,
]);

/**
 * The port of `url` when the browser refuses it, else null (also for a URL that does not
 * parse, or one on its scheme's default port, which is never on the list).
 */
export function blockedPort(url: string | URL): number | null {
  let parsed: URL;
  try {
    parsed = typeof url === 'string' ? new URL(url) : url;
  } catch {
    // Not a URL: whoever uses it reports that; it has no port to blame.
    return null;
  }
  if (parsed.port === '') return null;
  const port = Number(parsed.port);
  return BAD_PORTS.has(port) ? port : null;
}

/** What happened, in one sentence, for messages; the caller adds what to do. */
export function describeBlockedPort(port: number): string {
  return `The browser refuses to connect to port ${port}, whatever runs there: it is on the browsers' list of unsafe ports (Chrome says ERR_UNSAFE_PORT).`;
}
