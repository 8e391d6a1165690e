import { CodedError } from '../errors/CodedError';

/**
 * Stable codes of evaluation failures (besides RecordingError for a recording that does not
 * follow the format, and SegmentDatabaseError for a bad database). Callers branch on `code`.
 *
 *   NO_TRUTH          a frame's first user has no `truth` (the recording cannot be scored; with
 *                     --without-truth only when earlier frames had truth)
 *   PARTIAL_TRUTH     with --without-truth: a recording without truth in its first scored frame has
 *                     it in a later one (a recording has truth in every frame or in none)
 *   NO_SCORED_FRAMES  the recording has no frame with a user to score
 *   NO_SUCH_USER      --user ID: no frame of the recording has a user with that id
 *   BAD_ARGUMENT      the command line is wrong (unknown option, no recording given)
 *   BAD_DATABASE      the --database file cannot be read
 */
export type EvaluationErrorCode = 'NO_TRUTH' | 'PARTIAL_TRUTH' | 'NO_SCORED_FRAMES' | 'NO_SUCH_USER' | 'BAD_ARGUMENT' | 'BAD_DATABASE';

/** An evaluation that cannot go on; the message names the file and, where known, the line. */
export class EvaluationError extends CodedError<EvaluationErrorCode> {
  constructor(code: EvaluationErrorCode, message: string) {
    super('EvaluationError', code, message);
  }
}
