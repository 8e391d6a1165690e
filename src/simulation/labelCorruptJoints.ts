import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { SensorFrameState } from './sensorFrameState';

/**
 * What counts as "deliberately corrupted beyond ordinary noise" (truth.corrupt). A joint is
 * listed when, compared with the noisy report a working tracker would have given:
 *  - its position confidence was lowered (occluded: pc 0.5 inferred or pc 0 lost), or
 *  - its reported position moved by at least positionMm, or
 *  - it reports an orientation (qc > 0) that turned by at least orientationDegrees.
 * The thresholds keep the first and last frames of a ramped failure, where the joint has
 * barely moved yet, and swaps of two limbs that happen to be in the same place, out of the list.
 */
export const CORRUPTION_THRESHOLDS = Object.freeze({
  positionMm: 20,
  orientationDegrees: 10,
});

const COS_HALF_ORIENTATION = Math.cos(((CORRUPTION_THRESHOLDS.orientationDegrees / 2) * Math.PI) / 180);

/** Indices of the corrupted joints of the frame, ascending and unique. Allocates the list. */
export function labelCorruptJoints(state: SensorFrameState): number[] {
  const corrupt: number[] = [];
  for (let joint = 0; joint < SENSOR_JOINT_COUNT; joint++) {
    if (state.pc[joint] < 1) {
      corrupt.push(joint);
      continue;
    }
    const p = joint * 3;
    const moved = Math.hypot(
      state.positions[p] - state.nominalPositions[p],
      state.positions[p + 1] - state.nominalPositions[p + 1],
      state.positions[p + 2] - state.nominalPositions[p + 2],
    );
    if (moved >= CORRUPTION_THRESHOLDS.positionMm) {
      corrupt.push(joint);
      continue;
    }
    if (state.qc[joint] > 0) {
      const q = joint * 4;
      let dot = 0;
      for (let c = 0; c < 4; c++) dot += state.orientations[q + c] * state.nominalOrientations[q + c];
      // The angle between unit quaternions q1, q2 is 2·acos(|q1·q2|).
      if (Math.abs(dot) < COS_HALF_ORIENTATION) corrupt.push(joint);
    }
  }
  return corrupt;
}
