import type { Avatar } from '../render/loadAvatar';
import { CANONICAL_HIPS_HEIGHT } from '../render/retarget';
import type { AvatarScene } from '../render/scene';
import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { PoseMessage } from '../worker/messages';
import type { FrameStats } from './frameStats';
import { markMilestone } from './milestones';
import { FIRST_POSE_GRACE_MS } from './startupTiming';
import type { LegendPrivacy, OverlayLegend } from './overlayLegend';
import { PoseInterpolator } from './poseInterpolator';
import { RootPlacement } from './rootPlacement';
import type { SkeletonOverlay } from './skeletonOverlay';

/**
 * What came with the newest worker pose besides the pose itself, copied into preallocated
 * arrays (the message's own buffers are left to the garbage collector).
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

/** Where the avatar comes from each frame (AvatarSlot). */
export interface AvatarSource {
  readonly current: Avatar | null;
}

/** The privacy in effect, read per overlay frame (PrivacyMode fits). */
export interface PrivacySource {
  /** Privacy is asked for on this page or applied by the bridge. */
  readonly effective: boolean;
  /** The room's privacy from the bridge, or null when not connected. */
  readonly bridge: boolean | null;
}

const NO_PRIVACY: PrivacySource = { effective: false, bridge: null };

/**
 * The requestAnimationFrame loop. A worker pose is applied to the avatar the moment it arrives
 * (placed: centred, feet on the floor); every display frame then samples the interpolator
 * (which carries the newest pose's motion on at 60 Hz), applies that, updates the overlay and
 * renders. Before the first pose it draws nothing (FIRST_POSE_GRACE_MS) except, once, a hidden
 * warm-up that compiles the scene's shaders. Frame and pose callbacks allocate nothing.
 */
export class RenderLoop {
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
  private readonly interpolator = new PoseInterpolator();
  private readonly sampledRoot = new Float32Array(3);
  private readonly scene: AvatarScene;
  private readonly avatars: AvatarSource;
  private readonly overlay: SkeletonOverlay;
  private readonly legend: OverlayLegend;
  private readonly stats: FrameStats;
  private readonly privacy: PrivacySource;
  private overlayVisible = false;
  private mirror = false;
  private overlayScale = 1;
  private handle: number | null = null;
  private lastFrameAt: number | null = null;
  /** performance.now() of the last placement update (a pose arrival or a frame). */
  private lastShownAt: number | null = null;
  private startedAt = 0;
  /** The avatar whose shaders the hidden warm-up compiled. */
  private warmedUp: Avatar | null = null;
  private readonly tick = (): void => this.frame();

  constructor(scene: AvatarScene, avatars: AvatarSource, overlay: SkeletonOverlay, legend: OverlayLegend, stats: FrameStats, privacy: PrivacySource = NO_PRIVACY) {
    this.scene = scene;
    this.avatars = avatars;
    this.overlay = overlay;
    this.legend = legend;
    this.stats = stats;
    this.privacy = privacy;
  }

  /** True once a pose was applied to an avatar. */
  get posed(): boolean {
    return this.stats.framesPosed > 0;
  }

  /**
   * A pose from the worker (SynthesisWorkerClient.onPose): applied to the avatar at once, so
   * the next display frame shows it whenever that comes. The sensor-to-pose latency is taken
   * here, after the pose is applied: the wait for the display's next frame is all that follows.
   */
  acceptPose(pose: PoseMessage, arrivedAt: number): void {
    this.interpolator.push(pose.rootPosition, pose.rotations, pose.t, arrivedAt);
    const details = this.details;
    details.t = pose.t;
    details.segment = pose.segment;
    details.receivedAt = pose.receivedAt;
    details.sentAt = pose.sentAt ?? Number.NaN;
    details.arrivedAt = arrivedAt;
    details.boneSource.set(pose.boneSource.subarray(0, BONE_COUNT));
    details.jointReliable.set(pose.jointReliable.subarray(0, SENSOR_JOINT_COUNT));
    details.sensorPositions.set(pose.sensorPositions.subarray(0, SENSOR_JOINT_COUNT * 3));
    this.stats.notePose(pose.workerMs, arrivedAt - pose.receivedAt);
    const started = performance.now();
    if (this.show(started)) this.stats.notePoseShown(pose.sentAt, Date.now(), performance.now() - started);
  }

  /** A new avatar is on screen: its size sets the overlay's scale. */
  avatarChanged(avatar: Avatar): void {
    this.overlayScale = avatar.hipsHeight / CANONICAL_HIPS_HEIGHT;
    this.overlay.setTransform(this.overlayScale, this.mirror);
  }

  setOverlayVisible(visible: boolean): void {
    this.overlayVisible = visible;
    this.overlay.setVisible(visible);
  }

  setMirror(mirror: boolean): void {
    this.mirror = mirror;
    this.overlay.setTransform(this.overlayScale, mirror);
  }

  /** Forgets poses and placement (a new connection: the person may stand elsewhere). */
  resetPose(): void {
    this.interpolator.reset();
    this.placement.reset();
  }

  start(): void {
    if (this.handle !== null) return;
    this.startedAt = performance.now();
    this.handle = requestAnimationFrame(this.tick);
  }

  stop(): void {
    if (this.handle !== null) cancelAnimationFrame(this.handle);
    this.handle = null;
  }

  /**
   * Applies the pose for `now` to the avatar (interpolated, placed).
   *
   * @returns false when there is no avatar or no pose yet.
   */
  private show(now: number): boolean {
    const avatar = this.avatars.current;
    if (avatar === null || !this.interpolator.sample(now, this.sampledRoot, this.displayedRotations)) return false;
    const dt = this.lastShownAt === null ? 0 : Math.max(0, now - this.lastShownAt) / 1000;
    this.lastShownAt = now;
    this.placement.update(this.sampledRoot, this.displayedRotations, dt, this.displayedRoot);
    avatar.applyPose(this.displayedRoot, this.displayedRotations);
    this.displayedT = this.details.t;
    this.displayedAt = now;
    return true;
  }

  private frame(): void {
    this.handle = requestAnimationFrame(this.tick);
    const now = performance.now();
    const dt = this.lastFrameAt === null ? 0 : (now - this.lastFrameAt) / 1000;
    this.lastFrameAt = now;
    const avatar = this.avatars.current;
    const posed = this.show(now);
    if (posed && this.overlayVisible) {
      const d = this.details;
      const privacy = this.privacy.effective;
      this.overlay.update(this.placement.positions, this.placement.worldRotations, this.placement.offset, d.boneSource, d.sensorPositions, d.jointReliable, privacy);
      this.legend.showSegment(d.segment);
      this.legend.showPrivacy(legendPrivacy(privacy, this.privacy.bridge));
    }
    avatar?.update(dt);
    if (!posed && !this.posed) {
      if (avatar !== null && this.warmedUp !== avatar) {
        this.scene.renderHidden();
        this.warmedUp = avatar;
      }
      if (now - this.startedAt < FIRST_POSE_GRACE_MS) return;
    }
    this.scene.render();
    const wireAge = Number.isNaN(this.details.sentAt) ? Number.NaN : Date.now() - this.details.sentAt;
    this.stats.noteFrame(now, performance.now() - now, posed, this.details.receivedAt, wireAge);
    if (posed) markMilestone('first-posed-frame');
  }
}

/** The legend's privacy entry: the bridge removes the joints, or (privacy asked for here only) this page ignores them. */
function legendPrivacy(effective: boolean, bridge: boolean | null): LegendPrivacy {
  if (!effective) return 'off';
  return bridge === false ? 'ignored' : 'not-sent';
}
