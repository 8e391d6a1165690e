import { SOURCE_REPLACED, SOURCE_SENSOR } from '../synthesis/boneSource';

/**
 * Colours of the skeleton overlay, after the paper's figure 3: where each joint's or bone's
 * value came from. Pure; colours are sRGB components in [0, 1].
 *
 * - sensor:   green, the sensor's value was reliable and is used.
 * - replaced: orange, the sensor's value was unreliable (or missing) and a stored motion
 *             segment fills it.
 * - never:    blue-grey, bones no sensor joint measures (spine chain, hands, feet, toes):
 *             always from the segment.
 */
export type OverlaySource = 'sensor' | 'replaced' | 'never';

export const OVERLAY_COLORS: Readonly<Record<OverlaySource, readonly [number, number, number]>> = Object.freeze({
  sensor: [0.27, 0.85, 0.42],
  replaced: [1.0, 0.58, 0.16],
  never: [0.45, 0.6, 0.86],
});

/** CSS colours of the same, for the legend. */
export const OVERLAY_CSS_COLORS: Readonly<Record<OverlaySource, string>> = Object.freeze({
  sensor: '#45d96b',
  replaced: '#ff9429',
  never: '#7399db',
});

/** Legend text per source. */
export const OVERLAY_LABELS: Readonly<Record<OverlaySource, string>> = Object.freeze({
  sensor: 'sensor, reliable',
  replaced: 'unreliable, replaced',
  never: 'never sensed',
});

/** A bone's source (PoseMessage.boneSource) as an overlay class; unknown values count as never sensed. */
export function boneOverlaySource(boneSource: number): OverlaySource {
  if (boneSource === SOURCE_SENSOR) return 'sensor';
  if (boneSource === SOURCE_REPLACED) return 'replaced';
  // SOURCE_NEVER_SENSED, and any value a newer worker may add, is drawn as "from the segment".
  return 'never';
}

/**
 * A sensor joint's class: reliable (PoseMessage.jointReliable = 1) is 'sensor', anything else
 * that was received is 'replaced'; a joint that was not received at all (null on the wire,
 * e.g. hidden by privacy mode) is not drawn: null.
 */
export function jointOverlaySource(reliable: number, present: boolean): OverlaySource | null {
  if (!present) return null;
  return reliable === 1 ? 'sensor' : 'replaced';
}
