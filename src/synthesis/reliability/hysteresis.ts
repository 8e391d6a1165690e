import { SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';

/**
 * Cue (f), hysteresis: decisions must not flicker. A joint leaves "reliable" as soon as its score
 * reaches 1 (or it stops being a candidate), and comes back only after `returnFrames`
 * consecutive frames whose score stays under `returnLevel` (< 1), so a score hovering around the
 * threshold keeps the joint out instead of toggling it every frame. A joint the tracker lost
 * and found again needs `reacquireFrames` passing frames instead (the cues judge it from its
 * first frame back; a lost-and-found joint is not suspect for having been lost). A joint whose failure was
 * explained away this frame (a jump that came back, a swap undone: `cleared`) needs no waiting:
 * the event that ended the failure is itself the evidence.
 */
export interface HysteresisSettings {
  /** Passing frames needed after a cue failed the joint. */
  readonly returnFrames: number;
  /** Passing frames needed after the tracker lost the joint (unusable or inferred). */
  readonly reacquireFrames: number;
  /** Score under which a frame counts as passing (< 1). */
  readonly returnLevel: number;
}

export class Hysteresis {
  /** [15] 1 = reliable (the output). */
  readonly reliable = new Uint8Array(SENSOR_JOINT_COUNT);
  /** [15] consecutive passing frames while unreliable. */
  readonly passes = new Int32Array(SENSOR_JOINT_COUNT);
  /** [15] 1 when the joint's last failure was a cue's (not a tracking loss). */
  readonly failedByCue = new Uint8Array(SENSOR_JOINT_COUNT);

  constructor() {
    this.reset();
  }

  /** Every joint starts reliable: the first frame's candidates need only pass their cues. */
  reset(): void {
    this.reliable.fill(1);
    this.passes.fill(0);
    this.failedByCue.fill(0);
  }

  /**
   * Advances one frame. `candidate` [15] 1 where the joint is present at full confidence,
   * `score` [15] the combined cue score (≥ 1 = fails), `cleared` [15] 1 where a failure was
   * explained away this frame. Returns `reliable`.
   */
  update(candidate: Uint8Array, score: Float32Array, cleared: Uint8Array, settings: HysteresisSettings): Uint8Array {
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      if (candidate[j] !== 1) {
        this.reliable[j] = 0;
        this.passes[j] = 0;
        this.failedByCue[j] = 0;
        continue;
      }
      if (!(score[j] < 1)) {
        this.reliable[j] = 0;
        this.passes[j] = 0;
        this.failedByCue[j] = 1;
        continue;
      }
      if (this.reliable[j] === 1) continue;
      this.passes[j] = score[j] < settings.returnLevel ? this.passes[j] + 1 : 0;
      const needed = this.failedByCue[j] === 1 ? settings.returnFrames : settings.reacquireFrames;
      if (this.passes[j] >= needed || (cleared[j] === 1 && score[j] < settings.returnLevel)) this.reliable[j] = 1;
    }
    return this.reliable;
  }
}
