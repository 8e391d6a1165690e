import type { AppStore } from '../client/appState';
import type { RecordedUser } from '../recording/recordingTypes';
import { PRIVACY_KEEP } from '../skeleton/sensorJoints';
import type { SynthesisConfig } from '../worker/messages';
import type { UserMessage } from './messageArea';
import { describePrivacy, type PrivacyStatus } from './privacyStatus';

/** What privacy mode talks to. */
export interface PrivacyTargets {
  /** Sends `{type:'config', privacy}` to the bridge; false when the protocol does not allow it (viewers). */
  sendToBridge(privacy: boolean): boolean;
  /** Tells the synthesis worker. */
  configureWorker(config: Partial<SynthesisConfig>): void;
  /** Shows what is streamed. */
  showStatus(status: PrivacyStatus): void;
  report(message: UserMessage): void;
}

/**
 * The privacy switch (button, key P, ?privacy=1). Privacy is in effect in the worker when the
 * page asks for it or the bridge already applies it. The switch also asks the bridge, where
 * the protocol allows that (only a room's publisher may send config; this page is a viewer),
 * and otherwise says plainly that the bridge still streams the full body and how to change it.
 */
export class PrivacyMode {
  private bridgePrivacy: boolean | null = null;
  private readonly store: AppStore;
  private readonly targets: PrivacyTargets;
  private workerPrivacy: boolean | null = null;

  constructor(store: AppStore, targets: PrivacyTargets) {
    this.store = store;
    this.targets = targets;
    store.subscribe((state, previous) => {
      if (state.privacy !== previous.privacy) this.requested(state.privacy);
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
   * The user as the worker should see it: with privacy asked for on this page, the joints the
   * bridge would have removed are set to null here (in place: the decoded frame is ours), so
   * the synthesis never uses them even though they were received.
   */
  prepareUser(user: RecordedUser | null): RecordedUser | null {
    if (user === null || !this.store.state.privacy || this.bridgePrivacy === true) return user;
    const joints = user.joints;
    for (let j = 0; j < joints.length; j++) if (PRIVACY_KEEP[j] === 0) joints[j] = null;
    return user;
  }

  /** The bridge said what it applies (hello or config), or the connection is gone (null). */
  bridgeSaid(privacy: boolean | null): void {
    if (privacy === this.bridgePrivacy) return;
    this.bridgePrivacy = privacy;
    this.refresh();
  }

  /** Re-sends the current privacy to the worker (after it was (re)initialised). */
  workerReady(): void {
    this.workerPrivacy = null;
    this.refresh();
  }

  private requested(privacy: boolean): void {
    const sent = this.targets.sendToBridge(privacy);
    if (!sent && privacy && this.bridgePrivacy === false) {
      this.targets.report({
        kind: 'warning',
        key: 'privacy',
        title: 'The bridge still streams the full body',
        detail: 'This page now ignores the body joints and fills them in from stored motion, but only the bridge can stop sending them. Restart it with privacy on: npm start -- --privacy.',
        timeoutMs: 12_000,
      });
    }
    this.refresh();
  }

  private refresh(): void {
    const effective = this.effective;
    if (effective !== this.workerPrivacy) {
      this.workerPrivacy = effective;
      this.targets.configureWorker({ privacy: effective });
    }
    this.targets.showStatus(describePrivacy(this.bridgePrivacy, this.store.state.privacy));
  }
}
