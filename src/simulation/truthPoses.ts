import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { canonicalToSensorPosition, mirrorQuaternionZ } from '../skeleton/sensorSpace';
import type { PlacedClip } from './placement';
import { compileProfileSites, profileJointPositions } from './profileJointPositions';
import { DEFAULT_SENSOR_PROFILE, SENSOR_PROFILES, type SensorProfile } from './sensorProfiles';

/**
 * The exact (noise-free) sensor-space pose of every frame: what a perfect sensor would report,
 * with the joints where the sensor profile puts them.
 * Layout: positions [n×15×3] millimetres, sensor space; orientations [n×15×4] x,y,z,w in sensor
 * space relative to the T-pose facing the sensor (identity for hands and feet, which report
 * none, and for every joint of a profile without orientations); NiTE2 joint order (SENSOR_JOINTS).
 */
export interface TruthPoses {
  readonly frames: number;
  readonly positions: Float64Array;
  readonly orientations: Float64Array;
}

/** Forward kinematics of every placed frame, mapped to the profile's 15 joints. Allocates the result. */
export function computeTruthPoses(placed: PlacedClip, profile: SensorProfile = SENSOR_PROFILES[DEFAULT_SENSOR_PROFILE]): TruthPoses {
  const sites = compileProfileSites(profile);
  const frames = placed.frames;
  const positions = new Float64Array(frames * SENSOR_JOINT_COUNT * 3);
  const orientations = new Float64Array(frames * SENSOR_JOINT_COUNT * 4);
  const bonePositions = new Float64Array(BONE_COUNT * 3);
  const boneRotations = new Float64Array(BONE_COUNT * 4);
  const jointPositions = new Float64Array(SENSOR_JOINT_COUNT * 3);
  for (let f = 0; f < frames; f++) {
    forwardKinematics(placed.rotations, placed.rootPositions.subarray(f * 3, f * 3 + 3), placed.offsets, bonePositions, boneRotations, f * BONE_COUNT * 4);
    profileJointPositions(sites, bonePositions, boneRotations, placed.endSites, jointPositions, placed.siteScale);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const p = (f * SENSOR_JOINT_COUNT + j) * 3;
      canonicalToSensorPosition(jointPositions, j * 3, positions, p);
      const q = (f * SENSOR_JOINT_COUNT + j) * 4;
      const bone = sites.orientationBone[j];
      if (bone < 0) {
        orientations[q + 3] = 1;
        continue;
      }
      // Canonical world rotations are relative to the T-pose facing canonical +z (the sensor);
      // mirroring z turns them into sensor-space rotations with the same reference.
      mirrorQuaternionZ(boneRotations, bone * 4, orientations, q);
      canonicalizeSign(orientations, q);
    }
  }
  return { frames, positions, orientations };
}

/** q and −q are the same rotation; writing w ≥ 0 keeps recordings readable and comparable. */
export function canonicalizeSign(q: Float64Array | Float32Array, offset: number): void {
  if (q[offset + 3] >= 0) return;
  q[offset] = -q[offset];
  q[offset + 1] = -q[offset + 1];
  q[offset + 2] = -q[offset + 2];
  q[offset + 3] = -q[offset + 3];
}
