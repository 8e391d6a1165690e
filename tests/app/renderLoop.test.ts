import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { FrameStats } from '../../src/app/frameStats';
import type { OverlayLegend } from '../../src/app/overlayLegend';
import { RenderLoop } from '../../src/app/renderLoop';
import { FIRST_POSE_GRACE_MS } from '../../src/app/startupTiming';
import type { SkeletonOverlay } from '../../src/app/skeletonOverlay';
import type { Avatar } from '../../src/render/loadAvatar';
import type { AvatarScene } from '../../src/render/scene';
import { BONE_COUNT, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import type { PersonPose, PoseMessage } from '../../src/worker/messages';
import type { PeopleStage } from '../../src/app/renderLoop';

/** A person standing `dx` metres to the side of the rest position. */
function person(userId: number, dx = 0): PersonPose {
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) rotations[b * 4 + 3] = 1;
  const rootPosition = Float32Array.from(REST_ROOT_POSITION);
  rootPosition[0] += dx;
  return { userId, person: userId, rootPosition, rotations, boneSource: new Uint8Array(BONE_COUNT), sensorPositions: new Float32Array(45), jointReliable: new Uint8Array(15), segment: userId };
}

function pose(t: number, sentAt: number, people: PersonPose[] = [person(1)]): PoseMessage {
  return { type: 'pose', id: t, t, receivedAt: 0, sentAt, people, truncated: 0, workerMs: 0.5 };
}

/** A fake avatar that records the roots it is given and the opacity it is shown at. */
function fakeAvatar() {
  const applied: number[][] = [];
  const avatar = { hipsHeight: 1, applyPose: (root: ArrayLike<number>) => applied.push(Array.from(root)), update: () => undefined } as unknown as Avatar;
  return { avatar, applied, opacity: { value: Number.NaN } };
}

describe('RenderLoop', () => {
  let now = 0;
  let frameCallback: (() => void) | null = null;
  const frame = (at: number): void => {
    now = at;
    const callback = frameCallback;
    frameCallback = null;
    callback?.();
  };

  beforeEach(() => {
    now = 0;
    vi.spyOn(performance, 'now').mockImplementation(() => now);
    vi.stubGlobal('requestAnimationFrame', (callback: () => void) => {
      frameCallback = callback;
      return 1;
    });
    vi.stubGlobal('cancelAnimationFrame', () => undefined);
  });

  afterEach(() => {
    vi.restoreAllMocks();
    vi.unstubAllGlobals();
  });

  function setup() {
    const drawn = { render: 0, hidden: 0 };
    const scene = { render: () => drawn.render++, renderHidden: () => drawn.hidden++ } as unknown as AvatarScene;
    const applied: number[][] = [];
    const avatar = { hipsHeight: 1, applyPose: (root: ArrayLike<number>) => applied.push(Array.from(root)), update: () => undefined } as unknown as Avatar;
    const slot: { current: Avatar | null } = { current: null };
    const overlay = { update: () => undefined, setVisible: () => undefined, setTransform: () => undefined } as unknown as SkeletonOverlay;
    const legend = { showSegment: () => undefined, showPrivacy: () => undefined } as unknown as OverlayLegend;
    const stats = new FrameStats();
    const loop = new RenderLoop(scene, slot, overlay, legend, stats);
    return { loop, drawn, applied, slot, avatar, stats };
  }

  it('must draw nothing before the first pose, but warm the shaders up once when the avatar is there', () => {
    const { loop, drawn, slot, avatar } = setup();
    loop.start();
    frame(16);
    expect(drawn).toEqual({ render: 0, hidden: 0 });
    slot.current = avatar;
    frame(33);
    frame(50);
    expect(drawn).toEqual({ render: 0, hidden: 1 });
  });

  it('must draw the rest pose after FIRST_POSE_GRACE_MS without a pose', () => {
    const { loop, drawn, slot, avatar, stats } = setup();
    slot.current = avatar;
    loop.start();
    frame(FIRST_POSE_GRACE_MS - 1);
    expect(drawn.render).toBe(0);
    frame(FIRST_POSE_GRACE_MS + 16);
    expect(drawn.render).toBe(1);
    expect(stats.framesPosed).toBe(0);
  });

  it('must apply a pose as it arrives, take the latency then, and draw it with the next frame', () => {
    const { loop, drawn, applied, slot, avatar, stats } = setup();
    vi.spyOn(Date, 'now').mockReturnValue(10_007);
    slot.current = avatar;
    loop.start();
    frame(16);
    now = 20;
    loop.acceptPose(pose(0, 10_000), 20);
    expect(applied).toHaveLength(1);
    expect(stats.sensorToPose.toArray()).toEqual([7]);
    expect(loop.displayedAt).toBe(20);
    frame(33);
    expect(drawn.render).toBe(1);
    expect(stats.framesPosed).toBe(1);
    expect(stats.firstPosedFrameAt).toBe(33);
  });

  it('must not count a pose as applied before there is an avatar', () => {
    const { loop, applied, stats } = setup();
    loop.start();
    loop.acceptPose(pose(0, 10_000), 5);
    expect(applied).toHaveLength(0);
    expect(stats.posesReceived).toBe(1);
    expect(stats.sensorToPose.total).toBe(0);
  });

  /** A loop with a stage for several people: slot 0 is the page's avatar, the others are copies. */
  function setupPeople() {
    const scene = { render: () => undefined, renderHidden: () => undefined } as unknown as AvatarScene;
    const avatars = Array.from({ length: 6 }, () => fakeAvatar());
    const slot = { current: avatars[0].avatar as Avatar | null };
    const overlay = () => ({ update: () => undefined, setVisible: () => undefined, setTransform: () => undefined }) as unknown as SkeletonOverlay;
    const spreads: number[] = [];
    const extras: PeopleStage = {
      avatarFor: (s) => avatars[s].avatar,
      overlayFor: () => overlay(),
      setAvatarOpacity: (avatar, opacity) => {
        avatars.find((a) => a.avatar === avatar)!.opacity.value = opacity;
      },
      setSpread: (metres) => spreads.push(metres),
    };
    const legend = { showSegment: () => undefined, showPrivacy: () => undefined } as unknown as OverlayLegend;
    const loop = new RenderLoop(scene, slot, overlay(), legend, new FrameStats(), undefined, extras);
    return { loop, avatars, spreads };
  }

  it('must give each person an avatar of their own, side by side where the sensor sees them, and widen the framing', () => {
    const { loop, avatars, spreads } = setupPeople();
    loop.start();
    let t = 0;
    for (let i = 0; i < 120; i++) {
      t += 33;
      loop.acceptPose(pose(t, 0, [person(1, -0.5), person(2, 0.5)]), t);
      frame(t + 1);
    }
    expect(loop.people.map((v) => [v.userId, v.slot])).toEqual([[1, 0], [2, 1]]);
    const left = avatars[0].applied.at(-1)!;
    const right = avatars[1].applied.at(-1)!;
    // 1 m apart, centred on their mean.
    expect(right[0] - left[0]).toBeCloseTo(1, 3);
    expect(left[0] + right[0]).toBeCloseTo(0, 2);
    expect(avatars[0].opacity.value).toBe(1);
    expect(avatars[1].opacity.value).toBe(1);
    expect(spreads.at(-1)).toBeGreaterThan(0.45);
    expect(loop.primary.userId).toBe(1);
  });

  it('must fade a person who joins in, fade one who leaves out, and give their slot to the next person', () => {
    const { loop, avatars } = setupPeople();
    loop.start();
    let t = 0;
    const step = (people: PersonPose[]) => {
      t += 33;
      loop.acceptPose(pose(t, 0, people), t);
      frame(t + 1);
    };
    step([person(1)]);
    // The first person of an empty page is shown at once.
    expect(avatars[0].opacity.value).toBe(1);
    step([person(1), person(2, 1)]);
    expect(avatars[1].opacity.value).toBeLessThan(0.2);
    for (let i = 0; i < 20; i++) step([person(1), person(2, 1)]);
    expect(avatars[1].opacity.value).toBe(1);
    // Person 1 leaves: after LEAVE_AFTER_MS their avatar fades out and the slot is free.
    for (let i = 0; i < 20; i++) step([person(2, 1)]);
    expect(avatars[0].opacity.value).toBeGreaterThan(0);
    expect(avatars[0].opacity.value).toBeLessThan(1);
    expect(loop.primary.userId).toBe(2);
    for (let i = 0; i < 20; i++) step([person(2, 1)]);
    expect(avatars[0].opacity.value).toBe(0);
    expect(loop.people.map((v) => v.userId)).toEqual([2]);
    step([person(2, 1), person(3, -1)]);
    expect(loop.people.map((v) => [v.userId, v.slot])).toEqual([[2, 1], [3, 0]]);
  });
});
