import { CodedError } from '../errors/CodedError';

/** Stable codes for motion import failures. */
export type MotionImportErrorCode = 'BVH_PARSE_FAILED' | 'BVH_MISSING_JOINT' | 'BVH_NO_FRAMES' | 'BVH_BAD_FRAME_RATE' | 'BVH_ROOT_OUT_OF_RANGE';

/** An error while importing motion capture; `message` names the file and what to do. */
export class MotionImportError extends CodedError<MotionImportErrorCode> {
  constructor(code: MotionImportErrorCode, message: string) {
    super('MotionImportError', code, message);
  }
}
