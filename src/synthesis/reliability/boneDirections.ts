import { Quaternion, Vector3 } from 'three';
import { BONE_COUNT, REST_END_SITES } from '../../skeleton/canonicalSkeleton';
import { coverageRotation } from './localRotations';

const rotation = new Quaternion();
const direction = new Vector3();
const scratch = new Float32Array(4);

/**
 * Unit direction of each bone in its parent's frame: REST_END_SITES of the bone turned by its
 * local rotation (for the root, its world rotation without heading), exactly as the database
 * builder measures direction coverage. Writes outDirection [B×3] where valid [B] is 1.
 * Pure, allocates nothing.
 *
 * @param local [B×4] local rotations (observedLocalRotations)
 */
export function boneDirections(local: Float32Array, valid: Uint8Array, outDirection: Float32Array): void {
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    if (valid[bone] !== 1) continue;
    coverageRotation(local, bone, scratch);
    rotation.fromArray(scratch as unknown as number[]);
    direction.set(REST_END_SITES[bone * 3], REST_END_SITES[bone * 3 + 1], REST_END_SITES[bone * 3 + 2]).normalize().applyQuaternion(rotation);
    outDirection[bone * 3] = direction.x;
    outDirection[bone * 3 + 1] = direction.y;
    outDirection[bone * 3 + 2] = direction.z;
  }
}
