import { Quaternion, Vector3 } from 'three';
import type { CanonicalObservation } from '../toCanonical';
import { twistToElbowPlane, twistToKneePlane } from './limbTwist';
import { jointPosition, storeBone } from './observationBuffers';
import { swingFromRest } from './swingFromRest';

/** Which twist rule a limb's upper bone follows: the elbow's bend plane or the knee's. */
export type LimbKind = 'arm' | 'leg';

// Canonical metres, then unit directions (world).
const rootPosition = new Vector3();
const middlePosition = new Vector3();
const upperDirection = new Vector3();
const lowerDirection = new Vector3();
const upperWorld = new Quaternion();
const lowerWorld = new Quaternion();

/**
 * Stores an arm's or a leg's bones from its sensor joints root → middle → end (shoulder, elbow,
 * hand; hip, knee, foot) under the world rotation `parent`: the upper bone's swing from
 * root → middle and its twist from the bend plane of middle → end; the lower bone's swing from
 * middle → end. Without a usable end joint only the upper bone is stored, marked
 * boneDirectionOnly; without a usable root or middle, or with a zero-length bone, nothing is.
 */
export function limb(
  out: CanonicalObservation,
  usable: Uint8Array,
  parent: Quaternion,
  upperBone: number,
  lowerBone: number,
  root: number,
  middle: number,
  end: number,
  kind: LimbKind,
): void {
  if (!usable[root] || !usable[middle]) return;
  jointPosition(out, middle, upperDirection).sub(jointPosition(out, root, rootPosition));
  if (upperDirection.lengthSq() < 1e-8) return;
  upperDirection.normalize();
  const endKnown = usable[end] === 1;
  if (endKnown) {
    jointPosition(out, end, lowerDirection).sub(jointPosition(out, middle, middlePosition));
    if (lowerDirection.lengthSq() < 1e-8) return;
    lowerDirection.normalize();
  }
  swingFromRest(parent, upperBone, upperDirection, upperWorld);
  if (endKnown) {
    if (kind === 'arm') twistToElbowPlane(upperWorld, lowerDirection);
    else twistToKneePlane(upperWorld, lowerDirection);
  }
  storeBone(out, upperBone, upperWorld);
  if (!endKnown) {
    out.boneDirectionOnly[upperBone] = 1;
    return;
  }
  swingFromRest(upperWorld, lowerBone, lowerDirection, lowerWorld);
  storeBone(out, lowerBone, lowerWorld);
  // The wrist is not measured (NiTE2's hand joint is a point): the hand continues the forearm,
  // so the sensed hand point stays on the forearm's line.
  if (kind === 'arm') storeBone(out, lowerBone + 1, lowerWorld);
}
