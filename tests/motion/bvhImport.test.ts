import { Quaternion, Vector3 } from 'three';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { importBvh, wholeFrameRate } from '../../src/motion/bvhImport';
import { MotionImportError } from '../../src/motion/MotionImportError';
import { REST_TOE_HEIGHT } from '../../src/motion/alignToFloor';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics } from '../../src/skeleton/forwardKinematics';
import { axisAngle, rotationAngleDegrees } from '../math/quaternionHelpers';
import { CMU_TEST_LEG_UNITS, cmuBvhText, cmuSkeleton } from './cmuBvh';

/** Frame time of exactly 120 fps, written with enough digits that the rate is 120 to 1e-9. */
const FRAME_TIME_120 = (1 / 120).toFixed(12);
/** The importer's documented root scale: canonical leg / source leg (metres) · unit. */
const CANONICAL_LEG = 0.84;
const ROOT_SCALE = CANONICAL_LEG / CMU_TEST_LEG_UNITS;

function rotationOf(rotations: Float32Array, frame: number, bone: number): Float32Array {
  return rotations.subarray((frame * BONE_COUNT + bone) * 4, (frame * BONE_COUNT + bone) * 4 + 4);
}

function expectImportError(run: () => unknown, code: string, message: RegExp): void {
  let caught: unknown;
  try {
    run();
  } catch (error) {
    caught = error;
  }
  expect(caught).toBeInstanceOf(MotionImportError);
  expect((caught as MotionImportError).code).toBe(code);
  expect((caught as MotionImportError).message).toMatch(message);
}

afterEach(() => {
  vi.restoreAllMocks();
});

describe('importBvh', () => {
  it('must give identity rotations for a file at its rest pose (arms along ±x, legs straight down)', () => {
    const text = cmuBvhText({ frames: 8, frameTime: (1 / 30).toFixed(12) });
    const { clip, droppedTPose } = importBvh(text, { name: 'rest', dropTPose: false });
    expect(droppedTPose).toBe(false);
    expect(clip.name).toBe('rest');
    expect(clip.fps).toBe(30);
    expect(clip.frames).toBe(8);
    for (let f = 0; f < clip.frames; f++) {
      for (let bone = 0; bone < BONE_COUNT; bone++) expect(rotationAngleDegrees(rotationOf(clip.rotations, f, bone), 0, [0, 0, 0, 1], 0)).toBeLessThan(1e-3);
      // Standing in the rest pose, the hips end at the canonical rest height (feet on the floor).
      expect(clip.rootPositions[f * 3 + 1]).toBeCloseTo(REST_ROOT_POSITION[1], 5);
    }
  });

  it('must scale root motion by canonical leg / source leg · unit and put the lowest toe on the floor', () => {
    // Hips walk 0.1 units along x and 0.05 along −z per frame, and bob in y.
    const text = cmuBvhText({ frames: 13, frameTime: (1 / 30).toFixed(12), root: (f) => [3 + 0.1 * f, 17 + 0.2 * Math.sin(f), -0.05 * f] });
    const { clip } = importBvh(text, { name: 'walk', dropTPose: false });
    expect(ROOT_SCALE).toBeCloseTo(0.056, 12);
    for (let f = 0; f < clip.frames; f++) {
      expect(clip.rootPositions[f * 3]).toBeCloseTo((3 + 0.1 * f) * ROOT_SCALE, 5);
      expect(clip.rootPositions[f * 3 + 2]).toBeCloseTo(-0.05 * f * ROOT_SCALE, 5);
      expect(clip.rootPositions[f * 3 + 1] - clip.rootPositions[1]).toBeCloseTo(0.2 * (Math.sin(f) - Math.sin(0)) * ROOT_SCALE, 5);
    }
    // The lowest frame stands with its toes at the rest toe height.
    const lowest = Math.min(...Array.from({ length: clip.frames }, (_, f) => clip.rootPositions[f * 3 + 1]));
    expect(lowest).toBeCloseTo(REST_ROOT_POSITION[1], 5);
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    const lowestFrame = Array.from({ length: clip.frames }, (_, f) => clip.rootPositions[f * 3 + 1]).indexOf(lowest);
    forwardKinematics(clip.rotations, clip.rootPositions.subarray(lowestFrame * 3, lowestFrame * 3 + 3), REST_OFFSETS, positions, world, lowestFrame * BONE_COUNT * 4);
    expect(positions[BONE_INDEX.leftToes * 3 + 1]).toBeCloseTo(REST_TOE_HEIGHT, 5);
  });

  it("must read CMU's rounded frame time 0.0083333 as 120 fps and keep the clip's last frame", () => {
    const text = cmuBvhText({ frames: 121, frameTime: '0.0083333', root: (f) => [0.1 * f, 17, 0] });
    const result = importBvh(text, { name: 'rounded', dropTPose: false });
    expect(result.sourceFps).toBe(120);
    expect(result.clip.frames).toBe(31);
    expect(result.clip.rootPositions[30 * 3]).toBeCloseTo(12 * ROOT_SCALE, 5);
  });

  it('must take a rate as whole only within 1e-4 of a whole number', () => {
    expect(wholeFrameRate(1 / 0.0083333)).toBe(120);
    expect(wholeFrameRate(1 / 0.033333)).toBe(30);
    expect(wholeFrameRate(29.97)).toBe(29.97);
    expect(wholeFrameRate(0.4)).toBe(0.4);
  });

  it('must resample 120 fps to 30 fps: a quarter of the frames, at every fourth source frame', () => {
    // 121 frames = exactly 1 s; x moves 0.1 unit per frame and the left arm turns 0.5° per frame.
    const text = cmuBvhText({
      frames: 121,
      frameTime: FRAME_TIME_120,
      root: (f) => [0.1 * f, 17, 0],
      rotation: (joint, f) => (joint === 'LeftArm' ? [0.5 * f, 0, 0] : [0, 0, 0]),
    });
    // Frame 0 has every rotation at zero, which dropTPose 'auto' would take for a T-pose.
    const result = importBvh(text, { name: 'arm120', dropTPose: false });
    // three's tracks keep times as float32, so the file's rate comes back to about 1e-7.
    expect(result.sourceFps).toBeCloseTo(120, 4);
    expect(result.sourceFrames).toBe(121);
    expect(result.clip.frames).toBe(31);
    for (let k = 0; k < 31; k++) {
      expect(result.clip.rootPositions[k * 3]).toBeCloseTo(0.4 * k * ROOT_SCALE, 5);
      const expected = axisAngle([0, 0, 1], (2 * k * Math.PI) / 180);
      expect(rotationAngleDegrees(rotationOf(result.clip.rotations, k, BONE_INDEX.leftUpperArm), 0, expected, 0)).toBeLessThan(1e-3);
      expect(rotationAngleDegrees(rotationOf(result.clip.rotations, k, BONE_INDEX.leftShoulder), 0, [0, 0, 0, 1], 0)).toBeLessThan(1e-3);
    }
  });

  it('must use a per-file frame rate override: 120 in the file, 60 given, twice the duration', () => {
    const text = cmuBvhText({ frames: 121, frameTime: FRAME_TIME_120, root: (f) => [0.1 * f, 17, 0], rotation: (joint, f) => (joint === 'LeftArm' ? [0.5 * f, 0, 0] : [0, 0, 0]) });
    const result = importBvh(text, { name: 'arm60', sourceFps: 60, dropTPose: false });
    expect(result.sourceFps).toBe(60);
    // 121 frames at 60 fps last 2 s: 61 frames at 30 fps, each two source frames apart.
    expect(result.clip.frames).toBe(61);
    for (let k = 0; k < 61; k += 5) {
      expect(result.clip.rootPositions[k * 3]).toBeCloseTo(0.2 * k * ROOT_SCALE, 5);
      const expected = axisAngle([0, 0, 1], (k * Math.PI) / 180);
      expect(rotationAngleDegrees(rotationOf(result.clip.rotations, k, BONE_INDEX.leftUpperArm), 0, expected, 0)).toBeLessThan(1e-3);
    }
  });

  it('must drop a leading all-zero T-pose frame with dropTPose auto and keep it with false', () => {
    const motion = {
      frames: 9,
      frameTime: (1 / 30).toFixed(12),
      // Frame 0 is the T-pose some converters add; the take itself has the arm lowered by 40°.
      rotation: (joint: string, f: number) => (f > 0 && joint === 'LeftArm' ? ([-40, 0, 0] as const) : f > 0 && joint === 'Spine' ? ([0, 0, 5] as const) : ([0, 0, 0] as const)),
    };
    const text = cmuBvhText(motion);
    const lowered = axisAngle([0, 0, 1], (-40 * Math.PI) / 180);

    const dropped = importBvh(text, { name: 'tpose', dropTPose: 'auto' });
    expect(dropped.droppedTPose).toBe(true);
    expect(dropped.sourceFrames).toBe(8);
    expect(dropped.clip.frames).toBe(8);
    expect(rotationAngleDegrees(rotationOf(dropped.clip.rotations, 0, BONE_INDEX.leftUpperArm), 0, lowered, 0)).toBeLessThan(1e-3);

    const kept = importBvh(text, { name: 'tpose', dropTPose: false });
    expect(kept.droppedTPose).toBe(false);
    expect(kept.sourceFrames).toBe(9);
    expect(kept.clip.frames).toBe(9);
    expect(rotationAngleDegrees(rotationOf(kept.clip.rotations, 0, BONE_INDEX.leftUpperArm), 0, [0, 0, 0, 1], 0)).toBeLessThan(1e-3);
    expect(rotationAngleDegrees(rotationOf(kept.clip.rotations, 1, BONE_INDEX.leftUpperArm), 0, lowered, 0)).toBeLessThan(1e-3);

    // The default is auto.
    expect(importBvh(text, { name: 'tpose' }).droppedTPose).toBe(true);
  });

  it('must keep the first frame with auto when it is not a T-pose, and drop it with true', () => {
    const text = cmuBvhText({ frames: 6, frameTime: (1 / 30).toFixed(12), rotation: (joint) => (joint === 'LeftForeArm' ? [10, 0, 0] : [0, 0, 0]) });
    const auto = importBvh(text, { name: 'bent' });
    expect(auto.droppedTPose).toBe(false);
    expect(auto.clip.frames).toBe(6);
    const forced = importBvh(text, { name: 'bent', dropTPose: true });
    expect(forced.droppedTPose).toBe(true);
    expect(forced.clip.frames).toBe(5);
  });

  it('must retarget through the rest poses: a source leg spread apart at rest keeps its direction', () => {
    // The shin points 0.5 units outwards at rest (CMU's legs are slightly apart).
    const skeleton = cmuSkeleton([0.5, -7.5, 0]);
    const { clip } = importBvh(cmuBvhText({ frames: 4, frameTime: (1 / 30).toFixed(12), skeleton }), { name: 'apart', dropTPose: false });
    const positions = new Float32Array(BONE_COUNT * 3);
    const world = new Float32Array(BONE_COUNT * 4);
    forwardKinematics(clip.rotations, clip.rootPositions, REST_OFFSETS, positions, world);
    const hip = new Vector3().fromArray(positions, BONE_INDEX.leftUpperLeg * 3);
    const knee = new Vector3().fromArray(positions, BONE_INDEX.leftLowerLeg * 3);
    const direction = knee.sub(hip).normalize();
    const source = new Vector3(0.5, -7.5, 0).normalize();
    expect(direction.angleTo(source)).toBeLessThan(1e-5);
    // The shin below is straight again in the source, so the canonical knee bends back by the same angle.
    const shin = new Quaternion().fromArray(clip.rotations, BONE_INDEX.leftLowerLeg * 4);
    expect(2 * Math.acos(Math.min(1, Math.abs(shin.w)))).toBeCloseTo(source.angleTo(new Vector3(0, -1, 0)), 5);
  });

  it('must name a missing joint with BVH_MISSING_JOINT', () => {
    const text = cmuBvhText({ frames: 3, frameTime: FRAME_TIME_120, rename: { LeftForeArm: 'LeftElbow' } });
    expectImportError(() => importBvh(text, { name: 'renamed' }), 'BVH_MISSING_JOINT', /renamed: joint "LeftForeArm" is missing/);
    const noHeadEnd = cmuBvhText({ frames: 3, frameTime: FRAME_TIME_120, rename: { Head: 'Skull' } });
    expectImportError(() => importBvh(noHeadEnd, { name: 'skull' }), 'BVH_MISSING_JOINT', /joint "Head(\/end)?" is missing/);
  });

  it('must report garbage text with BVH_PARSE_FAILED', () => {
    // three's BVHLoader reports what it expected on console.error before it fails.
    const consoleError = vi.spyOn(console, 'error').mockImplementation(() => undefined);
    expectImportError(() => importBvh('this is not a motion file\n', { name: 'garbage' }), 'BVH_PARSE_FAILED', /garbage: not a readable BVH file/);
    expectImportError(() => importBvh('', { name: 'empty' }), 'BVH_PARSE_FAILED', /empty: not a readable BVH file/);
    // Frames announced but missing.
    const truncated = cmuBvhText({ frames: 4, frameTime: FRAME_TIME_120 }).replace(/Frames: 4/, 'Frames: 40');
    expectImportError(() => importBvh(truncated, { name: 'short' }), 'BVH_PARSE_FAILED', /short:/);
    expect(consoleError).toHaveBeenCalled();
  });

  it('must refuse a file with fewer than two frames and an unusable frame rate', () => {
    expectImportError(() => importBvh(cmuBvhText({ frames: 1, frameTime: FRAME_TIME_120 }), { name: 'one' }), 'BVH_NO_FRAMES', /one: .*fewer than 2 frames/);
    const text = cmuBvhText({ frames: 3, frameTime: FRAME_TIME_120 });
    expectImportError(() => importBvh(text, { name: 'zero', sourceFps: 0 }), 'BVH_BAD_FRAME_RATE', /zero: frame rate 0/);
    expectImportError(() => importBvh(cmuBvhText({ frames: 3, frameTime: '0' }), { name: 'still' }), 'BVH_BAD_FRAME_RATE', /still: frame rate/);
  });
});
