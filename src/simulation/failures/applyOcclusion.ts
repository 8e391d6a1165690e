import { SENSOR_ORIENTATION_BONE } from '../../skeleton/sensorMapping';
import { LIMB_JOINTS, type OcclusionEpisode } from '../failureEpisode';
import type { SensorFrameState } from '../sensorFrameState';

/** Per-episode memory of an occlusion: the limb as it was last reported before the episode. */
export interface OcclusionMemory {
  /** [15×3] mm: positions reported in the frame before the episode. */
  readonly positions: Float64Array;
  /** [15×4]: orientations reported in the frame before the episode. */
  readonly orientations: Float64Array;
}

/** Position confidence NiTE2 reports for a joint it cannot see but infers. */
export const INFERRED_CONFIDENCE = 0.5;

/**
 * Applies frame `index` (0-based within the episode) of an occlusion. On index 0 the memory is
 * filled from the previous frame's report. 'lost' joints keep that frozen position at pc = 0;
 * 'inferred' joints keep their last offset from the limb's root joint (the body moves on, the
 * limb's pose does not), drifting away, at pc = 0.5. Orientations freeze in both variants.
 */
export function applyOcclusion(episode: OcclusionEpisode, index: number, state: SensorFrameState, memory: OcclusionMemory): void {
  const { root, middle, end } = LIMB_JOINTS[episode.limb];
  if (index === 0) {
    memory.positions.set(state.previousPositions);
    memory.orientations.set(state.previousOrientations);
  }
  const seconds = (index + 1) / state.fps;
  for (const joint of [middle, end]) {
    const p = joint * 3;
    if (episode.variant === 'lost') {
      for (let axis = 0; axis < 3; axis++) state.positions[p + axis] = memory.positions[p + axis];
      state.pc[joint] = 0;
    } else {
      // The middle joint drifts half as far as the end: the whole limb swings away.
      const drift = joint === end ? seconds : seconds / 2;
      for (let axis = 0; axis < 3; axis++) {
        const offsetFromRoot = memory.positions[p + axis] - memory.positions[root * 3 + axis];
        state.positions[p + axis] = state.positions[root * 3 + axis] + offsetFromRoot + episode.driftMmPerSecond[axis] * drift;
      }
      state.pc[joint] = INFERRED_CONFIDENCE;
    }
    if (SENSOR_ORIENTATION_BONE[joint] >= 0) {
      for (let c = 0; c < 4; c++) state.orientations[joint * 4 + c] = memory.orientations[joint * 4 + c];
      state.qc[joint] = episode.variant === 'lost' ? 0 : INFERRED_CONFIDENCE;
    }
  }
}
