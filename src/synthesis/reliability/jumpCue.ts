import { SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';
import { jointNoiseSigma } from './depthNoise';

/**
 * Cue (b), position continuity: a joint that moves, relative to the body, further in one frame
 * than the stored motion ever moves it has jumped (a tracker glitch, or a left/right swap,
 * which makes two joints jump at once). A jump is remembered: the joint stays failed until it
 * comes back: either one frame's step jumps back (at least half the jump's size, pointing
 * against it: the limb may have moved meanwhile) or the joint is back within `returnFraction`
 * of the jump from where it was before (relative to the body); if it never comes back, for at
 * most `maxFrames` frames (the tracker may have re-locked on the real joint).
 *
 * Only a joint that has been reliable for the last `referenceFrames` frames can start a jump:
 * after an occlusion (or at the start) the first real position is a big step from a drifting,
 * frozen or glitched report, and is not a jump of the joint now seen.
 *
 * Layout: positions [15×3] metres (canonical), bodyCentre [3] metres (any body point moving
 * with the body, e.g. the median of the core joints), state arrays [15] or [15×3].
 */
export interface JumpSettings {
  /** [15] p99.9 displacement of each joint per database frame relative to the body, metres. */
  readonly limits: Float32Array;
  /** Database frame rate (the limits are per database frame). */
  readonly limitFps: number;
  readonly margin: number;
  readonly noiseSigmas: number;
  readonly absolute: number;
  readonly returnFraction: number;
  readonly maxFrames: number;
  readonly referenceFrames: number;
}

/** Per-joint memory of jumps in progress. */
export class JumpMemory {
  /** [15] frames since the jump started; 0 = no jump in progress. */
  readonly age = new Int32Array(SENSOR_JOINT_COUNT);
  /** [15×3] joint position relative to the body centre before the jump, metres. */
  readonly before = new Float32Array(SENSOR_JOINT_COUNT * 3);
  /** [15] size of the jump, metres. */
  readonly size = new Float32Array(SENSOR_JOINT_COUNT);
  /** [15×3] the jump itself (displacement relative to the body in its first frame), metres. */
  readonly step = new Float32Array(SENSOR_JOINT_COUNT * 3);

  reset(): void {
    this.age.fill(0);
    this.before.fill(0);
    this.size.fill(0);
    this.step.fill(0);
  }
}

/**
 * Advances the jump memory by one frame and writes outScore [15]: the displacement relative to
 * the body over its limit (≥ 1 = a jump), or 2 for every frame of a jump in progress; and
 * outReturned [15] = 1 for a joint whose jump ended this frame by coming back (its failure is
 * explained away: it may be trusted again at once). Joints with exempt[j] = 1 (a left/right
 * exchange the swap cue explains) neither start nor continue a jump.
 *
 * @param candidate [15] 1 where the joint is present at full confidence now
 * @param reliableRun [15] consecutive frames (up to the previous one) each joint was reliable
 * @param previousPositions [15×3] and previousCentre [3]: last frame's positions and body centre
 * @param depth the person's distance from the sensor, metres (for the noise allowance)
 */
export function jumpCue(
  positions: Float32Array,
  centre: Float64Array,
  previousPositions: Float32Array,
  previousCentre: Float64Array,
  candidate: Uint8Array,
  reliableRun: Int32Array,
  previousCandidate: Uint8Array,
  exempt: Uint8Array,
  dt: number,
  depth: number,
  settings: JumpSettings,
  memory: JumpMemory,
  outScore: Float32Array,
  outReturned: Uint8Array,
): void {
  const framesPerLimit = dt * settings.limitFps;
  const noise = settings.noiseSigmas * jointNoiseSigma(depth);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    outScore[j] = 0;
    outReturned[j] = 0;
    if (candidate[j] !== 1 || exempt[j] === 1) {
      memory.age[j] = 0;
      continue;
    }
    const p = j * 3;
    const rx = positions[p] - centre[0];
    const ry = positions[p + 1] - centre[1];
    const rz = positions[p + 2] - centre[2];
    // What one frame of real motion may move this joint (relative to the body), metres.
    const frameLimit = Math.min(settings.absolute, settings.margin * settings.limits[j] * framesPerLimit + noise);
    if (memory.age[j] > 0) {
      const away = Math.hypot(rx - memory.before[p], ry - memory.before[p + 1], rz - memory.before[p + 2]);
      // A jump back: this frame's step is big (half the jump or more) and points against the jump.
      let back = false;
      if (previousCandidate[j] === 1) {
        const sx = rx - (previousPositions[p] - previousCentre[0]);
        const sy = ry - (previousPositions[p + 1] - previousCentre[1]);
        const sz = rz - (previousPositions[p + 2] - previousCentre[2]);
        const step = Math.hypot(sx, sy, sz);
        const along = (sx * memory.step[p] + sy * memory.step[p + 1] + sz * memory.step[p + 2]) / Math.max(1e-9, step * memory.size[j]);
        back = step >= 0.5 * memory.size[j] && along < -0.5;
      }
      const tolerance = settings.returnFraction * memory.size[j];
      if (away <= tolerance || back) {
        // Back: this frame's big step is the return, not a new jump.
        memory.age[j] = 0;
        outReturned[j] = 1;
      } else if (memory.age[j] >= settings.maxFrames) {
        // Never came back: the tracker re-locked somewhere; the other cues judge it from now on.
        memory.age[j] = 0;
      } else {
        memory.age[j]++;
        outScore[j] = 2;
      }
      continue;
    }
    if (previousCandidate[j] !== 1 || !(dt > 0)) continue;
    const bx = previousPositions[p] - previousCentre[0];
    const by = previousPositions[p + 1] - previousCentre[1];
    const bz = previousPositions[p + 2] - previousCentre[2];
    const moved = Math.hypot(rx - bx, ry - by, rz - bz);
    outScore[j] = moved / frameLimit;
    if (outScore[j] >= 1 && reliableRun[j] >= settings.referenceFrames) {
      memory.age[j] = 1;
      memory.before[p] = bx;
      memory.before[p + 1] = by;
      memory.before[p + 2] = bz;
      memory.size[j] = moved;
      memory.step[p] = rx - bx;
      memory.step[p + 1] = ry - by;
      memory.step[p + 2] = rz - bz;
    }
  }
}

/**
 * Ends the jumps in progress whose joint is consistent with its neighbours again: every length
 * edge to a candidate neighbour scores under `level` (the hysteresis' return level), and there is
 * at least one. A jump that never jumps back (a leg failure ramping out, the tracker re-locking)
 * is then no longer held for `maxFrames`: the joint is judged by the other cues from the next
 * frame on, and the hysteresis still asks for its passing frames. The jump's own first frame is
 * never released (age 1: the step itself is the evidence). Writes outReleased [15] (1 = released).
 *
 * @param edgeJoints [E×2] and lengthScore [E] the bone-length cue's edges and scores
 */
export function releaseSettledJumps(edgeJoints: Int8Array, lengthScore: Float32Array, candidate: Uint8Array, level: number, memory: JumpMemory, outReleased: Uint8Array): void {
  outReleased.fill(0);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    if (memory.age[j] < 2) continue;
    let edges = 0;
    let broken = 0;
    for (let e = 0; e < lengthScore.length; e++) {
      const a = edgeJoints[e * 2];
      const b = edgeJoints[e * 2 + 1];
      if (a !== j && b !== j) continue;
      if (candidate[a === j ? b : a] !== 1) continue;
      edges++;
      if (!(lengthScore[e] < level)) broken++;
    }
    if (edges > 0 && broken === 0) {
      memory.age[j] = 0;
      outReleased[j] = 1;
    }
  }
}
