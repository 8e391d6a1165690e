import { CANONICAL_BONES } from '../skeleton/canonicalSkeleton';
import { PRIVACY_KEEP, SENSOR_INDEX } from '../skeleton/sensorJoints';
import { SENSED_BONES } from '../skeleton/sensorMapping';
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
 * - withheld: pink, bones measured by joints that privacy mode keeps on the sensor's computer
 *             (torso, hips, legs): filled in from the segment like 'replaced', but because
 *             the joints were never sent, not because the sensor's value was unreliable.
 */
export type OverlaySource = 'sensor' | 'replaced' | 'never' | 'withheld';

export const OVERLAY_COLORS: Readonly<Record<OverlaySource, readonly [number, number, number]>> = Object.freeze({
  sensor: [0.27, 0.85, 0.42],
  replaced: [1.0, 0.58, 0.16],
  never: [0.45, 0.6, 0.86],
  withheld: [0.87, 0.38, 0.74],
});

/** CSS colours of the same, for the legend. */
export const OVERLAY_CSS_COLORS: Readonly<Record<OverlaySource, string>> = Object.freeze({
  sensor: '#45d96b',
  replaced: '#ff9429',
  never: '#7399db',
  withheld: '#de61bd',
});

/** Legend text per source (index.html writes the same). */
export const OVERLAY_LABELS: Readonly<Record<OverlaySource, string>> = Object.freeze({
  sensor: 'sensor, reliable',
  replaced: 'unreliable, replaced',
  never: 'never sensed',
  withheld: 'not sent: privacy',
});

/**
 * Per canonical bone: 1 where privacy mode removes a sensor joint the bone is measured from
 * (SENSED_BONES: hips, spine chain, legs), so with privacy on the bone cannot come from the sensor.
 */
export const PRIVACY_WITHHELD_BONE: Uint8Array = Uint8Array.from(CANONICAL_BONES, (bone) =>
  SENSED_BONES.some((sensed) => sensed.bone === bone && (PRIVACY_KEEP[SENSOR_INDEX[sensed.from]] === 0 || PRIVACY_KEEP[SENSOR_INDEX[sensed.to]] === 0)) ? 1 : 0,
);

/**
 * A bone's source (PoseMessage.boneSource) as an overlay class; unknown values count as never sensed.
 *
 * @param bone canonical bone index.
 * @param privacy privacy is in effect for the pose (asked for on this page or applied by the bridge).
 */
export function boneOverlaySource(boneSource: number, bone: number, privacy: boolean): OverlaySource {
  if (boneSource === SOURCE_SENSOR) return 'sensor';
  if (boneSource === SOURCE_REPLACED) return privacy && PRIVACY_WITHHELD_BONE[bone] === 1 ? 'withheld' : 'replaced';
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
