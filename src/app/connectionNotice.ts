import type { ConnectionState } from '../client/connectionState';
import { blockedPort, describeBlockedPort } from '../render/blockedPort';
import type { UserMessage } from './messageArea';

/** Key of the connection's message in the message area. */
export const CONNECTION_MESSAGE_KEY = 'connection';

/**
 * What the message area should say about the connection after a state change. Pure.
 *
 * A single lost connection is only shown in the status pill (the bridge may just be
 * restarting); when the retry fails too, or the bridge refused the page for good, a message
 * says why and what to do. It stays, once per outage, until frames flow again. A bridge on a
 * port the browser refuses (blockedPort.ts) can never be reached, so that is said at once, in
 * place of "is it running?".
 *
 * @returns the message to show, 'clear' to remove it, or null to leave the area as it is.
 */
export function connectionNotice(state: ConnectionState): UserMessage | 'clear' | null {
  switch (state.kind) {
    case 'live':
    case 'no-frames':
      return 'clear';
    case 'failed':
      return { kind: 'error', key: CONNECTION_MESSAGE_KEY, title: 'Not connected to the bridge', detail: state.reason };
    case 'disconnected': {
      const port = blockedPort(state.url);
      if (port !== null) {
        return state.attempt <= 1 ? { kind: 'error', key: CONNECTION_MESSAGE_KEY, title: 'The browser will not connect to the bridge', detail: `${describeBlockedPort(port)} Start the bridge on another port (npm start -- --port 8080) and use that port in server=.` } : null;
      }
      return state.attempt === 1 ? { kind: 'warning', key: CONNECTION_MESSAGE_KEY, title: 'The bridge is not reachable', detail: `${state.reason} The page keeps trying.` } : null;
    }
    default:
      return null;
  }
}
