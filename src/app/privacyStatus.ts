/**
 * What leaves the sensor's computer, in words, for the privacy indicator. Pure.
 *
 * The bridge decides: with privacy on (its --privacy flag, or a config from the room's
 * publisher or a page on the sensor's computer) it removes the torso, hips, knees and feet
 * from every frame before sending, so only the head and arms leave the sensor's computer.
 * When the page asked for privacy ("requested") but the bridge does not apply it (it refused
 * this page), the page only ignores the body joints it still receives, and the indicator
 * says so plainly.
 */
export type PrivacyLevel = 'private' | 'full' | 'local-only' | 'unknown';

export interface PrivacyStatus {
  readonly level: PrivacyLevel;
  /** Short text for the indicator. */
  readonly title: string;
  /** One or two sentences: what is streamed and what to do. */
  readonly detail: string;
}

/** What the page knows of how the room's privacy came to be on. */
export interface PrivacyOrigin {
  /**
   * The page's switch is on only because the room's privacy was on: this page did not ask
   * (the bridge does not say who did: a page on the sensor's computer, the publisher, --privacy).
   */
  readonly followed: boolean;
  /** This connection may switch the room's privacy (hello.mayConfigure). */
  readonly mayConfigure: boolean;
}

/** Room privacy lasts beyond the page that switched it on (docs/video-calls.md, Privacy mode). */
const HOW_IT_ENDS = 'until Privacy is pressed again on the sensor’s computer or the bridge restarts (privacy from the bridge’s --privacy cannot be switched off)';

/**
 * @param bridgePrivacy the room's privacy from the bridge's hello/config, or null when not connected.
 * @param requested privacy mode asked for on this page.
 * @param origin how it came to be on; absent: asked for on this page.
 */
export function describePrivacy(bridgePrivacy: boolean | null, requested: boolean, origin: PrivacyOrigin = { followed: false, mayConfigure: true }): PrivacyStatus {
  if (bridgePrivacy === true && origin.followed) {
    return {
      level: 'private',
      title: origin.mayConfigure ? 'Privacy: on for this room (switched on by a page or the bridge; press P to switch it off)' : 'Privacy: on for this room (switched on at the sensor’s computer)',
      detail:
        'Only head and arms leave the sensor’s computer; the body you see is filled in from stored motion. This page did not switch it on: a page on the sensor’s computer did (one opened with ?privacy=1 does), ' +
        `or the room’s publisher, or the bridge runs with --privacy. It stays on for every page watching the room ${HOW_IT_ENDS}.`,
    };
  }
  if (bridgePrivacy === true) {
    return {
      level: 'private',
      title: 'Privacy: only head and arms leave the sensor’s computer',
      detail: `The bridge removes torso, hips and legs before sending; the body you see is filled in from stored motion. Privacy is on for the whole room: it stays on for every page, also pages opened later and after this one closes, ${HOW_IT_ENDS}.`,
    };
  }
  if (bridgePrivacy === null) {
    return {
      level: 'unknown',
      title: requested ? 'Privacy requested · not connected' : 'Privacy: not connected',
      detail: 'What is streamed is known once the bridge answers.',
    };
  }
  if (requested) {
    return {
      level: 'local-only',
      title: 'Privacy on this page only · full body is streamed',
      detail: 'This page ignores the body joints and fills them in, but the bridge still sends them: only a page on the sensor’s own computer may switch its privacy, or start the bridge with --privacy (npm start -- --privacy).',
    };
  }
  return {
    level: 'full',
    title: 'Full body is streamed',
    detail: 'The bridge sends every joint the sensor tracks. Press Privacy on the sensor’s computer (or start the bridge with --privacy) to send only head and arms.',
  };
}
