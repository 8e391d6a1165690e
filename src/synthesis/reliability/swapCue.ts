import { SENSOR_INDEX } from '../../skeleton/sensorJoints';

/**
 * Left/right swap detection (part of cue f): when a limb crosses the body, a depth tracker can
 * give the left joint the right one's place and vice versa, at full confidence. In the frame
 * where that happens, each joint of a mirror pair lands where its partner was: the crossed
 * match (left now ↔ right before, right now ↔ left before) is much closer than the straight one
 * (left now ↔ left before), which real motion never does unless the two joints were already
 * together. The pair then counts as swapped until the same exchange happens again (the tracker
 * swaps back), or for at most `maxFrames`.
 *
 * Positions are taken relative to the body centre, so the person may walk meanwhile.
 * Layout: positions [15×3] metres; state per pair (PAIRS order).
 */
export const SWAP_PAIRS: Int8Array = Int8Array.from([
  SENSOR_INDEX.leftElbow, SENSOR_INDEX.rightElbow,
  SENSOR_INDEX.leftHand, SENSOR_INDEX.rightHand,
  SENSOR_INDEX.leftKnee, SENSOR_INDEX.rightKnee,
  SENSOR_INDEX.leftFoot, SENSOR_INDEX.rightFoot,
]);
export const SWAP_PAIR_COUNT = SWAP_PAIRS.length / 2;

export interface SwapSettings {
  /** The straight match must be at least this far (m): closer joints cannot be told apart. */
  readonly minimumSeparation: number;
  /** The crossed match must be under this fraction of the straight one. */
  readonly crossedFraction: number;
  /** A swap not undone within this many frames is accepted (the tracker re-locked). */
  readonly maxFrames: number;
}

/** Per mirror pair: frames since the tracker swapped it (0 = not swapped). */
export class SwapMemory {
  readonly age = new Int32Array(SWAP_PAIR_COUNT);
  reset(): void {
    this.age.fill(0);
  }
}

function relative(positions: Float32Array, centre: Float64Array, joint: number, axis: number): number {
  return positions[joint * 3 + axis] - centre[axis];
}

/**
 * Advances the swap memory one frame; writes outScore [15] = 2 for the joints of a swapped pair
 * and outExchanged [15] = 1 for joints that exchanged places this frame (in or out of a swap:
 * their big step is explained, the jump cue must not take it for a jump). Allocates nothing.
 *
 * @param usable [15] joints present now; previousUsable [15] present in the previous frame
 */
export function swapCue(
  positions: Float32Array,
  centre: Float64Array,
  previousPositions: Float32Array,
  previousCentre: Float64Array,
  usable: Uint8Array,
  previousUsable: Uint8Array,
  settings: SwapSettings,
  memory: SwapMemory,
  outScore: Float32Array,
  outExchanged: Uint8Array,
): void {
  outScore.fill(0);
  outExchanged.fill(0);
  for (let pair = 0; pair < SWAP_PAIR_COUNT; pair++) {
    const left = SWAP_PAIRS[pair * 2];
    const right = SWAP_PAIRS[pair * 2 + 1];
    if (usable[left] !== 1 || usable[right] !== 1) {
      memory.age[pair] = 0;
      continue;
    }
    if (previousUsable[left] === 1 && previousUsable[right] === 1) {
      let straight = 0;
      let crossed = 0;
      for (let side = 0; side < 2; side++) {
        const now = side === 0 ? left : right;
        const before = side === 0 ? left : right;
        const partner = side === 0 ? right : left;
        let s = 0;
        let c = 0;
        for (let axis = 0; axis < 3; axis++) {
          const p = relative(positions, centre, now, axis);
          const ds = p - relative(previousPositions, previousCentre, before, axis);
          const dc = p - relative(previousPositions, previousCentre, partner, axis);
          s += ds * ds;
          c += dc * dc;
        }
        straight += Math.sqrt(s);
        crossed += Math.sqrt(c);
      }
      if (straight >= 2 * settings.minimumSeparation && crossed < settings.crossedFraction * straight) {
        memory.age[pair] = memory.age[pair] > 0 ? 0 : 1;
        outExchanged[left] = 1;
        outExchanged[right] = 1;
      } else if (memory.age[pair] > 0) {
        memory.age[pair] = memory.age[pair] >= settings.maxFrames ? 0 : memory.age[pair] + 1;
      }
    }
    if (memory.age[pair] > 0) {
      outScore[left] = 2;
      outScore[right] = 2;
    }
  }
}
