import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import type { InterferenceEpisode } from '../failureEpisode';
import { bodyAxes, moveJointTo, rampWeight, type SensorFrameState } from '../sensorFrameState';

/**
 * Where a merged arm is reported, relative to the true body (mm): the hand on the outside of its
 * hip, the elbow on the side of the torso, both a little in front of the body (the tracker takes
 * the nearest body surface for the arm).
 */
export const INTERFERENCE_GEOMETRY = Object.freeze({
  handOutwardMm: 50,
  handForwardMm: 30,
  elbowOutwardMm: 150,
  elbowForwardMm: 20,
});

const axes = new Float64Array(6);

/** Applies frame `index` of an interference episode: the arm slides onto the body over 3 frames and back. */
export function applyInterference(episode: InterferenceEpisode, index: number, state: SensorFrameState): void {
  const left = episode.side === 'left';
  const hip = left ? SENSOR_INDEX.leftHip : SENSOR_INDEX.rightHip;
  const hand = left ? SENSOR_INDEX.leftHand : SENSOR_INDEX.rightHand;
  const elbow = left ? SENSOR_INDEX.leftElbow : SENSOR_INDEX.rightElbow;
  const torso = SENSOR_INDEX.torso;
  const weight = rampWeight(index, episode.frames);
  bodyAxes(state.truth, axes);
  const outward = left ? 1 : -1;
  const t = state.truth;
  const g = INTERFERENCE_GEOMETRY;
  const target = (joint: number, anchor: number, outwardMm: number, forwardMm: number, axis: number): number => {
    const goal = t[anchor * 3 + axis] + outward * outwardMm * axes[axis] + forwardMm * axes[3 + axis];
    return t[joint * 3 + axis] + weight * (goal - t[joint * 3 + axis]);
  };
  moveJointTo(state, hand, target(hand, hip, g.handOutwardMm, g.handForwardMm, 0), target(hand, hip, g.handOutwardMm, g.handForwardMm, 1), target(hand, hip, g.handOutwardMm, g.handForwardMm, 2));
  if (episode.includeElbow) {
    moveJointTo(state, elbow, target(elbow, torso, g.elbowOutwardMm, g.elbowForwardMm, 0), target(elbow, torso, g.elbowOutwardMm, g.elbowForwardMm, 1), target(elbow, torso, g.elbowOutwardMm, g.elbowForwardMm, 2));
  }
}
