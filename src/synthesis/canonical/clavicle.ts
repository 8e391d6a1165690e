import { Quaternion, Vector3 } from 'three';
import { BONE_INDEX, REST_OFFSETS } from '../../skeleton/canonicalSkeleton';
import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import type { CanonicalObservation } from '../toCanonical';
import { jointPosition, storedRotation, storeBone } from './observationBuffers';
import { swingFromRest } from './swingFromRest';

const NECK = BONE_INDEX.neck;
// Canonical metres, then a unit direction (world).
const neckPosition = new Vector3();
const clavicleRoot = new Vector3();
const clavicleDirection = new Vector3();
const clavicleRotation = new Quaternion();

/**
 * Stores clavicle `bone` (leftShoulder or rightShoulder) when the neck and sensor joint
 * `shoulder` are usable. A clavicle points from its root beside the base of the neck to the
 * sensed shoulder: its root is the neck joint plus the rest offset (upperChest → shoulder root)
 * − (upperChest → neck), turned with the upper body (`upperBodyRotation`). Shrugs and forward
 * rolls of the shoulders come out of this.
 */
export function clavicle(out: CanonicalObservation, usable: Uint8Array, bone: number, shoulder: number, upperBodyRotation: Quaternion): void {
  if (!usable[SENSOR_INDEX.neck] || !usable[shoulder]) return;
  clavicleRoot
    .set(REST_OFFSETS[bone * 3] - REST_OFFSETS[NECK * 3], REST_OFFSETS[bone * 3 + 1] - REST_OFFSETS[NECK * 3 + 1], REST_OFFSETS[bone * 3 + 2] - REST_OFFSETS[NECK * 3 + 2])
    .applyQuaternion(upperBodyRotation)
    .add(jointPosition(out, SENSOR_INDEX.neck, neckPosition));
  jointPosition(out, shoulder, clavicleDirection).sub(clavicleRoot);
  if (clavicleDirection.lengthSq() < 1e-8) return;
  swingFromRest(upperBodyRotation, bone, clavicleDirection.normalize(), clavicleRotation);
  storeBone(out, bone, clavicleRotation);
}

/**
 * The world rotation an upper arm hangs from → `target`: clavicle `bone`'s as stored when it is
 * sensed, else the upper body's.
 */
export function armParentRotation(out: CanonicalObservation, bone: number, upperBodyRotation: Quaternion, target: Quaternion): Quaternion {
  return out.boneSensed[bone] ? storedRotation(out, bone, target) : target.copy(upperBodyRotation);
}
