import type { CanonicalClip } from '../motion/bvhImport';
import { createRng, deriveSeed, type Rng } from '../math/rng';
import type { RecordedJoint, RecordedUser } from '../recording/recordingTypes';
import { PRIVACY_KEEP, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { SENSOR_ORIENTATION_BONE } from '../skeleton/sensorMapping';
import { applyFailures, createOcclusionMemory } from './applyFailures';
import { applyCrossingPath } from './crossingPath';
import type { FailureEpisode } from './failureEpisode';
import { applyBodyOcclusion, createBodyOcclusionMemory, type BodyOcclusionMemory, type HiddenStretch } from './failures/applyBodyOcclusion';
import type { OcclusionMemory } from './failures/applyOcclusion';
import { labelCorruptJoints } from './labelCorruptJoints';
import { choosePersonVariation, type PersonVariation } from './personVariation';
import { placeClip, type SensorPlacement } from './placement';
import { planEpisodes } from './planEpisodes';
import { reorientMovedJoints } from './reorientMovedJoints';
import { isPrivacyScenario, type ScenarioName } from './scenarios';
import { createSensorConfidence, type SensorConfidence } from './sensorConfidence';
import { createSensorFrameState, type SensorFrameState } from './sensorFrameState';
import { createSensorNoise, type SensorNoise } from './sensorNoise';
import type { SensorProfile } from './sensorProfiles';
import { computeTruthPoses, type TruthPoses } from './truthPoses';

/** Who one simulated person is and where they stand (also written into the header). */
export interface PersonSettings {
  readonly clip: string;
  readonly startFrame: number;
  readonly placement: SensorPlacement;
  readonly proportions: PersonVariation;
  /** The clip's initial hips heading that was removed so the person faces the sensor, degrees. */
  readonly removedHeadingDegrees: number;
  /** With --cross: the hips x the person glides to, metres (from placement.lateralMetres); null when the person stays. */
  readonly crossToMetres: number | null;
}

/** Everything a person needs besides the others in the room. */
export interface PersonSetup {
  /** Index in the group, 0 first; person 0 draws from the streams one-person recordings always used. */
  readonly index: number;
  readonly clip: CanonicalClip;
  readonly clipName: string;
  readonly startFrame: number;
  readonly frames: number;
  readonly placement: SensorPlacement;
  readonly crossToMetres: number | null;
  readonly scenario: ScenarioName;
  readonly profile: SensorProfile;
  readonly seed: number;
  readonly rate: number;
  readonly noiseScale: number;
  readonly includeTruth: boolean;
}

/**
 * Seed label of one of a person's random streams: the first person's are the labels every
 * one-person recording used (so those stay byte for byte as they were), the others' are suffixed.
 */
export function personStreamLabel(index: number, label: string): string {
  return index === 0 ? label : `${label}:person${index + 1}`;
}

/**
 * One simulated person: their placed clip, truth, planned failures, noise and confidence, and
 * the per-frame buffers. A frame is made in three steps, so that the group can hide joints
 * between them: beginFrame (noise and the person's own failures), hideJoints (joints behind
 * other people; skipped when alone) and finishFrame (orientations, labels, confidences, the
 * user entry). Call them for frames 0, 1, … in order. Allocates at construction and one user
 * entry per frame.
 */
export class SimulatedPerson {
  readonly settings: PersonSettings;
  readonly truth: TruthPoses;
  readonly episodes: readonly FailureEpisode[];
  /** Frames in which at least one joint was listed as corrupt. */
  corruptFrames = 0;
  private readonly setup: PersonSetup;
  private readonly noise: SensorNoise;
  private readonly confidence: SensorConfidence;
  private readonly state: SensorFrameState;
  private readonly memory: OcclusionMemory = createOcclusionMemory();
  private readonly bodyMemory: BodyOcclusionMemory = createBodyOcclusionMemory();
  private readonly crowdRng: Rng;

  constructor(setup: PersonSetup) {
    const { index, clip, seed, scenario, profile } = setup;
    const label = (name: string): number => deriveSeed(seed, personStreamLabel(index, name));
    this.setup = setup;
    const proportions = choosePersonVariation(createRng(label('body')));
    const placed = placeClip(clip, setup.startFrame, setup.frames, setup.placement, proportions);
    if (setup.crossToMetres !== null) applyCrossingPath(placed, setup.placement.lateralMetres, setup.crossToMetres);
    this.truth = computeTruthPoses(placed, profile);
    const fps = clip.fps;
    this.episodes = planEpisodes(scenario, createRng(label(`episodes:${scenario}`)), { fps, truth: this.truth, rate: setup.rate });
    this.noise = createSensorNoise(createRng(label('noise')), setup.noiseScale, fps);
    // Its own stream: NiTE2 draws nothing from it, so adding profiles changed no NiTE2 recording.
    this.confidence = createSensorConfidence(profile, createRng(label('confidence')), fps);
    // Drawn only when another person hides a joint: one-person recordings never touch it.
    this.crowdRng = createRng(deriveSeed(seed, `crowd:person${index + 1}`));
    this.state = createSensorFrameState(fps);
    this.settings = {
      clip: setup.clipName,
      startFrame: setup.startFrame,
      placement: setup.placement,
      proportions,
      removedHeadingDegrees: (placed.removedHeading * 180) / Math.PI,
      crossToMetres: setup.crossToMetres,
    };
  }

  /** The stretches in which other people hid joints of this person. */
  get hiddenStretches(): readonly HiddenStretch[] {
    return this.bodyMemory.stretches;
  }

  /** Step 1: the noisy report of frame f with the person's own failures applied. */
  beginFrame(f: number): void {
    const { state, truth, setup } = this;
    state.frame = f;
    state.truth.set(truth.positions.subarray(f * SENSOR_JOINT_COUNT * 3, (f + 1) * SENSOR_JOINT_COUNT * 3));
    this.noise.nextFrame(truth.positions, truth.orientations, f * SENSOR_JOINT_COUNT, state.nominalPositions, state.nominalOrientations);
    state.positions.set(state.nominalPositions);
    state.orientations.set(state.nominalOrientations);
    if (f === 0) {
      state.previousPositions.set(state.nominalPositions);
      state.previousOrientations.set(state.nominalOrientations);
    }
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      state.pc[j] = 1;
      state.qc[j] = setup.profile.orientations && SENSOR_ORIENTATION_BONE[j] >= 0 ? 1 : 0;
    }
    applyFailures(this.episodes, state, this.memory);
  }

  /**
   * Step 2: the joints other people hide in this frame (`hidden[j]` = 1; `occluders`: who hides
   * them). Joints the scenario does not send (privacy) are left alone. Modifies `hidden`.
   */
  hideJoints(hidden: Uint8Array, occluders: readonly number[]): void {
    if (isPrivacyScenario(this.setup.scenario)) for (let j = 0; j < SENSOR_JOINT_COUNT; j++) hidden[j] &= PRIVACY_KEEP[j];
    applyBodyOcclusion(hidden, occluders, this.state, this.bodyMemory, this.crowdRng);
  }

  /** Step 3: finishes frame f and returns the person's user entry under `id`. */
  finishFrame(id: number): RecordedUser {
    const { state, setup } = this;
    reorientMovedJoints(state);
    const corrupt = labelCorruptJoints(state);
    if (corrupt.length > 0) this.corruptFrames++;
    this.confidence.nextFrame(state);

    const joints: RecordedJoint[] = new Array(SENSOR_JOINT_COUNT);
    const p = state.positions;
    const q = state.orientations;
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (isPrivacyScenario(setup.scenario) && PRIVACY_KEEP[j] === 0) {
        joints[j] = null;
        continue;
      }
      joints[j] = [p[j * 3], p[j * 3 + 1], p[j * 3 + 2], state.pc[j], q[j * 4], q[j * 4 + 1], q[j * 4 + 2], q[j * 4 + 3], state.qc[j]];
    }
    const user: RecordedUser = { id, state: 'tracked', joints };
    if (setup.includeTruth) {
      const positions: [number, number, number][] = [];
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) positions.push([state.truth[j * 3], state.truth[j * 3 + 1], state.truth[j * 3 + 2]]);
      user.truth = { positions, corrupt };
    }
    state.previousPositions.set(state.positions);
    state.previousOrientations.set(state.orientations);
    return user;
  }
}
