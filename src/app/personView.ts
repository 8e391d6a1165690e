import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { PersonPose, PoseMessage } from '../worker/messages';
import { PoseInterpolator } from './poseInterpolator';
import { RootPlacement } from './rootPlacement';

/** A person missing from the worker's poses this long (ms) fades out; one that comes back first stays. */
export const LEAVE_AFTER_MS = 500;
/** Time an avatar takes to fade in or out, seconds. */
export const FADE_SECONDS = 0.4;

/**
 * What came with a person's newest worker pose besides the pose itself, copied into
 * preallocated arrays (the message's own buffers are left to the garbage collector).
 */
export class PoseDetails {
  t = 0;
  segment = -1;
  /** performance.now() when the sensor frame reached the main thread. */
  receivedAt = 0;
  /** The bridge's Date.now() when it sent the frame; NaN when unknown. */
  sentAt = Number.NaN;
  /** performance.now() when the pose reached the main thread. */
  arrivedAt = 0;
  readonly boneSource = new Uint8Array(BONE_COUNT);
  readonly jointReliable = new Uint8Array(SENSOR_JOINT_COUNT);
  /** [15×3] mm, sensor space, NaN for joints not received. */
  readonly sensorPositions = new Float32Array(SENSOR_JOINT_COUNT * 3);
}

/**
 * One person on screen: their poses (interpolated to the display's rate), where their avatar
 * stands (RootPlacement), and how visible it is (fading in when they appear, out when the
 * worker's poses stop including them). `slot` (0–5) picks the avatar instance and its tint;
 * it is the lowest free one when the person appears. Allocates nothing per pose or frame.
 */
export class PersonView {
  /** The person (PersonPose.person): what the view follows. */
  readonly person: number;
  /** The sensor's id for them, from their newest pose (it can change when the sensor exchanges two ids). */
  userId: number;
  readonly slot: number;
  readonly details = new PoseDetails();
  /** [3] the root given to the avatar on the last posed frame (after placement), canonical metres. */
  readonly displayedRoot = new Float32Array(3);
  /** [B×4] the rotations given to the avatar on the last posed frame. */
  readonly displayedRotations = new Float32Array(BONE_COUNT * 4);
  /** Sensor time (ms) of the newest pose when the last posed frame was drawn. */
  displayedT = Number.NaN;
  /** performance.now() of the last posed frame. */
  displayedAt = Number.NaN;
  readonly placement = new RootPlacement();
  /** [3] the root sampled for the last frame, before placement (canonical metres). */
  readonly sampledRoot = new Float32Array(3);
  /** 0 (invisible) to 1; rises while present, falls once leaving. */
  opacity = 0;
  /** performance.now() of the first pose message without this person, or NaN while present. */
  private missingSince = Number.NaN;
  private readonly interpolator = new PoseInterpolator();
  private lastShownAt: number | null = null;

  constructor(person: number, userId: number, slot: number) {
    this.person = person;
    this.userId = userId;
    this.slot = slot;
  }

  /** True while the person is in the worker's poses (or left less than LEAVE_AFTER_MS ago). */
  present(now: number): boolean {
    return Number.isNaN(this.missingSince) || now - this.missingSince < LEAVE_AFTER_MS;
  }

  /** True once faded out after leaving: the view can go. */
  gone(now: number): boolean {
    return !this.present(now) && this.opacity <= 0;
  }

  /** A worker pose of this person. */
  accept(pose: PersonPose, message: PoseMessage, arrivedAt: number): void {
    this.missingSince = Number.NaN;
    this.userId = pose.userId;
    this.interpolator.push(pose.rootPosition, pose.rotations, message.t, arrivedAt);
    const details = this.details;
    details.t = message.t;
    details.segment = pose.segment;
    details.receivedAt = message.receivedAt;
    details.sentAt = message.sentAt ?? Number.NaN;
    details.arrivedAt = arrivedAt;
    details.boneSource.set(pose.boneSource.subarray(0, BONE_COUNT));
    details.jointReliable.set(pose.jointReliable.subarray(0, SENSOR_JOINT_COUNT));
    details.sensorPositions.set(pose.sensorPositions.subarray(0, SENSOR_JOINT_COUNT * 3));
  }

  /** A worker pose message without this person. */
  missing(arrivedAt: number): void {
    if (Number.isNaN(this.missingSince)) this.missingSince = arrivedAt;
  }

  /** Moves the opacity towards 1 while present, towards 0 once leaving. */
  fade(now: number, dtSeconds: number): void {
    const step = dtSeconds / FADE_SECONDS;
    this.opacity = this.present(now) ? Math.min(1, this.opacity + step) : Math.max(0, this.opacity - step);
  }

  /** Starts the fade-in over (the avatar instance for this slot was just replaced). */
  restartFade(): void {
    this.opacity = 0;
  }

  /**
   * Samples the pose for `now` and places it (centred on `centre` [x, z] when given, else on the
   * person's own smoothed position; feet on the floor) into displayedRoot / displayedRotations.
   *
   * @returns false before the first pose.
   */
  sample(now: number, centre?: ArrayLike<number>): boolean {
    if (!this.interpolator.sample(now, this.sampledRoot, this.displayedRotations)) return false;
    const dt = this.lastShownAt === null ? 0 : Math.max(0, now - this.lastShownAt) / 1000;
    this.lastShownAt = now;
    this.placement.update(this.sampledRoot, this.displayedRotations, dt, this.displayedRoot, centre);
    this.displayedT = this.details.t;
    this.displayedAt = now;
    return true;
  }

  /** Forgets poses and placement (a new connection: the person may stand elsewhere). */
  reset(): void {
    this.interpolator.reset();
    this.placement.reset();
    this.lastShownAt = null;
  }
}
