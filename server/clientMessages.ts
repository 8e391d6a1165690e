import { createHash, timingSafeEqual } from 'node:crypto';
import type { RawData } from 'ws';
import { CLOSE_CODES } from '../src/protocol/closeCodes';
import { decodeClientMessage } from '../src/protocol/decodeClientMessage';
import type { ClientHello } from '../src/protocol/messages';
import type { ProtocolErrorCode } from '../src/protocol/protocolErrors';
import { PROTOCOL_VERSION } from '../src/protocol/protocolLimits';
import type { RecordedFrame } from '../src/recording/recordingTypes';
import type { FailedAttempts } from './FailedAttempts';
import type { Log } from './log';
import type { Peer, PeerLimits } from './Peer';
import type { Room } from './Room';
import type { Rooms } from './Rooms';

/** What the message handler needs from the bridge. */
export interface ClientMessageContext {
  limits: PeerLimits;
  /** Token a publisher must present; undefined means publishing is disabled. */
  publishToken: string | undefined;
  counters: { badMessages: number; closedForBadMessages: number; framesFromPublishers: number };
  /** Membership changes (a viewer becoming its room's publisher) go through here. */
  rooms: Rooms;
  /** Wrong tokens per address: an address with too many is refused without a check for a while. */
  failedTokens: FailedAttempts;
  /** Sends a publisher's frame through the bridge's pipeline (privacy filter, wire). */
  publish(room: Room, frame: RecordedFrame): void;
  log: Log;
}

const sha256 = (text: string): Buffer => createHash('sha256').update(text, 'utf8').digest();

/**
 * Compares the publish token in constant time whatever the lengths: both sides are hashed
 * first, so neither the bytes nor the length of the token can be learnt from timing.
 */
export function tokenMatches(expected: string, given: string | undefined): boolean {
  if (given === undefined) return false;
  return timingSafeEqual(sha256(given), sha256(expected));
}

/**
 * Creates the handler for every message a client sends: rate limit, decode, role checks,
 * hello (publisher token, or a page the bridge served on its own machine), frame (publisher
 * only), config (publisher, or a loopback viewer of the bridge's own source). A bad message is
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
    // A page this bridge served (its Origin says so), on this machine and not through a proxy —
    // the camera source of a page at the sensor's computer — publishes without the token;
    // everyone else, other local programs included, needs it as before.
    if (peer.from.local && peer.from.origin !== undefined && peer.from.ownPage) return promote(peer, hello);
    if (context.publishToken === undefined) {
      peer.sendError('TOKEN_REFUSED', 'publishing is disabled: the bridge was started without --publish-token');
      return peer.close(CLOSE_CODES.TOKEN_REFUSED, 'publishing disabled: no publish token configured');
    }
    const now = Date.now();
    const waitMs = context.failedTokens.blockedFor(peer.from.address, now);
    if (waitMs > 0) {
      peer.sendError('TOKEN_REFUSED', `too many wrong publish tokens from this address; try again in ${Math.ceil(waitMs / 1000)} s`);
      return peer.close(CLOSE_CODES.TOKEN_REFUSED, 'too many wrong tokens');
    }
    if (!tokenMatches(context.publishToken, hello.token)) {
      // The token itself is never logged, right or wrong.
      if (hello.token !== undefined) context.failedTokens.note(peer.from.address, now);
      peer.sendError('TOKEN_REFUSED', hello.token === undefined ? 'publishing needs the token in hello.token' : 'the publish token is wrong');
      return peer.close(CLOSE_CODES.TOKEN_REFUSED, hello.token === undefined ? 'publish token required' : 'publish token refused');
    }
    promote(peer, hello);
  };

  /** Makes a peer whose hello passed the checks its room's publisher, unless the room has one. */
  const promote = (peer: Peer, hello: ClientHello): void => {
    const room = peer.room;
    if (room.localSource !== null || room.publisher !== null) {
      const hint = room.localSource !== null ? ' (the bridge\'s own source feeds it: start the bridge with --source none, or publish to another room)' : '';
      peer.sendError('ROOM_BUSY', `room "${room.name}" already has a publisher${hint}`);
      return peer.close(CLOSE_CODES.ROOM_BUSY, 'room already has a publisher');
    }
    context.rooms.promoteToPublisher(peer, { fps: hello.fps ?? 30, source: hello.source ?? 'remote publisher' });
    peer.sendHello();
  };

  /** Applies a permitted config: privacy that is on is lifted only from where it was switched on; every change is logged. */
  const changePrivacy = (peer: Peer, privacy: boolean): void => {
    const room = peer.room;
    if (privacy === room.privacyFlag) return room.announceConfig();
    const place = peer.configPlace;
    if (!privacy && room.privacyOnBy !== null && room.privacyOnBy !== place) {
      return reject(peer, 'NOT_ALLOWED', `privacy was switched on by ${room.privacyOnBy}; only there can it be switched off`);
    }
    room.privacyFlag = privacy;
    room.privacyOnBy = privacy ? place : null;
    const origin = peer.from.origin === undefined ? '' : `, page ${peer.from.origin.slice(0, 100)}`;
    context.log(`${new Date().toISOString()} privacy ${privacy ? 'on' : 'off'} in room "${room.name}" by ${place}${origin}`);
    room.announceConfig();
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
          return reject(peer, 'NOT_ALLOWED', "only the room's publisher, or a page the bridge served on the sensor's own computer, may change its config");
        }
        return changePrivacy(peer, message.privacy);
      default: {
        const unreachable: never = message;
        return unreachable;
      }
    }
  };
}
