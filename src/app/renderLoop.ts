import type { Avatar } from '../render/loadAvatar';
import { CANONICAL_HIPS_HEIGHT } from '../render/retarget';
import type { AvatarScene } from '../render/scene';
import { MAX_PEOPLE } from '../synthesis/PeopleSynthesis';
import type { PoseMessage } from '../worker/messages';
import type { FrameStats } from './frameStats';
import { markMilestone } from './milestones';
import { FIRST_POSE_GRACE_MS } from './startupTiming';
import type { LegendPrivacy, OverlayLegend } from './overlayLegend';
import { type PoseDetails, PersonView } from './personView';
import type { RootPlacement } from './rootPlacement';
import type { SkeletonOverlay } from './skeletonOverlay';
import { StageLayout } from './stageLayout';

export { PoseDetails } from './personView';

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
 * What the loop needs to show more than one person (startView's PeopleAvatars fits): the
 * avatar and overlay of every slot after the first (slot 0 is the page's own avatar and the
 * overlay given to the loop), fading, and the framing's width. Without it only the first
 * person has an avatar.
 */
export interface PeopleStage {
  /** The avatar of a slot ≥ 1 (a copy of the page's avatar), or null while it loads. */
  avatarFor(slot: number): Avatar | null;
  /** The skeleton overlay of a slot ≥ 1. */
  overlayFor(slot: number): SkeletonOverlay;
  /** Shows an avatar at an opacity in [0, 1] (0 hides it). */
  setAvatarOpacity(avatar: Avatar, opacity: number): void;
  /** How far (metres, canonical) the farthest person stands from the middle of the view: the framing widens for it. */
  setSpread(metres: number): void;
}

/**
 * The requestAnimationFrame loop. A worker pose is applied to the avatar the moment it arrives
 * (placed: centred, feet on the floor); every display frame then samples the interpolator
 * (which carries the newest pose's motion on at 60 Hz), applies that, updates the overlay and
 * renders. Before the first pose it draws nothing (FIRST_POSE_GRACE_MS) except, once, a hidden
 * warm-up that compiles the scene's shaders. Frame and pose callbacks allocate nothing.
 */
export class RenderLoop {
  /** The people on screen (fading in, shown, or fading out), in the order they appeared. */
  readonly people: PersonView[] = [];
  /** Users the last worker pose left out (more than MAX_PEOPLE in the frame). */
  truncated = 0;
  readonly stage = new StageLayout();
  /** Stands in for the primary person before anyone was seen. */
  private readonly nobody = new PersonView(0, 0, 0);
  private primaryView: PersonView | null = null;
  private readonly scene: AvatarScene;
  private readonly avatars: AvatarSource;
  private readonly overlay: SkeletonOverlay;
  private readonly legend: OverlayLegend;
  private readonly stats: FrameStats;
  private readonly privacy: PrivacySource;
  private readonly extras: PeopleStage | null;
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
  /** The avatar instance each slot's person was last shown with (a new one fades in). */
  private readonly shownAvatar: (Avatar | null)[] = new Array<Avatar | null>(MAX_PEOPLE).fill(null);
  private readonly from = new Float64Array(2);
  /** Shortest time between two drawn frames, ms (0: every display frame). */
  private frameIntervalMs = 0;
  private lastDrawnAt = Number.NEGATIVE_INFINITY;
  private readonly tick = (): void => this.frame();

  constructor(scene: AvatarScene, avatars: AvatarSource, overlay: SkeletonOverlay, legend: OverlayLegend, stats: FrameStats, privacy: PrivacySource = NO_PRIVACY, extras: PeopleStage | null = null) {
    this.scene = scene;
    this.avatars = avatars;
    this.overlay = overlay;
    this.legend = legend;
    this.stats = stats;
    this.privacy = privacy;
    this.extras = extras;
  }

  /** True once a pose was applied to an avatar. */
  get posed(): boolean {
    return this.stats.framesPosed > 0;
  }

  /** The person the page's own figures (stats, legend, debug hook) follow: the one in the lowest slot who is present, else the last such. */
  get primary(): PersonView {
    return this.primaryView ?? this.nobody;
  }

  /** The primary person's newest pose details. */
  get details(): PoseDetails {
    return this.primary.details;
  }

  /** [3] the root given to the primary person's avatar on the last posed frame (after placement), canonical metres. */
  get displayedRoot(): Float32Array {
    return this.primary.displayedRoot;
  }

  /** [B×4] the rotations given to the primary person's avatar on the last posed frame. */
  get displayedRotations(): Float32Array {
    return this.primary.displayedRotations;
  }

  /** Sensor time (ms) of the primary person's newest pose when the last posed frame was drawn. */
  get displayedT(): number {
    return this.primary.displayedT;
  }

  /** performance.now() of the last posed frame. */
  get displayedAt(): number {
    return this.primary.displayedAt;
  }

  get placement(): RootPlacement {
    return this.primary.placement;
  }

  /**
   * A pose from the worker (SynthesisWorkerClient.onPose): every person in it is applied to
   * their avatar at once, so the next display frame shows it whenever that comes; people it
   * leaves out start to leave. The sensor-to-pose latency is taken here, after the pose is
   * applied: the wait for the display's next frame is all that follows.
   */
  acceptPose(pose: PoseMessage, arrivedAt: number): void {
    for (const person of pose.people) this.viewOf(person.person, person.userId)?.accept(person, pose, arrivedAt);
    for (const view of this.people) if (!pose.people.some((person) => person.person === view.person)) view.missing(arrivedAt);
    this.truncated = pose.truncated;
    this.choosePrimary(arrivedAt);
    this.stats.notePose(pose.workerMs, arrivedAt - pose.receivedAt);
    if (pose.people.length === 0) return;
    const started = performance.now();
    if (this.show(started)) this.stats.notePoseShown(pose.sentAt, Date.now(), performance.now() - started);
  }

  /** A new avatar is on screen: its size sets the overlay's scale. */
  avatarChanged(avatar: Avatar): void {
    this.overlayScale = avatar.hipsHeight / CANONICAL_HIPS_HEIGHT;
    this.transformOverlays();
  }

  setOverlayVisible(visible: boolean): void {
    this.overlayVisible = visible;
    this.overlay.setVisible(visible);
    if (!visible) for (const view of this.people) this.overlayOf(view.slot)?.setVisible(false);
  }

  setMirror(mirror: boolean): void {
    this.mirror = mirror;
    this.transformOverlays();
  }

  /** Forgets poses and placement (a new connection: the person may stand elsewhere). */
  resetPose(): void {
    for (const view of this.people) view.reset();
    this.nobody.reset();
  }

  /**
   * Draws at most one frame per `ms` (0: every display frame). A pose estimator in the page
   * shares the main thread with the renderer; where the renderer is the CPU (a software
   * renderer), fewer frames leave it the time.
   */
  setFrameInterval(ms: number): void {
    this.frameIntervalMs = Math.max(0, ms);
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

  /** The view of a person, made (in the lowest free slot) when they are new; null when every slot is taken. */
  private viewOf(person: number, userId: number): PersonView | null {
    const known = this.people.find((view) => view.person === person);
    if (known !== undefined) return known;
    let slot = 0;
    while (slot < MAX_PEOPLE && this.people.some((view) => view.slot === slot)) slot++;
    if (slot >= MAX_PEOPLE) return null;
    const view = new PersonView(person, userId, slot);
    // The first person of an empty page is shown at once; people who join fade in.
    if (this.people.length === 0 && !this.posed) view.opacity = 1;
    this.people.push(view);
    return view;
  }

  private choosePrimary(now: number): void {
    let best: PersonView | null = null;
    for (const view of this.people) if (view.present(now) && (best === null || view.slot < best.slot)) best = view;
    if (best !== null) this.primaryView = best;
  }

  private avatarOf(slot: number): Avatar | null {
    if (slot === 0) return this.avatars.current;
    return this.extras?.avatarFor(slot) ?? null;
  }

  private overlayOf(slot: number): SkeletonOverlay | null {
    if (slot === 0) return this.overlay;
    return this.extras?.overlayFor(slot) ?? null;
  }

  private transformOverlays(): void {
    this.overlay.setTransform(this.overlayScale, this.mirror);
    for (const view of this.people) if (view.slot > 0) this.overlayOf(view.slot)?.setTransform(this.overlayScale, this.mirror);
  }

  /**
   * Applies the pose for `now` to every person's avatar (interpolated, placed), and moves the
   * shared centre and the framing's width on.
   *
   * @returns false when the primary person has no avatar or no pose yet.
   */
  private show(now: number): boolean {
    const dt = this.lastShownAt === null ? 0 : Math.max(0, now - this.lastShownAt) / 1000;
    this.lastShownAt = now;
    const people = this.people;
    if (people.length >= 2) {
      // The mean of the positions sampled last time: the centre moves slowly, a frame's delay does not show.
      let sumX = 0;
      let sumZ = 0;
      for (const view of people) {
        sumX += view.sampledRoot[0];
        sumZ += view.sampledRoot[2];
      }
      this.from[0] = this.primary.placement.offset[0];
      this.from[1] = this.primary.placement.offset[2];
      this.stage.follow(sumX / people.length, sumZ / people.length, dt, this.from);
    } else this.stage.release();
    let primaryShown = false;
    let farthest = 0;
    for (const view of people) {
      const avatar = this.avatarOf(view.slot);
      if (!view.sample(now, this.stage.shared ? this.stage.centre : undefined)) continue;
      farthest = Math.max(farthest, Math.abs(view.displayedRoot[0]));
      if (avatar === null) continue;
      if (this.shownAvatar[view.slot] !== avatar) {
        // A copy that has just loaded (or a new avatar) fades in, unless it is the first figure.
        if (this.shownAvatar[view.slot] !== null || view.slot > 0) view.restartFade();
        this.shownAvatar[view.slot] = avatar;
      }
      avatar.applyPose(view.displayedRoot, view.displayedRotations);
      this.extras?.setAvatarOpacity(avatar, view.opacity);
      if (view === this.primaryView) primaryShown = true;
    }
    this.stage.widenTo(people.length >= 2 ? farthest : 0, dt);
    this.extras?.setSpread(this.stage.spread);
    return primaryShown;
  }

  /** Fades people in and out, and lets go of those who have left (their slot is free again). */
  private fadePeople(now: number, dt: number): void {
    for (let i = this.people.length - 1; i >= 0; i--) {
      const view = this.people[i];
      view.fade(now, dt);
      if (!view.gone(now)) continue;
      this.people.splice(i, 1);
      const avatar = this.avatarOf(view.slot);
      if (avatar !== null) this.extras?.setAvatarOpacity(avatar, 0);
      this.overlayOf(view.slot)?.setVisible(false);
      if (this.primaryView === view) this.primaryView = null;
    }
    this.choosePrimary(now);
  }

  private frame(): void {
    this.handle = requestAnimationFrame(this.tick);
    const now = performance.now();
    // (1 ms of slack: display frames do not come exactly on time.)
    if (now - this.lastDrawnAt < this.frameIntervalMs - 1) return;
    this.lastDrawnAt = now;
    const dt = this.lastFrameAt === null ? 0 : (now - this.lastFrameAt) / 1000;
    this.lastFrameAt = now;
    this.fadePeople(now, dt);
    const posed = this.show(now);
    if (posed && this.overlayVisible) {
      const privacy = this.privacy.effective;
      for (const view of this.people) {
        const overlay = this.overlayOf(view.slot);
        if (overlay === null || Number.isNaN(view.displayedAt)) continue;
        const d = view.details;
        overlay.setVisible(view.opacity > 0);
        if (view.slot > 0) overlay.setTransform(this.overlayScale, this.mirror);
        overlay.update(view.placement.positions, view.placement.worldRotations, view.placement.offset, d.boneSource, d.sensorPositions, d.jointReliable, privacy);
      }
      this.legend.showSegment(this.details.segment);
      this.legend.showPrivacy(legendPrivacy(privacy, this.privacy.bridge));
    }
    const avatar = this.avatars.current;
    for (const view of this.people) {
      const shown = this.avatarOf(view.slot);
      if (shown !== null && shown !== avatar) shown.update(dt);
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
    const details = this.details;
    const wireAge = Number.isNaN(details.sentAt) ? Number.NaN : Date.now() - details.sentAt;
    this.stats.noteFrame(now, performance.now() - now, posed, details.receivedAt, wireAge);
    if (posed) markMilestone('first-posed-frame');
  }
}

/** The legend's privacy entry: the bridge removes the joints, or (privacy asked for here only) this page ignores them. */
function legendPrivacy(effective: boolean, bridge: boolean | null): LegendPrivacy {
  if (!effective) return 'off';
  return bridge === false ? 'ignored' : 'not-sent';
}
