import { SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';
import { SENSOR_ORIENTATION_BONE } from '../../skeleton/sensorMapping';
import type { Rng } from '../../math/rng';
import { randomDirection } from '../planEpisodes';
import type { SensorFrameState } from '../sensorFrameState';
import { INFERRED_CONFIDENCE } from './applyOcclusion';

/**
 * A stretch of frames in which another person's body hid some of this person's joints
 * (src/simulation/bodyOcclusion.ts decides which). Like an occlusion episode, the hidden joints
 * are either all 'lost' (pc 0, frozen where last seen) or all 'inferred' (pc 0.5, the last seen
 * position drifting away at `driftMmPerSecond`), drawn once per stretch.
 */
export interface HiddenStretch {
  /** First frame (index into the simulated window). */
  readonly start: number;
  /** Number of frames (grows while the stretch is open). */
  frames: number;
  readonly variant: 'lost' | 'inferred';
  readonly driftMmPerSecond: readonly [number, number, number];
  /** Every joint hidden at some frame of the stretch, ascending. */
  readonly joints: number[];
  /** The people (indices) whose bodies hid them, ascending. */
  readonly occluders: number[];
}

/** Per person: what the hidden joints were when they disappeared, and the stretches so far. */
export interface BodyOcclusionMemory {
  /** [15]: 1 for joints hidden in the last frame applied. */
  readonly hidden: Uint8Array;
  /** [15]: frame in which each hidden joint disappeared. */
  readonly hiddenSince: Int32Array;
  /** [15×3] mm: reported positions in the frame before each joint disappeared. */
  readonly positions: Float64Array;
  /** [15×4]: reported orientations in that frame. */
  readonly orientations: Float64Array;
  /** Every stretch, in time order; the last one is open while joints stay hidden. */
  readonly stretches: HiddenStretch[];
  /** Whether the last stretch is still open. */
  open: boolean;
}

/** Allocates the memory of one person. */
export function createBodyOcclusionMemory(): BodyOcclusionMemory {
  return {
    hidden: new Uint8Array(SENSOR_JOINT_COUNT),
    hiddenSince: new Int32Array(SENSOR_JOINT_COUNT),
    positions: new Float64Array(SENSOR_JOINT_COUNT * 3),
    orientations: new Float64Array(SENSOR_JOINT_COUNT * 4),
    stretches: [],
    open: false,
  };
}

/** Drift speed of an inferred hidden joint, mm/s (that of an inferred limb, planEpisodes). */
const DRIFT_MM_PER_SECOND: readonly [number, number] = [60, 150];

/**
 * Applies this frame's hidden joints (`hidden[j]` = 1, `occluders` the people hiding them) on top
 * of the person's own failures: a joint that just disappeared is frozen at its previous report;
 * every hidden joint is reported lost or inferred as the stretch's variant says, its orientation
 * frozen too. Opening a stretch draws its variant and drift from `rng` (one draw, then four);
 * nothing is drawn otherwise. Joints that reappear are reported as usual again.
 */
export function applyBodyOcclusion(hidden: Uint8Array, occluders: readonly number[], state: SensorFrameState, memory: BodyOcclusionMemory, rng: Rng): void {
  let any = false;
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) any ||= hidden[j] === 1;
  if (!any) {
    memory.hidden.fill(0);
    memory.open = false;
    return;
  }
  const stretch = memory.open ? memory.stretches[memory.stretches.length - 1] : openStretch(state.frame, memory, rng);
  stretch.frames = state.frame - stretch.start + 1;
  for (const person of occluders) if (!stretch.occluders.includes(person)) stretch.occluders.push(person);
  stretch.occluders.sort((a, b) => a - b);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    if (hidden[j] === 0) {
      memory.hidden[j] = 0;
      continue;
    }
    if (memory.hidden[j] === 0) rememberJoint(j, state, memory);
    if (!stretch.joints.includes(j)) {
      stretch.joints.push(j);
      stretch.joints.sort((a, b) => a - b);
    }
    hideJoint(j, stretch, state, memory);
  }
}

function openStretch(frame: number, memory: BodyOcclusionMemory, rng: Rng): HiddenStretch {
  const variant = rng.next() < 0.5 ? 'lost' : 'inferred';
  const speed = rng.uniform(DRIFT_MM_PER_SECOND[0], DRIFT_MM_PER_SECOND[1]);
  const direction = randomDirection(rng);
  const stretch: HiddenStretch = { start: frame, frames: 1, variant, driftMmPerSecond: [direction[0] * speed, direction[1] * speed, direction[2] * speed], joints: [], occluders: [] };
  memory.stretches.push(stretch);
  memory.open = true;
  return stretch;
}

/** The joint disappears in this frame: keep its previous report. */
function rememberJoint(joint: number, state: SensorFrameState, memory: BodyOcclusionMemory): void {
  memory.hidden[joint] = 1;
  memory.hiddenSince[joint] = state.frame;
  for (let axis = 0; axis < 3; axis++) memory.positions[joint * 3 + axis] = state.previousPositions[joint * 3 + axis];
  for (let c = 0; c < 4; c++) memory.orientations[joint * 4 + c] = state.previousOrientations[joint * 4 + c];
}

function hideJoint(joint: number, stretch: HiddenStretch, state: SensorFrameState, memory: BodyOcclusionMemory): void {
  const lost = stretch.variant === 'lost';
  const seconds = (state.frame - memory.hiddenSince[joint] + 1) / state.fps;
  for (let axis = 0; axis < 3; axis++) {
    const drift = lost ? 0 : stretch.driftMmPerSecond[axis] * seconds;
    state.positions[joint * 3 + axis] = memory.positions[joint * 3 + axis] + drift;
  }
  state.pc[joint] = lost ? 0 : INFERRED_CONFIDENCE;
  // The report is frozen, not moved: its orientation stays the frozen one too.
  state.moved[joint] = 0;
  if (SENSOR_ORIENTATION_BONE[joint] >= 0) {
    for (let c = 0; c < 4; c++) state.orientations[joint * 4 + c] = memory.orientations[joint * 4 + c];
    state.qc[joint] = lost ? 0 : INFERRED_CONFIDENCE;
  }
}
