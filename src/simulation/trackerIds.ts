/**
 * The user ids the simulated tracker gives the people, and the identity swaps of people who
 * cross. Person p starts as id p + 1. When two people cross as the sensor sees them (the order
 * of their bearings x/z changes), a tracker that tells people apart by where they are mixes them
 * up: from that frame on each of the two is reported under the other's id. The ids travel with
 * the tracked skeletons, truth included: after a swap the user entry with id 1 carries the
 * joints and the truth of the person who had id 2.
 */
export interface IdSwap {
  /** Frame in which the ids were exchanged. */
  readonly frame: number;
  /** The two people (indices), ascending. */
  readonly people: readonly [number, number];
}

/**
 * A change of order counts once the bearings differ by this much the other way (x/z, about
 * 5 cm at 2.5 m), so that two people standing at the same bearing do not swap every frame.
 */
export const ID_SWAP_HYSTERESIS = 0.02;

export interface TrackerIds {
  /** [people]: the id each person is reported under now. */
  readonly ids: Int32Array;
  /** Every swap so far, in frame order. */
  readonly swaps: IdSwap[];
  /** Updates the ids from this frame's bearings [people] (x/z of each person's true torso); call once per frame, in order. */
  update(frame: number, bearings: Float64Array): void;
}

/** Ids 1..count, no swaps yet; the first update only notes the order. Allocates the state. */
export function createTrackerIds(count: number): TrackerIds {
  const ids = Int32Array.from({ length: count }, (_, person) => person + 1);
  // For each pair p < q: +1 while q is seen to the right of p (larger bearing), −1 while to the left, 0 before the first frame.
  const order = new Int8Array(count * count);
  const swaps: IdSwap[] = [];
  return {
    ids,
    swaps,
    update(frame, bearings) {
      for (let p = 0; p < count; p++) {
        for (let q = p + 1; q < count; q++) {
          const difference = bearings[q] - bearings[p];
          const side = order[p * count + q];
          if (side === 0) {
            order[p * count + q] = difference >= 0 ? 1 : -1;
          } else if (side * difference < -ID_SWAP_HYSTERESIS) {
            order[p * count + q] = -side;
            const kept = ids[p];
            ids[p] = ids[q];
            ids[q] = kept;
            swaps.push({ frame, people: [p, q] });
          }
        }
      }
    },
  };
}
