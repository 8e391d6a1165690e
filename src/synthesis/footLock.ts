import { Quaternion, Vector3 } from 'three';
import { BONE_COUNT, BONE_INDEX, BONE_PARENT } from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';
import { solveTwoBoneIk } from './twoBoneIk';

/** A locked foot further than this from its lock point is released, metres. */
export const UNLOCK_RADIUS = 0.25;
/** Time for a lock to blend in or out, seconds. */
export const LOCK_BLEND = 0.15;

const LEGS = [
  { bit: 1, upper: BONE_INDEX.leftUpperLeg, lower: BONE_INDEX.leftLowerLeg, foot: BONE_INDEX.leftFoot },
  { bit: 2, upper: BONE_INDEX.rightUpperLeg, lower: BONE_INDEX.rightLowerLeg, foot: BONE_INDEX.rightFoot },
] as const;

const hip = new Vector3();
const knee = new Vector3();
const ankle = new Vector3();
const goal = new Vector3();
const upperCorrection = new Quaternion();
const lowerCorrection = new Quaternion();
const parentWorld = new Quaternion();
const upperWorld = new Quaternion();
const lowerWorld = new Quaternion();
const footWorld = new Quaternion();
const q = new Quaternion();
const segmentAnkle = new Vector3();
const chain = new Quaternion();
const local = new Quaternion();
const boneOffset = new Vector3();

/**
 * Where a leg's ankle is with the hips of `hipsSource` and the thigh and shin of `legSource`
 * (both local rotations [B×4]; the hips are the root, so their local rotation is their world
 * rotation), the hips joint at `rootPosition` and the bone `offsets` (metres). `upperBone`: the
 * leg's thigh (its shin and foot follow it in the bone order). Writes the ankle into `out`.
 */
export function legAnkle(hipsSource: ArrayLike<number>, legSource: ArrayLike<number>, rootPosition: ArrayLike<number>, offsets: ArrayLike<number>, upperBone: number, out: Vector3): Vector3 {
  const h = BONE_INDEX.hips * 4;
  chain.set(hipsSource[h], hipsSource[h + 1], hipsSource[h + 2], hipsSource[h + 3]);
  out.set(rootPosition[0], rootPosition[1], rootPosition[2]);
  // hips → hip joint → knee → ankle: each bone's offset turned by its parent's world rotation.
  for (let bone = upperBone; bone <= upperBone + 2; bone++) {
    out.add(boneOffset.set(offsets[bone * 3], offsets[bone * 3 + 1], offsets[bone * 3 + 2]).applyQuaternion(chain));
    if (bone < upperBone + 2) chain.multiply(local.set(legSource[bone * 4], legSource[bone * 4 + 1], legSource[bone * 4 + 2], legSource[bone * 4 + 3]));
  }
  return out;
}

/**
 * Foot contact + lock for legs that come from a segment: while the segment says a foot is
 * planted, its ankle stays where it was planted (two-bone IK on the leg), so the avatar's feet
 * do not slide when the body is moved under the sensed head and shoulders. Locks blend in and
 * out over LOCK_BLEND (smoothstep) and release past UNLOCK_RADIUS; a foot released that way is
 * not locked again until the segment lifts it, so an over-stretched leg slides back once instead
 * of stuttering between lock and release. The foot keeps its world orientation.
 *
 * The stretch is measured against where the segment's own leg puts the ankle, not the output's
 * leg: after a segment switch the output is inertialized from the pose drawn last, locked legs
 * included, so the output's ankle carries the lock with it. Measured against it, a lock never
 * saw its stretch grow and never let go while the body was moved on (in privacy mode the root
 * follows the sensed neck), and the legs tilted 15°–25° further than the segment's, the whole
 * body leaning about the planted feet.
 */
export class FootLock {
  private readonly locked = new Uint8Array(2);
  private readonly weight = new Float32Array(2);
  /** 1 after a release past UNLOCK_RADIUS, until the segment lifts the foot. */
  private readonly waitForLift = new Uint8Array(2);
  private readonly lockPosition = new Float32Array(6);
  /** Where each ankle was drawn last (after IK), metres. */
  private readonly drawn = new Float32Array(6);
  private readonly world = new Float32Array(BONE_COUNT * 4);

  reset(): void {
    this.locked.fill(0);
    this.waitForLift.fill(0);
    this.weight.fill(0);
  }

  /** True while foot `index` (0 left, 1 right) is locked. */
  isLocked(index: number): boolean {
    return this.locked[index] === 1;
  }

  /**
   * Adjusts `rotations` (local, [B×4]) in place and recomputes `positions` ([B×3] world,
   * metres) for the legs whose thigh is not sensed. `segmentRotations` ([B×4] local): the legs as
   * the segment plays them, before inertialization; the lock's stretch is measured against the
   * ankle they put under the output's hips (default: `rotations` themselves).
   */
  apply(contacts: number, sensed: Uint8Array, rotations: Float32Array, rootPosition: Float32Array, offsets: Float32Array, dt: number, positions: Float32Array, segmentRotations: ArrayLike<number> = rotations): void {
    let changed = false;
    forwardKinematics(rotations, rootPosition, offsets, positions, this.world);
    for (let i = 0; i < 2; i++) {
      const leg = LEGS[i];
      if (sensed[leg.upper]) {
        this.locked[i] = 0;
        this.weight[i] = 0;
        continue;
      }
      ankle.fromArray(positions as unknown as number[], leg.foot * 3);
      const planted = (contacts & leg.bit) !== 0;
      if (!planted) this.waitForLift[i] = 0;
      if (planted && !this.locked[i] && !this.waitForLift[i]) {
        // Plant the foot where it is drawn: while a released lock still blends out that is
        // between the old lock point and the segment's foot, not the segment's foot itself.
        this.locked[i] = 1;
        if (this.weight[i] > 0) for (let c = 0; c < 3; c++) this.lockPosition[i * 3 + c] = this.drawn[i * 3 + c];
        else ankle.toArray(this.lockPosition as unknown as number[], i * 3);
      }
      goal.fromArray(this.lockPosition as unknown as number[], i * 3);
      legAnkle(rotations, segmentRotations, rootPosition, offsets, leg.upper, segmentAnkle);
      if (this.locked[i] && (!planted || segmentAnkle.distanceTo(goal) > UNLOCK_RADIUS)) {
        this.locked[i] = 0;
        if (planted) this.waitForLift[i] = 1;
      }
      const step = dt / LOCK_BLEND;
      this.weight[i] = this.locked[i] ? Math.min(1, this.weight[i] + step) : Math.max(0, this.weight[i] - step);
      if (this.weight[i] <= 0) {
        ankle.toArray(this.drawn as unknown as number[], i * 3);
        continue;
      }
      // Smoothstep of the ramp: the drawn foot's velocity has no step where a blend starts or ends.
      const w = this.weight[i];
      goal.lerp(ankle, 1 - w * w * (3 - 2 * w));
      hip.fromArray(positions as unknown as number[], leg.upper * 3);
      knee.fromArray(positions as unknown as number[], leg.lower * 3);
      solveTwoBoneIk(hip, knee, ankle, goal, upperCorrection, lowerCorrection);
      goal.toArray(this.drawn as unknown as number[], i * 3);
      // New world rotations → locals; the foot keeps its world orientation.
      parentWorld.fromArray(this.world as unknown as number[], BONE_PARENT[leg.upper] * 4);
      upperWorld.fromArray(this.world as unknown as number[], leg.upper * 4).premultiply(upperCorrection);
      lowerWorld.fromArray(this.world as unknown as number[], leg.lower * 4).premultiply(lowerCorrection);
      footWorld.fromArray(this.world as unknown as number[], leg.foot * 4);
      q.copy(parentWorld).invert().multiply(upperWorld).normalize().toArray(rotations as unknown as number[], leg.upper * 4);
      q.copy(upperWorld).invert().multiply(lowerWorld).normalize().toArray(rotations as unknown as number[], leg.lower * 4);
      q.copy(lowerWorld).invert().multiply(footWorld).normalize().toArray(rotations as unknown as number[], leg.foot * 4);
      changed = true;
    }
    if (changed) forwardKinematics(rotations, rootPosition, offsets, positions, this.world);
  }
}
