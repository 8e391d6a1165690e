import { DEFAULT_ROOM, SOCKET_PATH } from '../protocol/protocolLimits';

/**
 * The WebSocket URL the page connects to. Pure.
 *
 * Without `server`, the bridge that served the page is used: same host and port, ws: for an
 * http: page and wss: for https:, path /ws. The room goes into the query (`?room=NAME`) unless
 * it is the default room or the given server URL names a room already.
 *
 * @param server explicit ws:// or wss:// URL (AppOptions.server), or null.
 * @param room room name, already validated.
 * @param pageUrl the page's location.href.
 */
export function resolveSocketUrl(server: string | null, room: string, pageUrl: string): string {
  let url: URL;
  if (server !== null) {
    url = new URL(server);
  } else {
    const page = new URL(pageUrl);
    url = new URL(SOCKET_PATH, page);
    url.protocol = page.protocol === 'https:' ? 'wss:' : 'ws:';
  }
  url.hash = '';
  if (room !== DEFAULT_ROOM && !url.searchParams.has('room')) url.searchParams.set('room', room);
  return url.href;
}
