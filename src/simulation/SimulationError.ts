import { CodedError } from '../errors/CodedError';

/**
 * Stable codes of simulator errors. Callers (the CLI, tests) branch on `code`, never on the message.
 *
 *   BAD_SEED          the seed is not a whole number in 0..4294967295
 *   UNKNOWN_SCENARIO  the scenario name is not one of SCENARIO_NAMES
 *   UNKNOWN_PROFILE   the sensor profile name is not one of SENSOR_PROFILE_NAMES
 *   BAD_OPTION        an option is missing, malformed or out of range (distance, rate, fps, people, ...)
 *   BAD_WINDOW        --start/--duration select no frames of the clip (or of a clip reused for several people)
 *   INPUT_NOT_FOUND   the BVH file does not exist or cannot be read
 *   OUTPUT_FAILED     the output file cannot be created or written
 */
export type SimulationErrorCode = 'BAD_SEED' | 'UNKNOWN_SCENARIO' | 'UNKNOWN_PROFILE' | 'BAD_OPTION' | 'BAD_WINDOW' | 'INPUT_NOT_FOUND' | 'OUTPUT_FAILED';

/** A simulator input that cannot be used; `message` says what is wrong and what to do. */
export class SimulationError extends CodedError<SimulationErrorCode> {
  constructor(code: SimulationErrorCode, message: string) {
    super('SimulationError', code, message);
  }
}
