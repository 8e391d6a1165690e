import { Quaternion, Vector3 } from 'three';
import { BONE_INDEX } from '../skeleton/canonicalSkeleton';
import { SENSOR_JOINTS, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { SensorProfile } from './sensorProfiles';

/** `toward` of a point that has none (the bone's joint itself, plus its offset). */
const NO_TARGET = -1;
/** `toward` of a point placed along the bone's own end site. */
const END_SITE = -2;

/**
 * A profile's joint sites as flat arrays, for the per-frame loop. Layout: per joint, its points
 * are pointStart[j] .. pointStart[j + 1] − 1; per point: bone, toward (a bone index, NO_TARGET or
 * END_SITE), along, offset [3] metres in the bone's rest frame.
 */
export interface CompiledProfileSites {
  readonly pointStart: Int16Array;
  readonly bone: Int8Array;
  readonly toward: Int8Array;
  readonly along: Float64Array;
  /** Single precision, as SENSOR_SITE_OFFSETS: NiTE2's sites must give exactly the numbers they always gave. */
  readonly offset: Float32Array;
  /** Per joint: the canonical bone whose orientation it reports, or −1. */
  readonly orientationBone: Int8Array;
}

/** Flattens a profile's sites (once per recording). Allocates. */
export function compileProfileSites(profile: SensorProfile): CompiledProfileSites {
  const points = SENSOR_JOINTS.flatMap((name) => profile.sites[name].points);
  const pointStart = new Int16Array(SENSOR_JOINT_COUNT + 1);
  SENSOR_JOINTS.forEach((name, j) => (pointStart[j + 1] = pointStart[j] + profile.sites[name].points.length));
  const orientationBone = Int8Array.from(SENSOR_JOINTS, (name) => {
    const bone = profile.orientations ? profile.sites[name].orientationBone : null;
    return bone === null ? -1 : BONE_INDEX[bone];
  });
  return {
    pointStart,
    bone: Int8Array.from(points, (point) => BONE_INDEX[point.bone]),
    toward: Int8Array.from(points, (point) => (point.toward === undefined ? NO_TARGET : point.toward === 'end' ? END_SITE : BONE_INDEX[point.toward])),
    along: Float64Array.from(points, (point) => point.along ?? 0),
    offset: Float32Array.from(points.flatMap((point) => point.offset ?? [0, 0, 0])),
    orientationBone,
  };
}

// Module-level scratch: the per-frame loop allocates nothing.
const rotation = new Quaternion();
const offset = new Vector3();
const point = new Vector3();
const sum = new Vector3();

/**
 * Positions of the 15 joints as the profile defines them, on a posed canonical skeleton.
 *
 * @param sites from compileProfileSites.
 * @param worldPositions [B×3] joint positions from forwardKinematics.
 * @param worldRotations [B×4] world rotations from forwardKinematics.
 * @param endSites [B×3] the person's bone end sites, metres, bone rest frame (scaledEndSites).
 * @param out [15×3] joint positions, same space and units as worldPositions, written.
 * @param siteScale scale of the points' `offset` (the person's size relative to the rest pose).
 */
export function profileJointPositions(
  sites: CompiledProfileSites,
  worldPositions: ArrayLike<number>,
  worldRotations: ArrayLike<number>,
  endSites: ArrayLike<number>,
  out: Float32Array | Float64Array,
  siteScale: number,
): void {
  for (let joint = 0; joint < SENSOR_JOINT_COUNT; joint++) {
    const first = sites.pointStart[joint];
    const count = sites.pointStart[joint + 1] - first;
    for (let k = first; k < first + count; k++) {
      const bone = sites.bone[k];
      rotation.set(worldRotations[bone * 4], worldRotations[bone * 4 + 1], worldRotations[bone * 4 + 2], worldRotations[bone * 4 + 3]);
      // The same operations, in the same order, as sensorJointPositions: NiTE2 joints come out bit for bit the same.
      offset.set(sites.offset[k * 3], sites.offset[k * 3 + 1], sites.offset[k * 3 + 2]).multiplyScalar(siteScale).applyQuaternion(rotation);
      point.set(worldPositions[bone * 3] + offset.x, worldPositions[bone * 3 + 1] + offset.y, worldPositions[bone * 3 + 2] + offset.z);
      const toward = sites.toward[k];
      if (toward !== NO_TARGET) {
        const along = sites.along[k];
        if (toward === END_SITE) {
          offset.set(endSites[bone * 3], endSites[bone * 3 + 1], endSites[bone * 3 + 2]).applyQuaternion(rotation);
        } else {
          offset.set(worldPositions[toward * 3] - worldPositions[bone * 3], worldPositions[toward * 3 + 1] - worldPositions[bone * 3 + 1], worldPositions[toward * 3 + 2] - worldPositions[bone * 3 + 2]);
        }
        point.addScaledVector(offset, along);
      }
      if (count === 1) {
        sum.copy(point);
      } else if (k === first) {
        sum.copy(point).divideScalar(count);
      } else {
        sum.addScaledVector(point, 1 / count);
      }
    }
    out[joint * 3] = sum.x;
    out[joint * 3 + 1] = sum.y;
    out[joint * 3 + 2] = sum.z;
  }
}
