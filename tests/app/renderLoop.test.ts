import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { FrameStats } from '../../src/app/frameStats';
import type { OverlayLegend } from '../../src/app/overlayLegend';
import { RenderLoop } from '../../src/app/renderLoop';
import { FIRST_POSE_GRACE_MS } from '../../src/app/startupTiming';
import type { SkeletonOverlay } from '../../src/app/skeletonOverlay';
import type { Avatar } from '../../src/render/loadAvatar';
import type { AvatarScene } from '../../src/render/scene';
import { BONE_COUNT, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import type { PoseMessage } from '../../src/worker/messages';

function pose(t: number, sentAt: number): PoseMessage {
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) rotations[b * 4 + 3] = 1;
  return {
    type: 'pose',
    id: t,
    t,
    receivedAt: 0,
    sentAt,
    rootPosition: Float32Array.from(REST_ROOT_POSITION),
    rotations,
    boneSource: new Uint8Array(BONE_COUNT),
    sensorPositions: new Float32Array(45),
    jointReliable: new Uint8Array(15),
    segment: 1,
    workerMs: 0.5,
  };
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
});
