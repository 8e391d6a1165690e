import { SENSOR_INDEX } from '../skeleton/sensorJoints';

/**
 * Deliberate tracker failures, as episodes on the frame timeline. An episode covers frames
 * [start, start + frames) of the simulated window; the simulator applies the active episodes
 * to each frame after the ordinary noise and labels the joints they corrupt in truth.corrupt.
 */

/** Kinds of failure (the failure modes of Kinect-class trackers in notes/nite2-and-sensors.md). */
export type FailureKind = 'occlusion' | 'interference' | 'backwardsLegs' | 'jump' | 'swap';

export type Side = 'left' | 'right';
export type Limb = 'leftArm' | 'rightArm' | 'leftLeg' | 'rightLeg';

export const LIMBS: readonly Limb[] = Object.freeze(['leftArm', 'rightArm', 'leftLeg', 'rightLeg']);

/** The three sensor joints of a limb: where it attaches, its middle and its end. */
export interface LimbJoints {
  readonly root: number;
  readonly middle: number;
  readonly end: number;
}

export const LIMB_JOINTS: Readonly<Record<Limb, LimbJoints>> = Object.freeze({
  leftArm: { root: SENSOR_INDEX.leftShoulder, middle: SENSOR_INDEX.leftElbow, end: SENSOR_INDEX.leftHand },
  rightArm: { root: SENSOR_INDEX.rightShoulder, middle: SENSOR_INDEX.rightElbow, end: SENSOR_INDEX.rightHand },
  leftLeg: { root: SENSOR_INDEX.leftHip, middle: SENSOR_INDEX.leftKnee, end: SENSOR_INDEX.leftFoot },
  rightLeg: { root: SENSOR_INDEX.rightHip, middle: SENSOR_INDEX.rightKnee, end: SENSOR_INDEX.rightFoot },
});

interface EpisodeSpan {
  /** First frame (index into the simulated window). */
  readonly start: number;
  /** Number of frames. */
  readonly frames: number;
}

/**
 * A limb hidden from the sensor. 'lost': pc 0 (and qc 0), the position frozen where it was last
 * seen (meaningless). 'inferred': pc 0.5 (qc 0.5), the limb's last seen pose carried along with
 * its root joint and drifting away at `driftMmPerSecond` (the end joint; the middle joint half).
 */
export interface OcclusionEpisode extends EpisodeSpan {
  readonly kind: 'occlusion';
  readonly limb: Limb;
  readonly variant: 'lost' | 'inferred';
  readonly driftMmPerSecond: readonly [number, number, number];
}

/** An arm merged into the body at full confidence: hand (and elbow) on the hip/torso surface. */
export interface InterferenceEpisode extends EpisodeSpan {
  readonly kind: 'interference';
  readonly side: Side;
  readonly includeElbow: boolean;
}

/** Knees bent the wrong way (hyperextended) at full confidence, by at least `minimumBendDegrees`. */
export interface BackwardsLegsEpisode extends EpisodeSpan {
  readonly kind: 'backwardsLegs';
  readonly sides: readonly Side[];
  readonly minimumBendDegrees: number;
}

/** One joint displaced by a fixed offset (20–40 cm) for a few frames at full confidence. */
export interface JumpEpisode extends EpisodeSpan {
  readonly kind: 'jump';
  readonly joint: number;
  readonly offsetMm: readonly [number, number, number];
}

/** Left and right elbows+hands (arms) or knees+feet (legs) reported swapped. */
export interface SwapEpisode extends EpisodeSpan {
  readonly kind: 'swap';
  readonly pair: 'arms' | 'legs';
}

export type FailureEpisode = OcclusionEpisode | InterferenceEpisode | BackwardsLegsEpisode | JumpEpisode | SwapEpisode;
