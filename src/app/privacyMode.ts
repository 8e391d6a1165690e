import type { AppStore } from '../client/appState';
import type { RecordedUser } from '../recording/recordingTypes';
import { PRIVACY_KEEP } from '../skeleton/sensorJoints';
import type { SynthesisConfig } from '../synthesis/synthesisConfig';
import type { UserMessage } from './messageArea';
import { describePrivacy, type PrivacyStatus } from './privacyStatus';

/** What privacy mode talks to. */
export interface PrivacyTargets {
  /** Sends `{type:'config', privacy}` to the bridge; false when not connected or already refused. */
  sendToBridge(privacy: boolean): boolean;
  /** Tells the synthesis worker. */
  configureWorker(config: Partial<SynthesisConfig>): void;
  /** Shows what is streamed. */
  showStatus(status: PrivacyStatus): void;
  report(message: UserMessage): void;
}

/** Key of privacy messages in the message area. */
const MESSAGE_KEY = 'privacy';

/**
 * The privacy switch (button, key P, ?privacy=1) and what follows from it.
 *
 * The switch is the room's privacy where the bridge lets this page set it (docs/protocol.md:
 * the room's publisher, or a page on the sensor's own computer for the bridge's own source):
 * a change is sent as config, a request made before connecting is sent after the hello, and
 * the room's privacy announced by the bridge moves the switch (another page may have set it).
 * Privacy is never turned off on the page's own initiative. Room privacy outlives the page that
 * switched it on (also one opened with ?privacy=1), so the indicator tells a page that only
 * follows the room's privacy from one that asked for it, and a request sent on connecting says
 * that it switched the whole room.
 *
 * Where the bridge refuses (NOT_ALLOWED), the switch works on this page only: the hidden
 * joints, though received, are dropped before the worker (prepareUser), and a message says
 * that the bridge still streams the full body and where privacy can be switched.
 *
 * The worker gets privacy whenever it is asked for here or applied by the bridge.
 */
export class PrivacyMode {
  private bridgePrivacy: boolean | null = null;
  private refused = false;
  /** The privacy this page last sent, until the bridge's answer. */
  private sent: boolean | null = null;
  /** Set while the store follows the bridge, so that the change is not sent back. */
  private following = false;
  private workerPrivacy: boolean | null = null;
  /** The switch is on only because the room's privacy is (follow()), not because this page asked. */
  private followed = false;
  /** The request sent after a hello: made before connecting (?privacy=1, or P while connecting). */
  private sentOnHello = false;
  private readonly store: AppStore;
  private readonly targets: PrivacyTargets;

  constructor(store: AppStore, targets: PrivacyTargets) {
    this.store = store;
    this.targets = targets;
    store.subscribe((state, previous) => {
      if (state.privacy !== previous.privacy && !this.following) {
        this.followed = false;
        this.requested(state.privacy);
      }
    });
    this.refresh();
  }

  /** The privacy the bridge applies to this room (hello, config), or null when disconnected. */
  get bridge(): boolean | null {
    return this.bridgePrivacy;
  }

  /** Privacy the worker should apply: asked for here, or applied by the bridge anyway. */
  get effective(): boolean {
    return this.store.state.privacy || this.bridgePrivacy === true;
  }

  /**
   * The user as the worker should see it: with privacy asked for here but not applied by the
   * bridge, the joints the bridge would have removed are set to null (in place: the decoded
   * frame is ours), so the synthesis never uses them although they were received.
   */
  prepareUser(user: RecordedUser): RecordedUser;
  prepareUser(user: RecordedUser | null): RecordedUser | null;
  prepareUser(user: RecordedUser | null): RecordedUser | null {
    if (user === null || !this.store.state.privacy || this.bridgePrivacy === true) return user;
    const joints = user.joints;
    for (let j = 0; j < joints.length; j++) if (PRIVACY_KEEP[j] === 0) joints[j] = null;
    return user;
  }

  /**
   * A new connection's hello: the room's privacy now, and whether this connection may change it
   * (hello.mayConfigure; absent from older bridges, which then answer a config with a refusal).
   * A request made earlier is sent now, or, where the bridge says no, applied on this page only.
   */
  bridgeHello(privacy: boolean, mayConfigure?: boolean): void {
    this.bridgePrivacy = privacy;
    this.refused = mayConfigure === false;
    this.sent = null;
    this.sentOnHello = false;
    if (this.store.state.privacy && !privacy) {
      if (this.refused) this.warnStillStreamed();
      else this.sentOnHello = this.send(true);
    } else if (!this.store.state.privacy && privacy) this.follow(true);
    this.refresh();
  }

  /** The bridge announced the room's privacy (the answer to our config, or someone else's). */
  bridgeConfig(privacy: boolean): void {
    const asked = this.sent;
    const askedOnHello = this.sentOnHello;
    this.sent = null;
    this.sentOnHello = false;
    this.bridgePrivacy = privacy;
    if (asked === true && privacy && askedOnHello) {
      // Opened with ?privacy=1: the option reads like this page's own setting, but it switched the room.
      this.targets.report({
        kind: 'info',
        key: MESSAGE_KEY,
        title: 'Privacy is on for the whole room',
        detail: 'It stays on after this page closes: pages opened later, also without ?privacy=1, get only head and arms until Privacy is pressed again on the sensor’s computer or the bridge restarts.',
        timeoutMs: 12_000,
      });
    } else if (asked === false && privacy) {
      this.targets.report({ kind: 'info', key: MESSAGE_KEY, title: 'Privacy stays on', detail: 'The bridge was started with --privacy, so the body joints are never sent; restart it without --privacy to stream the full body.', timeoutMs: 10_000 });
    } else if (asked === null && privacy !== this.store.state.privacy) {
      this.targets.report({ kind: 'info', key: MESSAGE_KEY, title: `Privacy was switched ${privacy ? 'on' : 'off'} for this room`, detail: 'Another page, or the publisher, changed it.', timeoutMs: 6000 });
    }
    if (!this.refused) this.follow(privacy);
    // Refused to go off: the bridge's --privacy holds it, which the page now knows (and said).
    if (asked === false && privacy) this.followed = false;
    this.refresh();
  }

  /** The bridge refused this page's config: the switch works on this page only. */
  bridgeRefused(): void {
    this.refused = true;
    this.sent = null;
    if (this.store.state.privacy && this.bridgePrivacy === false) this.warnStillStreamed();
    this.refresh();
  }

  /** The connection is gone: what the bridge applies is unknown until the next hello. */
  disconnected(): void {
    this.bridgePrivacy = null;
    this.sent = null;
    this.refresh();
  }

  /** Re-sends the current privacy to the worker (after it was (re)initialised). */
  workerReady(): void {
    this.workerPrivacy = null;
    this.refresh();
  }

  private requested(privacy: boolean): void {
    if (privacy !== this.bridgePrivacy && !this.send(privacy) && privacy && this.refused && this.bridgePrivacy === false) this.warnStillStreamed();
    this.refresh();
  }

  private send(privacy: boolean): boolean {
    if (this.refused || !this.targets.sendToBridge(privacy)) return false;
    this.sent = privacy;
    return true;
  }

  private follow(privacy: boolean): void {
    if (privacy !== this.store.state.privacy) this.followed = privacy;
    this.following = true;
    try {
      this.store.update({ privacy });
    } finally {
      this.following = false;
    }
  }

  private warnStillStreamed(): void {
    this.targets.report({
      kind: 'warning',
      key: MESSAGE_KEY,
      title: 'The bridge still streams the full body',
      detail: 'Only a page on the sensor’s own computer may switch the bridge’s privacy. This page now ignores the body joints and fills them in from stored motion; to keep them on the sensor’s computer, press Privacy there or start the bridge with --privacy.',
      timeoutMs: 12_000,
    });
  }

  private refresh(): void {
    const effective = this.effective;
    if (effective !== this.workerPrivacy) {
      this.workerPrivacy = effective;
      this.targets.configureWorker({ privacy: effective });
    }
    this.targets.showStatus(describePrivacy(this.bridgePrivacy, this.store.state.privacy, { followed: this.followed, mayConfigure: !this.refused }));
  }
}
