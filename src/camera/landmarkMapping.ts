import type { RecordedJoint, RecordedUser } from '../recording/recordingTypes';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT, type SensorJointName } from '../skeleton/sensorJoints';

/**
 * MediaPipe Pose (BlazePose, 33 landmarks) → the 15 sensor joints, in sensor space
 * (docs/sensor-profiles.md, "MediaPipe"). Pure: no DOM, no library.
 *
 * - Positions come from the world landmarks (metres, origin between the hips, x to the image's
 *   right, y down, z towards the camera negative): y is flipped, metres become millimetres, and
 *   the body is placed at the distance the camera model estimates (estimateDistance), so it
 *   stands at a plausible place in front of the sensor (x right as the camera sees, y up,
 *   z away from the camera).
 * - Joints, as the simulator's webcam profile defines them: head = mid-ears, neck =
 *   mid-shoulders, hands = wrists, torso = halfway between mid-shoulders and mid-hips, feet =
 *   ankles; the person's own left and right (MediaPipe's LEFT_* landmarks are the person's left).
 * - Confidence from visibility, with hysteresis (VisibilityHysteresis): visible 1, doubtful
 *   0.5, unseen 0. No orientations: qc = 0 and the identity quaternion.
 */

/** One landmark as MediaPipe gives it. */
export interface PoseLandmark {
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly visibility?: number;
}

/** BlazePose landmark indices used here. */
export const LANDMARK = Object.freeze({
  nose: 0,
  leftEar: 7,
  rightEar: 8,
  leftShoulder: 11,
  rightShoulder: 12,
  leftElbow: 13,
  rightElbow: 14,
  leftWrist: 15,
  rightWrist: 16,
  leftHip: 23,
  rightHip: 24,
  leftKnee: 25,
  rightKnee: 26,
  leftAnkle: 27,
  rightAnkle: 28,
});
export const LANDMARK_COUNT = 33;

/** Which landmarks make each sensor joint (their mean; torso is the mean of mid-shoulders and mid-hips, i.e. of all four). */
export const JOINT_LANDMARKS: Readonly<Record<SensorJointName, readonly number[]>> = Object.freeze({
  head: [LANDMARK.leftEar, LANDMARK.rightEar],
  neck: [LANDMARK.leftShoulder, LANDMARK.rightShoulder],
  leftShoulder: [LANDMARK.leftShoulder],
  rightShoulder: [LANDMARK.rightShoulder],
  leftElbow: [LANDMARK.leftElbow],
  rightElbow: [LANDMARK.rightElbow],
  leftHand: [LANDMARK.leftWrist],
  rightHand: [LANDMARK.rightWrist],
  torso: [LANDMARK.leftShoulder, LANDMARK.rightShoulder, LANDMARK.leftHip, LANDMARK.rightHip],
  leftHip: [LANDMARK.leftHip],
  rightHip: [LANDMARK.rightHip],
  leftKnee: [LANDMARK.leftKnee],
  rightKnee: [LANDMARK.rightKnee],
  leftFoot: [LANDMARK.leftAnkle],
  rightFoot: [LANDMARK.rightAnkle],
});

/** The camera, for placing the body: its horizontal field of view and the image's aspect (width / height). */
export interface CameraModel {
  readonly horizontalFovDegrees: number;
  readonly aspect: number;
}

/** A laptop webcam's horizontal field of view (most are 60–78°); `?fov=` changes it. */
export const DEFAULT_HORIZONTAL_FOV_DEGREES = 65;
/** Distance used before any estimate (and when nothing can be measured), mm. */
export const DEFAULT_DISTANCE_MM = 1800;
/** Estimates outside this range are clamped, mm: nobody sits closer than 0.4 m or stands beyond 6 m. */
export const DISTANCE_RANGE_MM: readonly [number, number] = [400, 6000];
/** Visibility a landmark needs to count for the distance estimate. */
const MEASURE_VISIBILITY = 0.5;

/** Landmark pairs whose length in the image against their length in the world gives the distance: shoulders, trunk sides, upper arms, ears. */
const MEASURED_PAIRS: readonly (readonly [number, number])[] = [
  [LANDMARK.leftShoulder, LANDMARK.rightShoulder],
  [LANDMARK.leftShoulder, LANDMARK.leftHip],
  [LANDMARK.rightShoulder, LANDMARK.rightHip],
  [LANDMARK.leftHip, LANDMARK.rightHip],
  [LANDMARK.leftShoulder, LANDMARK.leftElbow],
  [LANDMARK.rightShoulder, LANDMARK.rightElbow],
  [LANDMARK.leftEar, LANDMARK.rightEar],
];

/** Tangent of half the vertical field of view. */
function tanHalfVertical(camera: CameraModel): number {
  const tanHalfH = Math.tan((camera.horizontalFovDegrees * Math.PI) / 360);
  return tanHalfH / camera.aspect;
}

/** An image landmark (normalised 0–1) on the plane one unit in front of the camera: [x right, y down]. */
function imagePlane(landmark: PoseLandmark, camera: CameraModel): [number, number] {
  const tanHalfV = tanHalfVertical(camera);
  return [(landmark.x - 0.5) * 2 * tanHalfV * camera.aspect, (landmark.y - 0.5) * 2 * tanHalfV];
}

const visible = (landmark: PoseLandmark | undefined): boolean => landmark !== undefined && seenVisibility(landmark) >= MEASURE_VISIBILITY;

/**
 * Distance from the camera to the body, mm: a length between two landmarks seen at distance d
 * spans length / d on the plane one unit in front of the camera, so d = Σ world lengths / Σ
 * image lengths over the visible pairs (both measured across the image, depth left out). Null
 * when no pair is visible.
 */
export function estimateDistance(image: readonly PoseLandmark[], world: readonly PoseLandmark[], camera: CameraModel): number | null {
  let worldSum = 0;
  let imageSum = 0;
  for (const [a, b] of MEASURED_PAIRS) {
    if (!visible(image[a]) || !visible(image[b]) || world[a] === undefined || world[b] === undefined) continue;
    const [ax, ay] = imagePlane(image[a], camera);
    const [bx, by] = imagePlane(image[b], camera);
    worldSum += Math.hypot(world[a].x - world[b].x, world[a].y - world[b].y);
    imageSum += Math.hypot(ax - bx, ay - by);
  }
  if (imageSum <= 1e-6 || worldSum <= 0) return null;
  const mm = (worldSum / imageSum) * 1000;
  return Math.min(DISTANCE_RANGE_MM[1], Math.max(DISTANCE_RANGE_MM[0], mm));
}

/**
 * Thresholds of the visibility hysteresis: a joint becomes visible at ≥ 0.5 (MediaPipe's own
 * default for drawing a landmark) and stays so down to 0.4; it is unseen below 0.2 until it
 * climbs back over 0.3. On the shared clips a wrist the camera shows scores 0.55–0.8 and one
 * hidden by the body 0.1–0.3.
 */
export const VISIBILITY_THRESHOLDS = Object.freeze({ visibleEnter: 0.5, visibleLeave: 0.4, unseenEnter: 0.2, unseenLeave: 0.3 });
/**
 * How far outside the image (normalised units) a landmark may lie and still count as seen:
 * MediaPipe extrapolates joints beyond the frame (a desk framing's elbows and hands below it)
 * and can give them visibility 0.5–0.8; they are guesses, so they count as unseen.
 */
export const IMAGE_MARGIN = 0.02;

/** The visibility of an image landmark, 0 when it lies outside the image. */
export function seenVisibility(landmark: PoseLandmark): number {
  const inside = landmark.x >= -IMAGE_MARGIN && landmark.x <= 1 + IMAGE_MARGIN && landmark.y >= -IMAGE_MARGIN && landmark.y <= 1 + IMAGE_MARGIN;
  return inside ? (landmark.visibility ?? 1) : 0;
}

/** Per joint: visibility → confidence 1 (visible), 0.5 (doubtful) or 0 (unseen), with hysteresis so a joint near a threshold does not flicker. */
export class VisibilityHysteresis {
  private readonly level = new Float32Array(SENSOR_JOINT_COUNT).fill(0);

  /** The confidence of joint j for a new visibility in [0, 1]. */
  update(joint: number, visibility: number): number {
    const t = VISIBILITY_THRESHOLDS;
    const current = this.level[joint];
    let next = current;
    if (current === 1) next = visibility < t.unseenEnter ? 0 : visibility < t.visibleLeave ? 0.5 : 1;
    else if (current === 0) next = visibility >= t.visibleEnter ? 1 : visibility >= t.unseenLeave ? 0.5 : 0;
    else next = visibility >= t.visibleEnter ? 1 : visibility < t.unseenEnter ? 0 : 0.5;
    this.level[joint] = next;
    return next;
  }

  reset(): void {
    this.level.fill(0);
  }
}

/** Time constant of the distance smoothing, seconds: the estimate moves with each frame's noise otherwise. */
export const DISTANCE_TIME_CONSTANT_S = 0.5;

/**
 * Turns each MediaPipe result into a recorded user (id 1), keeping the state that spans frames:
 * the visibility hysteresis and the smoothed distance.
 */
export class LandmarkMapper {
  private readonly hysteresis = new VisibilityHysteresis();
  private distance = Number.NaN;
  private lastT = Number.NaN;
  camera: CameraModel;

  constructor(camera: CameraModel) {
    this.camera = camera;
  }

  /** The smoothed camera distance, mm (NaN before the first person). */
  get distanceMm(): number {
    return this.distance;
  }

  /**
   * One result at time t (ms): the user, or null when no person was found (landmarks missing).
   *
   * @param image image landmarks (normalised, poseLandmarks)
   * @param world world landmarks (metres, poseWorldLandmarks)
   */
  map(image: readonly PoseLandmark[] | undefined, world: readonly PoseLandmark[] | undefined, t: number): RecordedUser | null {
    if (image === undefined || world === undefined || image.length < LANDMARK_COUNT || world.length < LANDMARK_COUNT) return null;
    const measured = estimateDistance(image, world, this.camera);
    const dt = Number.isNaN(this.lastT) ? Number.POSITIVE_INFINITY : Math.max(0, t - this.lastT) / 1000;
    this.lastT = t;
    if (measured !== null) {
      if (Number.isNaN(this.distance) || !Number.isFinite(dt)) this.distance = measured;
      else this.distance += (measured - this.distance) * (1 - Math.exp(-dt / DISTANCE_TIME_CONSTANT_S));
    }
    const distance = Number.isNaN(this.distance) ? DEFAULT_DISTANCE_MM : this.distance;
    return { id: 1, state: 'tracked', joints: mapLandmarks(image, world, this.camera, distance, this.hysteresis) };
  }

  /** Forgets the person (the camera or video changed). */
  reset(): void {
    this.hysteresis.reset();
    this.distance = Number.NaN;
    this.lastT = Number.NaN;
  }
}

/**
 * The 15 joints of one result at a known camera distance (mm). The body's anchor is the
 * mid-shoulders: its image position and the distance give where it is; every joint is then
 * the anchor plus its world offset from the anchor's world position.
 */
export function mapLandmarks(image: readonly PoseLandmark[], world: readonly PoseLandmark[], camera: CameraModel, distanceMm: number, hysteresis: VisibilityHysteresis): RecordedJoint[] {
  const anchorImage: PoseLandmark = mean(image, JOINT_LANDMARKS.neck);
  const anchorWorld: PoseLandmark = mean(world, JOINT_LANDMARKS.neck);
  const [px, py] = imagePlane(anchorImage, camera);
  const anchor = [px * distanceMm, -py * distanceMm, distanceMm];
  const joints: RecordedJoint[] = new Array<RecordedJoint>(SENSOR_JOINT_COUNT).fill(null);
  for (const [name, indices] of Object.entries(JOINT_LANDMARKS) as [SensorJointName, readonly number[]][]) {
    const j = SENSOR_INDEX[name];
    const at = mean(world, indices);
    let visibility = 1;
    for (const index of indices) visibility = Math.min(visibility, seenVisibility(image[index]));
    const pc = hysteresis.update(j, visibility);
    joints[j] = [anchor[0] + (at.x - anchorWorld.x) * 1000, anchor[1] - (at.y - anchorWorld.y) * 1000, anchor[2] + (at.z - anchorWorld.z) * 1000, pc, 0, 0, 0, 1, 0];
  }
  return joints;
}

function mean(landmarks: readonly PoseLandmark[], indices: readonly number[]): PoseLandmark {
  let x = 0;
  let y = 0;
  let z = 0;
  for (const index of indices) {
    x += landmarks[index].x;
    y += landmarks[index].y;
    z += landmarks[index].z;
  }
  const n = indices.length;
  return { x: x / n, y: y / n, z: z / n };
}
