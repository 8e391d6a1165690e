import { timingSafeEqual } from 'node:crypto';
import type { RawData } from 'ws';
import { CLOSE_CODES } from '../src/protocol/closeCodes';
import { decodeClientMessage } from '../src/protocol/decodeClientMessage';
import type { ClientHello } from '../src/protocol/messages';
import type { ProtocolErrorCode } from '../src/protocol/protocolErrors';
import { PROTOCOL_VERSION } from '../src/protocol/protocolLimits';
import type { RecordedFrame } from '../src/recording/recordingTypes';
import type { Log } from './log';
import type { Peer, PeerLimits } from './Peer';
import type { Room } from './Room';

/** What the message handler needs from the bridge. */
export interface ClientMessageContext {
  limits: PeerLimits;
  /** Token a publisher must present; undefined means publishing is disabled. */
  publishToken: string | undefined;
  counters: { badMessages: number; closedForBadMessages: number; framesFromPublishers: number };
  /** Sends a publisher's frame through the bridge's pipeline (privacy filter, wire). */
  publish(room: Room, frame: RecordedFrame): void;
  log: Log;
}

function tokenMatches(expected: string, given: string | undefined): boolean {
  if (given === undefined) return false;
  const a = Buffer.from(given, 'utf8');
  const b = Buffer.from(expected, 'utf8');
  // Constant time for equal lengths, so the token cannot be guessed byte by byte from timing.
  return a.length === b.length && timingSafeEqual(a, b);
}

/**
 * Creates the handler for every message a client sends: rate limit, decode, role checks,
 * hello (publisher token), frame (publisher only), config (publisher, or a loopback viewer of
 * the bridge's own source). A bad message is
 * answered with an error; too many within the window close the connection with 4002.
 */
export function createClientMessageHandler(context: ClientMessageContext): (peer: Peer, data: RawData, isBinary: boolean) => void {
  const { limits, counters } = context;

  const reject = (peer: Peer, code: ProtocolErrorCode, message: string): void => {
    counters.badMessages++;
    peer.sendError(code, message);
    if (peer.noteBadMessage(Date.now())) {
      counters.closedForBadMessages++;
      peer.sendError('TOO_MANY_BAD_MESSAGES', `${limits.badMessageLimit} bad messages within ${limits.badMessageWindowMs} ms`);
      peer.close(CLOSE_CODES.TOO_MANY_BAD_MESSAGES, 'too many bad messages');
    }
  };

  const acceptHello = (peer: Peer, hello: ClientHello): void => {
    if (peer.helloReceived) return reject(peer, 'BAD_MESSAGE', 'hello was already received on this connection');
    peer.helloReceived = true;
    if (hello.role === 'viewer') return;
    const room = peer.room;
    if (context.publishToken === undefined) {
      peer.sendError('TOKEN_REFUSED', 'publishing is disabled: the bridge was started without --publish-token');
      return peer.close(CLOSE_CODES.TOKEN_REFUSED, 'publishing disabled: no publish token configured');
    }
    if (!tokenMatches(context.publishToken, hello.token)) {
      peer.sendError('TOKEN_REFUSED', hello.token === undefined ? 'publishing needs the token in hello.token' : 'the publish token is wrong');
      return peer.close(CLOSE_CODES.TOKEN_REFUSED, hello.token === undefined ? 'publish token required' : 'publish token refused');
    }
    if (room.localSource !== null || room.publisher !== null) {
      peer.sendError('ROOM_BUSY', `room "${room.name}" already has a publisher`);
      return peer.close(CLOSE_CODES.ROOM_BUSY, 'room already has a publisher');
    }
    room.viewers.delete(peer);
    room.publisher = peer;
    room.remoteSource = { fps: hello.fps ?? 30, source: hello.source ?? 'remote publisher' };
    peer.role = 'publisher';
    context.log(`publisher joined room "${room.name}"`);
    peer.sendHello();
  };

  return (peer, data, isBinary) => {
    if (peer.closing) return;
    if (!peer.takeMessageToken(Date.now())) return reject(peer, 'RATE_LIMITED', `more than ${limits.messageRatePerSecond} messages per second`);
    if (isBinary) return reject(peer, 'BAD_MESSAGE', 'binary messages are not accepted; send JSON text');
    // With the default binaryType ('nodebuffer') ws hands over one Buffer per message.
    const text = Array.isArray(data) ? Buffer.concat(data).toString('utf8') : Buffer.from(data as ArrayBuffer).toString('utf8');
    const decoded = decodeClientMessage(text);
    if (!decoded.ok) {
      if (decoded.error.code !== 'BAD_VERSION') return reject(peer, decoded.error.code, decoded.error.message);
      counters.badMessages++;
      peer.sendError('BAD_VERSION', decoded.error.message);
      return peer.close(CLOSE_CODES.BAD_VERSION, `protocol version not supported (use ${PROTOCOL_VERSION})`);
    }
    const message = decoded.message;
    switch (message.type) {
      case 'hello':
        return acceptHello(peer, message);
      case 'frame':
        if (peer.role !== 'publisher') return reject(peer, 'NOT_ALLOWED', 'viewers may not send frames; publish with hello {role:"publisher", token}');
        counters.framesFromPublishers++;
        return context.publish(peer.room, message.frame);
      case 'config':
        // The sender decides what leaves its machine: the room's publisher, or a page on the
        // bridge's own machine watching the bridge's own source (the privacy switch).
        if (!peer.mayConfigure) {
          return reject(peer, 'NOT_ALLOWED', "only the room's publisher, or a page on the sensor's own computer, may change its config");
        }
        peer.room.privacyFlag = message.privacy;
        return peer.room.announceConfig();
      default: {
        const unreachable: never = message;
        return unreachable;
      }
    }
  };
}
