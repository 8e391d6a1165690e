import { SENSOR_INDEX } from '../../skeleton/sensorJoints';

/**
 * A point that moves with the body, robust to a few wrong joints: the component-wise median of
 * the core joints (torso, neck, shoulders, hips). A joint's position minus this centre is its
 * place relative to the body, so walking or a whole-body hop is not a joint "jump", and one
 * jumping core joint does not move the reference.
 */
export const CORE_JOINTS: Int8Array = Int8Array.from([
  SENSOR_INDEX.torso,
  SENSOR_INDEX.neck,
  SENSOR_INDEX.leftShoulder,
  SENSOR_INDEX.rightShoulder,
  SENSOR_INDEX.leftHip,
  SENSOR_INDEX.rightHip,
]);

const values = new Float64Array(CORE_JOINTS.length);

/**
 * Writes the body centre (same units as the positions) into out[0..2] and returns the number of
 * core joints it is the median of (0: no core joint usable, out is unchanged). Allocates nothing.
 *
 * @param positions [15×3]; usable [15] 1 where a joint may be used
 */
export function bodyCentre(positions: ArrayLike<number>, usable: ArrayLike<number>, out: Float64Array | Float32Array): number {
  let n = 0;
  for (let axis = 0; axis < 3; axis++) {
    n = 0;
    for (let k = 0; k < CORE_JOINTS.length; k++) {
      const j = CORE_JOINTS[k];
      if (usable[j] !== 1) continue;
      values[n++] = positions[j * 3 + axis];
    }
    if (n > 0) out[axis] = median(values, n);
  }
  return n;
}

/** Median of values[0..n) (sorted in place: an insertion sort, n ≤ 6); 0 for n = 0. */
export function median(list: Float64Array, n: number): number {
  if (n === 0) return 0;
  for (let i = 1; i < n; i++) {
    const value = list[i];
    let k = i - 1;
    while (k >= 0 && list[k] > value) {
      list[k + 1] = list[k];
      k--;
    }
    list[k + 1] = value;
  }
  return n % 2 === 1 ? list[(n - 1) >> 1] : (list[n / 2 - 1] + list[n / 2]) / 2;
}
