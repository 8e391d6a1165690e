/**
 * Frames built in code for the reliability tests: canonical poses (local rotations) turned into
 * the sensor frame a perfect sensor would report, the observation the estimator expects, and the
 * shipped segment database (read once).
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { Quaternion, Vector3 } from 'three';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS, type CanonicalBoneName } from '../../../src/skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../../../src/skeleton/forwardKinematics';
import { SENSOR_JOINT_COUNT } from '../../../src/skeleton/sensorJoints';
import { canonicalToSensorPosition } from '../../../src/skeleton/sensorSpace';
import { readSegmentDatabase } from '../../../src/database/readSegmentDatabase';
import type { SegmentDatabase } from '../../../src/database/SegmentDatabase';
import { createSensorFrame, type SensorFrame } from '../../../src/synthesis/sensorFrame';
import { createCanonicalObservation, toCanonical, type CanonicalObservation } from '../../../src/synthesis/toCanonical';

let shipped: SegmentDatabase | null = null;

/** The shipped public/segments.bin. */
export function shippedDatabase(): SegmentDatabase {
  shipped ??= readSegmentDatabase(new Uint8Array(readFileSync(resolve(__dirname, '../../../public/segments.bin'))));
  return shipped;
}

/** A neutral standing pose: arms hanging 70° down from the T-pose, elbows a little bent. */
export function standingPose(): Float32Array {
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) rotations[b * 4 + 3] = 1;
  setRotation(rotations, 'leftUpperArm', [0, 0, 1], -70);
  setRotation(rotations, 'rightUpperArm', [0, 0, 1], 70);
  setRotation(rotations, 'leftLowerArm', [0, 1, 0], -20);
  setRotation(rotations, 'rightLowerArm', [0, 1, 0], 20);
  return rotations;
}

/** Sets a bone's local rotation to `degrees` about `axis`. */
export function setRotation(rotations: Float32Array, bone: CanonicalBoneName, axis: readonly [number, number, number], degrees: number): void {
  new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), (degrees * Math.PI) / 180).toArray(rotations as unknown as number[], BONE_INDEX[bone] * 4);
}

/** The 15 sensor joints of a pose, mm in sensor space, with the person `distance` m from the sensor. */
export function sensorJoints(rotations: Float32Array, distance = 2.5): Float32Array {
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  const canonical = new Float32Array(SENSOR_JOINT_COUNT * 3);
  forwardKinematics(rotations, [0, 0.1, -distance], REST_OFFSETS, positions, world);
  sensorJointPositions(positions, world, canonical);
  const out = new Float32Array(SENSOR_JOINT_COUNT * 3);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) canonicalToSensorPosition(canonical, j * 3, out, j * 3);
  return out;
}

/** A full-confidence sensor frame with the given joint positions (mm). */
export function frameOf(positions: Float32Array, confidence = 1): SensorFrame {
  const frame = createSensorFrame();
  frame.positions.set(positions);
  frame.confidences.fill(confidence);
  return frame;
}

/** Deterministic small noise (mm) so that frames are not bit-identical. */
export function jitter(positions: Float32Array, frame: number, amplitudeMm = 2): Float32Array {
  const out = Float32Array.from(positions);
  for (let k = 0; k < out.length; k++) out[k] += amplitudeMm * Math.sin(frame * 1.7 + k * 2.3);
  return out;
}

/** The observation the estimator expects for a frame: toCanonical of the joints present with pc > 0. */
export function observe(frame: SensorFrame, out: CanonicalObservation = createCanonicalObservation()): CanonicalObservation {
  const usable = Uint8Array.from(frame.confidences, (pc) => (pc > 0 ? 1 : 0));
  toCanonical(frame, usable, out);
  return out;
}
