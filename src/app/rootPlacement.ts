import { BONE_COUNT, BONE_INDEX, REST_OFFSETS, REST_ROOT_POSITION } from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';

/** Time constant of the horizontal centring, seconds. */
export const HORIZONTAL_TIME_CONSTANT_S = 1.5;
/** Time constant with which the floor estimate rises (a jump, a step up), seconds. */
export const FLOOR_RISE_TIME_CONSTANT_S = 1.0;

/** Joints that touch the floor when standing: ankles and balls of the feet. */
const CONTACT_BONES: readonly number[] = [BONE_INDEX.leftFoot, BONE_INDEX.leftToes, BONE_INDEX.rightFoot, BONE_INDEX.rightToes];

/** Height of each contact joint above the floor in the rest pose (feet flat at y = 0), metres. */
const CONTACT_REST_HEIGHT: Float64Array = (() => {
  const rotations = new Float64Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) rotations[b * 4 + 3] = 1;
  const positions = new Float64Array(BONE_COUNT * 3);
  forwardKinematics(rotations, REST_ROOT_POSITION, REST_OFFSETS, positions, new Float64Array(BONE_COUNT * 4));
  return Float64Array.from(CONTACT_BONES, (bone) => positions[bone * 3 + 1]);
})();

/**
 * Where the avatar stands on screen. The worker's root is where the person is in the sensor's
 * room (canonical metres, floor wherever the sensor's height puts it); the avatar should stay in
 * the middle of the frame with its feet on the ground plane y = 0:
 *
 * - Horizontal: the root minus a smoothed root (exponential, HORIZONTAL_TIME_CONSTANT_S), so a
 *   step to the side shows as a step and the avatar then drifts back to the centre.
 * - Vertical: the floor is the lowest foot contact of the pose (ankles and balls of the feet,
 *   each less its rest height) by forward kinematics on the canonical skeleton. The estimate
 *   follows a foot down at once (feet never sink into the ground) and rises slowly
 *   (FLOOR_RISE_TIME_CONSTANT_S), so a jump lifts the avatar off the ground.
 *
 * update() allocates nothing. Layouts: root [3] metres, rotations [B×4] x,y,z,w.
 */
export class RootPlacement {
  /** [3] what update() subtracted from the root: smoothed x, floor y, smoothed z (metres). */
  readonly offset = new Float64Array(3);
  /** [B×3] canonical joint positions of the last pose before the offset, metres. */
  readonly positions = new Float64Array(BONE_COUNT * 3);
  /** [B×4] canonical world rotations of the last pose. */
  readonly worldRotations = new Float64Array(BONE_COUNT * 4);
  private started = false;

  /** Starts again from the next pose (a new person or connection). */
  reset(): void {
    this.started = false;
  }

  /**
   * Places one displayed pose.
   *
   * @param root [3] canonical root from the worker, metres.
   * @param rotations [B×4] canonical local rotations.
   * @param dtSeconds time since the previous update.
   * @param outRoot [3] the root to give the avatar. May alias nothing else.
   * @param centre [x, z] to centre on instead of the person's own smoothed position (several
   *   people share one centre, so they stand where the sensor sees them); the smoothing goes
   *   on from it once it is no longer given.
   */
  update(root: ArrayLike<number>, rotations: ArrayLike<number>, dtSeconds: number, outRoot: Float32Array, centre?: ArrayLike<number>): void {
    forwardKinematics(rotations, root, REST_OFFSETS, this.positions, this.worldRotations);
    let contact = Number.POSITIVE_INFINITY;
    for (let i = 0; i < CONTACT_BONES.length; i++) {
      const height = this.positions[CONTACT_BONES[i] * 3 + 1] - CONTACT_REST_HEIGHT[i];
      if (height < contact) contact = height;
    }
    const offset = this.offset;
    if (!this.started) {
      offset[0] = root[0];
      offset[1] = contact;
      offset[2] = root[2];
      this.started = true;
    } else if (dtSeconds > 0) {
      const dt = Math.min(dtSeconds, 1);
      const horizontal = 1 - Math.exp(-dt / HORIZONTAL_TIME_CONSTANT_S);
      offset[0] += (root[0] - offset[0]) * horizontal;
      offset[2] += (root[2] - offset[2]) * horizontal;
      offset[1] = contact < offset[1] ? contact : offset[1] + (contact - offset[1]) * (1 - Math.exp(-dt / FLOOR_RISE_TIME_CONSTANT_S));
    }
    if (centre !== undefined) {
      offset[0] = centre[0];
      offset[2] = centre[1];
    }
    outRoot[0] = root[0] - offset[0];
    outRoot[1] = root[1] - offset[1];
    outRoot[2] = root[2] - offset[2];
  }
}
