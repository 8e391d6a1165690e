import { encodeFrameMessage, encodeMessage } from '../src/protocol/encodeMessage';
import type { RecordedFrame } from '../src/recording/recordingTypes';
import type { Peer } from './Peer';

/** What a room says about its source in the hello: nominal fps and free text. */
export interface RoomSourceInfo {
  fps: number;
  source: string;
}

/**
 * A room: the viewers of one stream and its single publisher (the bridge's own source for
 * the default room, or one remote client). Frames are serialised once per room and the same
 * bytes go to every viewer.
 */
export class Room {
  readonly name: string;
  readonly viewers = new Set<Peer>();
  publisher: Peer | null = null;
  /** Info of the bridge's own source when it publishes here; a remote publisher may not join then. */
  localSource: (() => RoomSourceInfo) | null = null;
  remoteSource: RoomSourceInfo = { fps: 30, source: '' };
  /** The per-room flag a publisher (or the page at the sensor) sets with `config`. */
  privacyFlag = false;
  /** Where privacyFlag was switched on (Peer.configPlace): only there can it be switched off. Null while off. */
  privacyOnBy: string | null = null;
  /** Privacy forced for every room by the bridge (--privacy); a publisher cannot lift it. */
  readonly forcedPrivacy: boolean;
  private seq = 0;

  constructor(name: string, forcedPrivacy: boolean) {
    this.name = name;
    this.forcedPrivacy = forcedPrivacy;
  }

  /** Privacy in effect: forced by the bridge or asked for by the publisher. */
  get privacy(): boolean {
    return this.forcedPrivacy || this.privacyFlag;
  }

  get sourceInfo(): RoomSourceInfo {
    return this.localSource !== null ? this.localSource() : this.remoteSource;
  }

  /** True when nobody is left and the room can be forgotten. */
  get isEmpty(): boolean {
    return this.viewers.size === 0 && this.publisher === null && this.localSource === null;
  }

  /**
   * Sends `frame` to every viewer. The caller has already applied the privacy filter;
   * `truth` is dropped by the encoder. Returns how many viewers got it and how many had it dropped for a full backlog.
   */
  broadcast(frame: RecordedFrame, sentAt: number): { sent: number; dropped: number } {
    if (this.viewers.size === 0) {
      // Nobody to serialise for; the sequence still counts the frame.
      this.seq++;
      return { sent: 0, dropped: 0 };
    }
    const data = Buffer.from(encodeFrameMessage(this.name, this.seq++, sentAt, frame), 'utf8');
    let sent = 0;
    let dropped = 0;
    for (const viewer of this.viewers) {
      const outcome = viewer.sendFrame(data);
      if (outcome === 'sent') sent++;
      else if (outcome === 'dropped') dropped++;
    }
    return { sent, dropped };
  }

  /** Tells everyone in the room (viewers and publisher) the privacy now in effect. */
  announceConfig(): void {
    const text = encodeMessage({ type: 'config', room: this.name, privacy: this.privacy });
    for (const viewer of this.viewers) viewer.sendControl(text);
    this.publisher?.sendControl(text);
  }
}
