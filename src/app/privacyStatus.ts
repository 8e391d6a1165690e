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

/**
 * @param bridgePrivacy the room's privacy from the bridge's hello/config, or null when not connected.
 * @param requested privacy mode asked for on this page.
 */
export function describePrivacy(bridgePrivacy: boolean | null, requested: boolean): PrivacyStatus {
  if (bridgePrivacy === true) {
    return {
      level: 'private',
      title: 'Privacy: only head and arms leave the sensor’s computer',
      detail: 'The bridge removes torso, hips and legs before sending; the body you see is filled in from stored motion.',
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
