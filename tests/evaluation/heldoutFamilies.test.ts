import { describe, expect, it } from 'vitest';
import type { RecordedFrame } from '../../src/recording/recordingTypes';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { applyFamilyScenario, FAMILY_SCENARIO_NAMES, MOVED_MM } from '../../src/evaluation/heldoutFamilies';

/** Ten seconds of a person standing still 2.5 m away, reported exactly where the truth is (mm). */
function standingTake(): RecordedFrame[] {
  const place: Record<number, [number, number]> = {
    [SENSOR_INDEX.head]: [0, 600], [SENSOR_INDEX.neck]: [0, 400], [SENSOR_INDEX.torso]: [0, 150],
    [SENSOR_INDEX.leftShoulder]: [180, 380], [SENSOR_INDEX.rightShoulder]: [-180, 380],
    [SENSOR_INDEX.leftElbow]: [200, 100], [SENSOR_INDEX.rightElbow]: [-200, 100],
    [SENSOR_INDEX.leftHand]: [210, -150], [SENSOR_INDEX.rightHand]: [-210, -150],
    [SENSOR_INDEX.leftHip]: [90, -100], [SENSOR_INDEX.rightHip]: [-90, -100],
    [SENSOR_INDEX.leftKnee]: [90, -520], [SENSOR_INDEX.rightKnee]: [-90, -520],
    [SENSOR_INDEX.leftFoot]: [90, -920], [SENSOR_INDEX.rightFoot]: [-90, -920],
  };
  return Array.from({ length: 300 }, (_, f) => {
    const positions = Array.from({ length: SENSOR_JOINT_COUNT }, (_, j) => [place[j][0], place[j][1], 2500]);
    return {
      t: (f * 1000) / 30,
      frame: f,
      users: [{ id: 1, state: 'tracked', joints: positions.map((p) => [...p, 1, 0, 0, 0, 1, 0]), truth: { positions, corrupt: [] } }],
    } as unknown as RecordedFrame;
  });
}

describe('heldoutFamilies', () => {
  it('must lay the same failures over a take from the same seed, and other ones from another', () => {
    for (const name of FAMILY_SCENARIO_NAMES) {
      const a = standingTake();
      const b = standingTake();
      const c = standingTake();
      applyFamilyScenario(name, a, 2500, 30);
      applyFamilyScenario(name, b, 2500, 30);
      applyFamilyScenario(name, c, 2501, 30);
      expect(a).toEqual(b);
      expect(a).not.toEqual(c);
    }
  });

  it('must list as corrupt exactly the joints moved by at least MOVED_MM, and move nothing else', () => {
    const take = standingTake();
    const clean = standingTake();
    applyFamilyScenario('family-mixed', take, 3500, 30);
    let corrupted = 0;
    for (let f = 0; f < take.length; f++) {
      const user = take[f].users[0];
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        const was = clean[f].users[0].joints[j]!;
        const now = user.joints[j]!;
        const moved = Math.hypot(now[0] - was[0], now[1] - was[1], now[2] - was[2]);
        expect(user.truth!.corrupt.includes(j)).toBe(moved >= MOVED_MM - 0.1);
        // The truth itself is never moved.
        expect(user.truth!.positions[j]).toEqual(clean[f].users[0].truth!.positions[j]);
        if (moved >= MOVED_MM) corrupted++;
      }
    }
    expect(corrupted).toBeGreaterThan(50);
  });

  it('must refuse a name that is not a family scenario', () => {
    expect(() => applyFamilyScenario('jumps', standingTake(), 1, 30)).toThrow(/unknown family scenario jumps/);
  });
});
