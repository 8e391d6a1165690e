import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import type { SwapEpisode } from '../failureEpisode';
import type { SensorFrameState } from '../sensorFrameState';

const ARM_PAIRS: readonly (readonly [number, number])[] = [
  [SENSOR_INDEX.leftElbow, SENSOR_INDEX.rightElbow],
  [SENSOR_INDEX.leftHand, SENSOR_INDEX.rightHand],
];
const LEG_PAIRS: readonly (readonly [number, number])[] = [
  [SENSOR_INDEX.leftKnee, SENSOR_INDEX.rightKnee],
  [SENSOR_INDEX.leftFoot, SENSOR_INDEX.rightFoot],
];

function swapRange(values: Float64Array, a: number, b: number, stride: number): void {
  for (let k = 0; k < stride; k++) {
    const kept = values[a * stride + k];
    values[a * stride + k] = values[b * stride + k];
    values[b * stride + k] = kept;
  }
}

/** Applies a left/right swap: the whole entries (position, orientation, confidences) trade places. */
export function applySwap(episode: SwapEpisode, state: SensorFrameState): void {
  for (const [a, b] of episode.pair === 'arms' ? ARM_PAIRS : LEG_PAIRS) {
    swapRange(state.positions, a, b, 3);
    swapRange(state.orientations, a, b, 4);
    swapRange(state.pc, a, b, 1);
    swapRange(state.qc, a, b, 1);
  }
}
