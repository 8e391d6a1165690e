import { SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';
import { SENSOR_DEPTH } from './hierarchyCue';

/**
 * Which joint is to blame for the edges that fail (bone length or bone continuity)? A wrong joint
 * breaks every edge it belongs to, while the joints at the other ends keep their other edges
 * intact. So, repeatedly: blame the joint with the most failing edges (then the larger share of
 * its edges failing, then the one further from the torso, since limb ends fail most), and
 * consider its edges explained. A jumped elbow breaks shoulder–elbow and elbow–hand: the elbow
 * is blamed, the hand is not; a jumped hand breaks only elbow–hand, which is all of the hand's
 * edges but half of the elbow's: the hand is blamed.
 *
 * Joints another cue has already failed on their own (a jump, a swap: `failed`) explain their
 * failing edges first, so a jumped elbow takes the broken forearm with it and the hand is spared.
 *
 * Layout: edgeJoints [E×2]; edgeScore [E] (≥ 1 = fails); candidate [15] (joints that count);
 * failed [15]; outScore [15] = the largest failing-edge score that blamed the joint, 0 otherwise.
 * Allocates nothing (scratch is module-level).
 */
const failing = new Uint8Array(64);
const count = new Int32Array(SENSOR_JOINT_COUNT);
const degree = new Int32Array(SENSOR_JOINT_COUNT);

export function edgeBlame(edgeJoints: Int8Array, edgeScore: Float32Array, candidate: Uint8Array, failed: Uint8Array, outScore: Float32Array): void {
  const edges = edgeScore.length;
  outScore.fill(0);
  count.fill(0);
  degree.fill(0);
  let remaining = 0;
  for (let e = 0; e < edges; e++) {
    const a = edgeJoints[e * 2];
    const b = edgeJoints[e * 2 + 1];
    failing[e] = 0;
    if (candidate[a] !== 1 || candidate[b] !== 1) continue;
    degree[a]++;
    degree[b]++;
    if (edgeScore[e] >= 1) {
      failing[e] = 1;
      count[a]++;
      count[b]++;
      remaining++;
    }
  }
  for (let j = 0; j < SENSOR_JOINT_COUNT && remaining > 0; j++) {
    if (failed[j] === 1 && count[j] > 0) remaining -= explain(edgeJoints, edgeScore, edges, j, outScore);
  }
  while (remaining > 0) {
    let best = -1;
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (count[j] === 0) continue;
      if (best < 0 || better(j, best)) best = j;
    }
    if (best < 0) break;
    remaining -= explain(edgeJoints, edgeScore, edges, best, outScore);
  }
}

/** Blames `joint` for its failing edges and removes them; returns how many it explained. */
function explain(edgeJoints: Int8Array, edgeScore: Float32Array, edges: number, joint: number, outScore: Float32Array): number {
  let explained = 0;
  for (let e = 0; e < edges; e++) {
    if (failing[e] !== 1) continue;
    const a = edgeJoints[e * 2];
    const b = edgeJoints[e * 2 + 1];
    if (a !== joint && b !== joint) continue;
    failing[e] = 0;
    explained++;
    count[a]--;
    count[b]--;
    if (edgeScore[e] > outScore[joint]) outScore[joint] = edgeScore[e];
  }
  return explained;
}

/** True when joint j is the likelier culprit than joint k. */
function better(j: number, k: number): boolean {
  if (count[j] !== count[k]) return count[j] > count[k];
  // Compare count/degree without dividing.
  const shareJ = count[j] * degree[k];
  const shareK = count[k] * degree[j];
  if (shareJ !== shareK) return shareJ > shareK;
  return SENSOR_DEPTH[j] > SENSOR_DEPTH[k];
}
