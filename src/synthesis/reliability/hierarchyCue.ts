import { SENSOR_JOINT_COUNT, SENSOR_PARENT } from '../../skeleton/sensorJoints';

/**
 * Cue (e), the hierarchy (method.md §2.2): a child of an unreliable joint is suspect. A joint
 * whose parent was found wrong for a reason that places the parent itself (a jump, a stretched
 * bone, an impossible bone direction, an arm inside the body) is also failed when the bone
 * between them still has its length: the child moved WITH the parent (a whole forearm swapped
 * to the other side, an arm pulled onto the hip), so it is as wrong. When that bone is broken
 * instead, the parent's failure already explains it and the child keeps its own verdict.
 *
 * Joints are visited parents first, so a failure runs down a whole limb (elbow → hand).
 */

/** Depth of each sensor joint in SENSOR_PARENT's tree (torso 0, neck and hips 1, …). */
export const SENSOR_DEPTH: Int8Array = Int8Array.from({ length: SENSOR_JOINT_COUNT }, (_, joint) => {
  let depth = 0;
  for (let j = joint; SENSOR_PARENT[j] >= 0; j = SENSOR_PARENT[j]) depth++;
  return depth;
});

/** Sensor joints sorted parents first (by depth). */
export const SENSOR_TREE_ORDER: Int8Array = Int8Array.from(
  Array.from({ length: SENSOR_JOINT_COUNT }, (_, joint) => joint).sort((a, b) => SENSOR_DEPTH[a] - SENSOR_DEPTH[b] || a - b),
);

/**
 * Writes outScore [15]: for a joint whose parent has placement score ≥ 1 and whose bone to that
 * parent does not fail, the parent's score; 0 otherwise. Scores propagate down the tree.
 *
 * @param placementScore [15] per joint, the score of the placing cues (not the tracking state)
 * @param parentEdge [15] index into edgeScore of the bone joint–parent, or −1
 * @param edgeScore [E] bone length scores (≥ 1 = the bone is broken)
 * @param candidate [15]
 */
export function hierarchyCue(placementScore: Float32Array, parentEdge: Int8Array, edgeScore: Float32Array, candidate: Uint8Array, outScore: Float32Array): void {
  outScore.fill(0);
  for (let k = 0; k < SENSOR_JOINT_COUNT; k++) {
    const joint = SENSOR_TREE_ORDER[k];
    const parent = SENSOR_PARENT[joint];
    if (parent < 0 || candidate[joint] !== 1 || candidate[parent] !== 1) continue;
    const parentScore = Math.max(placementScore[parent], outScore[parent]);
    if (parentScore < 1) continue;
    const edge = parentEdge[joint];
    if (edge >= 0 && edgeScore[edge] >= 1) continue;
    outScore[joint] = parentScore;
  }
}
