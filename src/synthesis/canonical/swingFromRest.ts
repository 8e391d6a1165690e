import { Quaternion, Vector3 } from 'three';
import { REST_END_SITES } from '../../skeleton/canonicalSkeleton';

const restDirection = new Vector3();
const swing = new Quaternion();

/**
 * World rotation of a bone that points along `direction` (unit, world) → `target`: the shortest
 * swing from the bone's rest direction, turned with its parent's world rotation `parent`, onto
 * `direction`, applied after `parent`. The twist about the bone is the parent's; `target` may be
 * `parent` or any scratch quaternion.
 */
export function swingFromRest(parent: Quaternion, bone: number, direction: Vector3, target: Quaternion): Quaternion {
  restDirection.fromArray(REST_END_SITES as unknown as number[], bone * 3).normalize().applyQuaternion(parent);
  swing.setFromUnitVectors(restDirection, direction);
  return target.multiplyQuaternions(swing, parent);
}
