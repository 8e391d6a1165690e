import { describe, expect, it } from 'vitest';
import { createTrackerIds, ID_SWAP_HYSTERESIS } from '../../src/simulation/trackerIds';

describe('createTrackerIds', () => {
  it('must start with ids 1..N and keep them while nobody crosses', () => {
    const tracker = createTrackerIds(3);
    for (let frame = 0; frame < 10; frame++) tracker.update(frame, Float64Array.of(-0.3, 0, 0.3 + 0.01 * frame));
    expect([...tracker.ids]).toEqual([1, 2, 3]);
    expect(tracker.swaps).toEqual([]);
  });

  it('must exchange the ids of two people when their order as seen from the sensor changes, once per crossing', () => {
    const tracker = createTrackerIds(3);
    // Person 0 walks from the left of person 1 to its right and back; person 2 stays far right.
    const path = [-0.2, -0.1, 0, 0.1, 0.2, 0.1, 0, -0.1, -0.2];
    path.forEach((bearing, frame) => tracker.update(frame, Float64Array.of(bearing, 0, 0.9)));
    expect(tracker.swaps).toEqual([
      { frame: 3, people: [0, 1] },
      { frame: 7, people: [0, 1] },
    ]);
    expect([...tracker.ids]).toEqual([1, 2, 3]);
  });

  it('must not swap back and forth for people at nearly the same bearing', () => {
    const tracker = createTrackerIds(2);
    for (let frame = 0; frame < 20; frame++) tracker.update(frame, Float64Array.of(0, (frame % 2 === 0 ? 1 : -1) * 0.9 * ID_SWAP_HYSTERESIS));
    expect(tracker.swaps).toEqual([]);
  });
});
