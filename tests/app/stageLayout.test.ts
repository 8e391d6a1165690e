import { describe, expect, it } from 'vitest';
import { describePeople } from '../../src/app/peopleSummary';
import { PersonView } from '../../src/app/personView';
import { StageLayout } from '../../src/app/stageLayout';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';

describe('StageLayout', () => {
  it('must start the shared centre where the first person was centred and move it to the mean', () => {
    const stage = new StageLayout();
    stage.follow(1, 2, 0, [0.2, 0.4]);
    expect(Array.from(stage.centre)).toEqual([0.2, 0.4]);
    for (let i = 0; i < 1200; i++) stage.follow(1, 2, 1 / 60, [0, 0]);
    expect(stage.centre[0]).toBeCloseTo(1, 3);
    expect(stage.centre[1]).toBeCloseTo(2, 3);
    stage.release();
    expect(stage.shared).toBe(false);
  });

  it('must widen quickly and narrow slowly', () => {
    const stage = new StageLayout();
    stage.widenTo(1, 0.5);
    const widened = stage.spread;
    expect(widened).toBeGreaterThan(0.8);
    stage.widenTo(0, 0.5);
    expect(stage.spread).toBeGreaterThan(widened * 0.6);
  });
});

describe('describePeople', () => {
  it('must list each person shown with their reliable joints and segment, and those left out', () => {
    const a = new PersonView(1, 4, 1);
    const b = new PersonView(2, 2, 0);
    const hidden = new PersonView(3, 9, 2);
    const rotations = new Float32Array(BONE_COUNT * 4);
    for (const [view, reliable, segment] of [[a, 10, 7], [b, 15, -1]] as const) {
      view.accept({ userId: view.userId, person: view.person, rootPosition: new Float32Array([0, 1, 0]), rotations, boneSource: new Uint8Array(BONE_COUNT), sensorPositions: new Float32Array(45), jointReliable: Uint8Array.from({ length: 15 }, (_, j) => (j < reliable ? 1 : 0)), segment }, { type: 'pose', id: 1, t: 0, receivedAt: 0, people: [], truncated: 0, workerMs: 0 }, 0);
      view.sample(0);
    }
    expect(describePeople([a, b, hidden], 1)).toBe('2: #2 15/15 sensed, segment –; #4 10/15 sensed, segment 7 (+1 farther away not shown)');
    expect(describePeople([hidden], 0)).toBe('–');
  });
});
