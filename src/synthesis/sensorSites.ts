import { Quaternion, Vector3 } from 'three';
import { BONE_INDEX } from '../skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT, SENSOR_JOINTS } from '../skeleton/sensorJoints';
import { SOURCE_SENSOR } from './boneSource';

/**
 * Where this tracker puts its joints on this person, learned online.
 *
 * The output skeleton puts each of the 15 sensor joints at a fixed site of the canonical
 * skeleton (NiTE2's: skeleton/sensorMapping.ts), with bone lengths from a few pooled joint
 * distances (bodyProportions.ts). Other trackers put their joints elsewhere (Kinect v1's neck at
 * the shoulder centre and its torso low on the spine, Azure's neck halfway up the neck, MediaPipe's
 * hand at the wrist: docs/sensor-profiles.md), people's left and right limbs differ, and a bone
 * aimed at a sensed joint reaches it only if its length is exactly the sensed distance. So the
 * reliable joints of the output sat 10–30 mm from where the smoothed sensor put them on clean
 * held-out recordings (docs/evaluation.md, "Sensor sites").
 *
 * Per joint a correction δ (metres) is kept in the frame of the bone that carries the joint
 * (SITE_FRAME_BONE: the bone ending at it, the head's own for the head), and the predicted
 * joint is the canonical site plus R·δ. After each frame, every joint that was reliable and
 * whose frame bone came from the sensor adds its residual (smoothed sensed − predicted) in that
 * frame:
 *   - warm-up: the mean of the first WARM_UP_SAMPLES residuals;
 *   - then an EMA of weight RATE per frame;
 *   - a residual further than GATE from the estimate is ignored (a failure the cues missed must
 *     not move the site), and after RESTART_AFTER such residuals in a row the joint warms up again;
 *   - |δ| never exceeds MAX_OFFSET.
 * Joints that are never reliable (the legs in privacy mode) keep the canonical site. The residual
 * is measured against the pose the synthesis itself built, so it is causal: a frame uses the
 * sites learned up to the frame before. Allocates nothing per frame.
 */
export const WARM_UP_SAMPLES = 30;
/** EMA weight of one residual after the warm-up (≈ 1.7 s at 30 fps). */
export const RATE = 0.02;
/** A residual further than this from the current estimate is not used, metres. */
export const GATE = 0.08;
/** Consecutive gated residuals after which the joint's site is learned again, frames. */
export const RESTART_AFTER = 60;
/** Largest correction, metres: a tracker's site differs from NiTE2's by at most ~10 cm (Kinect v1's torso). */
export const MAX_OFFSET = 0.15;

const B = BONE_INDEX;
/** Per sensor joint: the bone in whose frame its correction is kept. */
export const SITE_FRAME_BONE: Int8Array = Int8Array.from(SENSOR_JOINTS, (name) => {
  switch (name) {
    case 'head':
      return B.head;
    case 'neck':
      return B.upperChest;
    case 'torso':
      return B.spine;
    case 'leftShoulder':
      return B.leftShoulder;
    case 'rightShoulder':
      return B.rightShoulder;
    case 'leftElbow':
      return B.leftUpperArm;
    case 'rightElbow':
      return B.rightUpperArm;
    case 'leftHand':
      return B.leftLowerArm;
    case 'rightHand':
      return B.rightLowerArm;
    case 'leftHip':
    case 'rightHip':
      return B.hips;
    case 'leftKnee':
      return B.leftUpperLeg;
    case 'rightKnee':
      return B.rightUpperLeg;
    case 'leftFoot':
      return B.leftLowerLeg;
    case 'rightFoot':
      return B.rightLowerLeg;
  }
});

const frameRotation = new Quaternion();
const vector = new Vector3();

export class SensorSites {
  /** [15×3] correction per joint, metres, in its SITE_FRAME_BONE's frame. */
  readonly offsets = new Float64Array(SENSOR_JOINT_COUNT * 3);
  /** [15] residuals taken per joint since its (re)start. */
  readonly samples = new Int32Array(SENSOR_JOINT_COUNT);
  private readonly rejections = new Int32Array(SENSOR_JOINT_COUNT);

  reset(): void {
    this.offsets.fill(0);
    this.samples.fill(0);
    this.rejections.fill(0);
  }

  /** Adds each joint's correction to `joints` ([15×3] canonical metres), turned by its frame bone in `world` ([B×4]). */
  apply(world: ArrayLike<number>, joints: Float32Array | Float64Array): void {
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (this.samples[j] === 0) continue;
      rotationOf(world, SITE_FRAME_BONE[j]);
      vector.set(this.offsets[j * 3], this.offsets[j * 3 + 1], this.offsets[j * 3 + 2]).applyQuaternion(frameRotation);
      joints[j * 3] += vector.x;
      joints[j * 3 + 1] += vector.y;
      joints[j * 3 + 2] += vector.z;
    }
  }

  /**
   * Learns from one frame: `predicted` [15×3] the output's joints (apply() included), `sensed`
   * [15×3] where the smoothed sensor put them (canonical metres), `reliable` [15], `boneSource`
   * [B] and `world` [B×4] of the output pose.
   */
  learn(predicted: ArrayLike<number>, sensed: ArrayLike<number>, reliable: Uint8Array, boneSource: Uint8Array, world: ArrayLike<number>): void {
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const bone = SITE_FRAME_BONE[j];
      if (reliable[j] !== 1 || boneSource[bone] !== SOURCE_SENSOR) continue;
      const rx = sensed[j * 3] - predicted[j * 3];
      const ry = sensed[j * 3 + 1] - predicted[j * 3 + 1];
      const rz = sensed[j * 3 + 2] - predicted[j * 3 + 2];
      if (!Number.isFinite(rx + ry + rz)) continue;
      const warm = this.samples[j] >= WARM_UP_SAMPLES;
      if (warm && Math.hypot(rx, ry, rz) > GATE) {
        if (++this.rejections[j] >= RESTART_AFTER) {
          this.samples[j] = 0;
          this.rejections[j] = 0;
          for (let c = 0; c < 3; c++) this.offsets[j * 3 + c] = 0;
        }
        continue;
      }
      this.rejections[j] = 0;
      // The residual in the frame bone's frame; the estimate moves by a share of it.
      rotationOf(world, bone).invert();
      vector.set(rx, ry, rz).applyQuaternion(frameRotation);
      const weight = warm ? RATE : 1 / (this.samples[j] + 1);
      let x = this.offsets[j * 3] + vector.x * weight;
      let y = this.offsets[j * 3 + 1] + vector.y * weight;
      let z = this.offsets[j * 3 + 2] + vector.z * weight;
      const length = Math.hypot(x, y, z);
      if (length > MAX_OFFSET) {
        const shrink = MAX_OFFSET / length;
        x *= shrink;
        y *= shrink;
        z *= shrink;
      }
      this.offsets[j * 3] = x;
      this.offsets[j * 3 + 1] = y;
      this.offsets[j * 3 + 2] = z;
      this.samples[j]++;
    }
  }
}

function rotationOf(world: ArrayLike<number>, bone: number): Quaternion {
  return frameRotation.set(world[bone * 4], world[bone * 4 + 1], world[bone * 4 + 2], world[bone * 4 + 3]);
}
