import { Vector3 } from 'three';
import type { AppState } from '../client/appState';
import type { ConnectionState } from '../client/connectionState';
import type { AvatarScene } from '../render/scene';
import { CANONICAL_HIPS_HEIGHT } from '../render/retarget';
import { BONE_COUNT, CANONICAL_BONES, type CanonicalBoneName } from '../skeleton/canonicalSkeleton';
import type { AvatarSlotInfo } from './avatarSlot';
import type { StatsSnapshot } from './frameStats';
import type { UserMessage } from './messageArea';
import type { RenderLoop } from './renderLoop';

/**
 * `window.__hoten`: a small read-only view into the running page for the browser tests and
 * the page benchmark (tools/bench-page.ts). Every method returns fresh plain data (JSON-safe,
 * NaN aside), computed on call; nothing here changes the page.
 *
 *   state()    connection kind and reason, the bridge's privacy, worker and avatar status, view settings
 *   pose()     the pose on screen (drawn by the last posed frame): root and rotations given to
 *              the avatar, and of the newest worker pose its bone sources, sensor joint
 *              reliability and presence, segment and timestamps; null before the first
 *   stats()    StatsSnapshot (fps, frame age, worker ms, first posed frame, …) and dropped frames
 *   latency()  sensor-to-pose samples, ms: Date.now() − sentAt once each pose was applied to the avatar (on arrival)
 *   joints()   canonical joints of the pose on screen, projected to CSS pixels of the canvas
 *   messages() every message shown to the person, oldest first
 *   people()   every person on screen: user id, person, slot, opacity, segment, the root given to their
 *              avatar and their canonical joints projected to CSS pixels (as joints())
 */
export interface HotenDebugHook {
  readonly version: 1;
  state(): DebugState;
  pose(): DebugPose | null;
  stats(): StatsSnapshot & { readonly droppedFrames: number };
  latency(): number[];
  joints(): Partial<Record<CanonicalBoneName, [number, number]>>;
  messages(): UserMessage[];
  people(): DebugPerson[];
}

export interface DebugPerson {
  readonly userId: number;
  /** The worker's stable number for the person (the sensor's id can change). */
  readonly person: number;
  readonly slot: number;
  readonly opacity: number;
  readonly segment: number;
  readonly rootPosition: number[];
  readonly joints: Partial<Record<CanonicalBoneName, [number, number]>>;
}

export interface DebugState {
  readonly connection: ConnectionState['kind'];
  /** Why the connection is down (disconnected / failed), else null. */
  readonly connectionReason: string | null;
  readonly socketUrl: string;
  /** The room's privacy as the bridge last said, or null when not connected. */
  readonly bridgePrivacy: boolean | null;
  readonly worker: 'starting' | 'ready' | 'failed';
  readonly avatar: AvatarSlotInfo;
  readonly view: AppState;
}

export interface DebugPose {
  /** Sensor time (ms) of the newest worker pose when this pose was drawn. */
  readonly t: number;
  /** performance.now() when it was drawn. */
  readonly drawnAt: number;
  readonly segment: number;
  readonly rootPosition: number[];
  readonly rotations: number[];
  readonly boneSource: number[];
  readonly jointReliable: number[];
  /** Per sensor joint: received in the frame (false for null joints, e.g. hidden by privacy). */
  readonly sensorPresent: boolean[];
  readonly receivedAt: number;
  readonly sentAt: number | null;
}

/** What the hook reads; each a getter so the hook always sees the current objects. */
export interface DebugSources {
  readonly loop: RenderLoop;
  readonly scene: AvatarScene;
  readonly stats: () => StatsSnapshot;
  readonly droppedFrames: () => number;
  readonly latency: () => number[];
  readonly connection: () => ConnectionState;
  readonly socketUrl: string;
  readonly bridgePrivacy: () => boolean | null;
  readonly worker: () => DebugState['worker'];
  readonly avatar: () => AvatarSlotInfo;
  readonly avatarHipsHeight: () => number | null;
  readonly view: () => AppState;
  readonly messages: () => readonly UserMessage[];
}

/** Builds the hook and installs it as window.__hoten. */
export function installDebugHook(target: Window, sources: DebugSources): HotenDebugHook {
  const hook: HotenDebugHook = Object.freeze({
    version: 1 as const,
    state(): DebugState {
      const connection = sources.connection();
      return {
        connection: connection.kind,
        connectionReason: connection.kind === 'disconnected' || connection.kind === 'failed' ? connection.reason : null,
        socketUrl: sources.socketUrl,
        bridgePrivacy: sources.bridgePrivacy(),
        worker: sources.worker(),
        avatar: { ...sources.avatar() },
        view: { ...sources.view() },
      };
    },
    pose(): DebugPose | null {
      const loop = sources.loop;
      if (!loop.posed) return null;
      const d = loop.details;
      return {
        t: loop.displayedT,
        drawnAt: loop.displayedAt,
        segment: d.segment,
        rootPosition: Array.from(loop.displayedRoot),
        rotations: Array.from(loop.displayedRotations),
        boneSource: Array.from(d.boneSource),
        jointReliable: Array.from(d.jointReliable),
        sensorPresent: Array.from({ length: d.jointReliable.length }, (_, j) => Number.isFinite(d.sensorPositions[j * 3])),
        receivedAt: d.receivedAt,
        sentAt: Number.isNaN(d.sentAt) ? null : d.sentAt,
      };
    },
    stats() {
      return { ...sources.stats(), droppedFrames: sources.droppedFrames() };
    },
    latency() {
      return sources.latency();
    },
    joints() {
      const loop = sources.loop;
      if (!loop.posed) return {};
      return projectJoints(sources, loop.placement.positions, loop.placement.offset);
    },
    people() {
      return sources.loop.people
        .filter((view) => !Number.isNaN(view.displayedAt))
        .map((view) => ({ userId: view.userId, person: view.person, slot: view.slot, opacity: view.opacity, segment: view.details.segment, rootPosition: Array.from(view.displayedRoot), joints: projectJoints(sources, view.placement.positions, view.placement.offset) }));
    },
    messages() {
      return [...sources.messages()];
    },
  });
  (target as unknown as { __hoten: HotenDebugHook }).__hoten = hook;
  return hook;
}

/** Canonical joints (placed by `offset`, scaled and mirrored like the avatar) projected to CSS pixels of the canvas. */
function projectJoints(sources: DebugSources, positions: ArrayLike<number>, offset: ArrayLike<number>): Partial<Record<CanonicalBoneName, [number, number]>> {
  const hipsHeight = sources.avatarHipsHeight();
  const out: Partial<Record<CanonicalBoneName, [number, number]>> = {};
  if (hipsHeight === null) return out;
  const scale = hipsHeight / CANONICAL_HIPS_HEIGHT;
  const mirror = sources.view().mirror ? -1 : 1;
  const canvas = sources.scene.canvas;
  const width = canvas.clientWidth;
  const height = canvas.clientHeight;
  const point = new Vector3();
  for (let b = 0; b < BONE_COUNT; b++) {
    point.set(mirror * scale * (positions[b * 3] - offset[0]), scale * (positions[b * 3 + 1] - offset[1]), scale * (positions[b * 3 + 2] - offset[2]));
    point.project(sources.scene.camera);
    out[CANONICAL_BONES[b]] = [((point.x + 1) / 2) * width, ((1 - point.y) / 2) * height];
  }
  return out;
}
