import { CLOSE_CODES } from '../protocol/closeCodes';

/** Words for a close code (RFC 6455 and docs/protocol.md), with the bridge's reason when it gave one. */
export function describeClose(code: number, reason: string, url: string): string {
  const said = reason === '' ? '' : ` (${reason})`;
  switch (code) {
    case 1000:
      return `The bridge closed the connection${said}.`;
    case CLOSE_CODES.GOING_AWAY:
      return `The bridge is shutting down${said}. Start it again (npm start).`;
    case 1006:
      return `Could not reach the bridge at ${url}. Is it running (npm start)?`;
    case CLOSE_CODES.TOO_LARGE:
      return 'The bridge closed the connection: a message was too large.';
    case CLOSE_CODES.TRY_AGAIN_LATER:
      return `The bridge is full${said}; trying again.`;
    case CLOSE_CODES.BAD_ROOM:
      return `The bridge refused the room name${said}. Use room=NAME with 1–64 letters, digits, "_" or "-".`;
    case CLOSE_CODES.BAD_VERSION:
      return `The bridge speaks another protocol version${said}. Update the page and the bridge to the same release.`;
    case CLOSE_CODES.TOO_MANY_BAD_MESSAGES:
      return `The bridge closed the connection after bad messages${said}.`;
    default:
      return `The connection closed with code ${code}${said}.`;
  }
}
