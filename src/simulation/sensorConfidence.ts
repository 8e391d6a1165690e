import { SENSOR_JOINTS, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { Rng } from '../math/rng';
import type { SensorFrameState } from './sensorFrameState';
import type { SensorProfile } from './sensorProfiles';

/** Stateful confidence writer of one recording: one call per frame, in frame order. */
export interface SensorConfidence {
  /**
   * Rewrites the frame's pc (and, for a profile without orientations, qc and the quaternions)
   * from NiTE2's three states, which the failures work in (1 tracked, 0.5 inferred, 0 lost), to
   * what the profile's tracker reports. Call after the corrupt joints were labelled: a webcam's
   * visibility of 0.93 is its ordinary confidence, not a failure.
   */
  nextFrame(state: SensorFrameState): void;
}

/**
 * Creates the confidence writer of a profile (src/simulation/sensorProfiles.ts). A visibility
 * profile draws from `rng` in every frame, for all 15 joints whatever their state, so the
 * failures of a scenario never shift the stream; a state profile draws nothing.
 */
export function createSensorConfidence(profile: SensorProfile, rng: Rng, fps: number): SensorConfidence {
  const model = profile.confidence;
  const withOrientations = profile.orientations;
  if (model.kind === 'states') {
    return {
      nextFrame(state) {
        for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
          const pc = state.pc[j];
          state.pc[j] = pc >= 1 ? model.tracked : pc > 0 ? model.inferred : model.lost;
        }
        if (!withOrientations) clearOrientations(state);
      },
    };
  }
  const base = Float64Array.from(SENSOR_JOINTS, (name) => model.base[name]);
  const process = new Float64Array(SENSOR_JOINT_COUNT);
  const phi = Math.exp(-1 / (fps * model.correlationSeconds));
  const innovation = Math.sqrt(1 - phi * phi);
  let started = false;
  return {
    nextFrame(state) {
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        // Stationary start, as the position noise: the first frame draws from the marginal distribution.
        process[j] = started ? phi * process[j] + innovation * rng.gaussian() : rng.gaussian();
        const visibility = 1 - (1 - base[j]) * Math.exp(model.spread * process[j]);
        const pc = state.pc[j];
        state.pc[j] = pc >= 1 ? Math.max(0, visibility) : pc > 0 ? Math.max(0, model.inferredFactor * visibility) : 0;
      }
      started = true;
      if (!withOrientations) clearOrientations(state);
    },
  };
}

/** qc = 0 and the identity quaternion for every joint (the tracker reports no orientations). */
function clearOrientations(state: SensorFrameState): void {
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    state.qc[j] = 0;
    state.orientations[j * 4] = 0;
    state.orientations[j * 4 + 1] = 0;
    state.orientations[j * 4 + 2] = 0;
    state.orientations[j * 4 + 3] = 1;
  }
}
