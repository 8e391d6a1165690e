import type { SensorFrame } from '../synthesis/sensorFrame';

/**
 * A baseline of the evaluation (../shared/spec/evaluation.md): a per-frame rule that turns the
 * sensor frame into the 15 predicted joint positions (`standing` reads one pose made from the
 * database at load; none searches it). Baselines take every
 * present joint with pc > 0 from the sensor (they never reject one).
 */
export interface BaselineMethod {
  /** Method name in the report. */
  readonly name: 'raw' | 'hold' | 'rest' | 'standing';
  /** [15×3] mm, sensor space: the prediction of the last frame. */
  readonly predicted: Float32Array;
  /** One frame; allocates nothing. */
  processFrame(frame: SensorFrame): void;
  /** Forgets everything (a new recording). */
  reset(): void;
}
