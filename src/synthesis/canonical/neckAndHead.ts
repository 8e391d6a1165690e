import { Quaternion, Vector3 } from 'three';
import { BONE_INDEX } from '../../skeleton/canonicalSkeleton';
import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import { mirrorQuaternionZ } from '../../skeleton/sensorSpace';
import type { SensorFrame } from '../sensorFrame';
import type { CanonicalObservation } from '../toCanonical';
import { jointPosition, storedRotation, storeBone } from './observationBuffers';
import { swingFromRest } from './swingFromRest';

const J = SENSOR_INDEX;
const B = BONE_INDEX;
/** Orientation confidence from which the sensor's head orientation is used. */
const HEAD_ORIENTED = 0.5;

// Canonical metres, then a unit direction (world).
const neckPosition = new Vector3();
const neckToHead = new Vector3();
const headRotation = new Quaternion();
const neckRotation = new Quaternion();

/**
 * Stores the neck and the head under the upper body (`upperBodyRotation`) when the neck and head
 * joints are usable. The head turns with its own orientation when the sensor gives one
 * (confidence ≥ 0.5), else with the neck; the neck points at the sensed head centre. (Pointing
 * it at the head bone's joint, the head site below the centre, measured it over 6 cm where a
 * tracker puts its neck halfway up the neck (Azure), and the continuity cue took that noise for a
 * head turning too fast: docs/reliability.md. The synthesis aims the output's neck at the head
 * site itself.)
 */
export function neckAndHead(out: CanonicalObservation, usable: Uint8Array, frame: SensorFrame, upperBodyRotation: Quaternion): void {
  if (!usable[J.neck] || !usable[J.head]) return;
  const headOriented = frame.orientationConfidences[J.head] >= HEAD_ORIENTED;
  jointPosition(out, J.head, neckToHead);
  if (headOriented) {
    // Converted into the head's slot and read back from there, so the head rotation is the stored
    // float32 one; the slot keeps it even when the neck below turns out degenerate.
    mirrorQuaternionZ(frame.orientations, J.head * 4, out.worldRotations, B.head * 4);
    storedRotation(out, B.head, headRotation).normalize();
  }
  neckToHead.sub(jointPosition(out, J.neck, neckPosition));
  if (neckToHead.lengthSq() > 1e-8) {
    swingFromRest(upperBodyRotation, B.neck, neckToHead.normalize(), neckRotation);
    storeBone(out, B.neck, neckRotation);
    storeBone(out, B.head, headOriented ? headRotation : neckRotation);
  }
}
