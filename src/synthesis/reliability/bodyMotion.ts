import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import { medianInPlace } from '../../math/statistics';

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
    if (n > 0) out[axis] = medianInPlace(values, n);
  }
  return n;
}

