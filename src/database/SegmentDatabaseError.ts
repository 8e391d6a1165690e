import { CodedError } from '../errors/CodedError';

/** Stable codes for a segment database that cannot be used. */
export type SegmentDatabaseErrorCode = 'BAD_MAGIC' | 'BAD_VERSION' | 'TRUNCATED' | 'BAD_BLOCK' | 'MISSING_BLOCK' | 'BAD_SKELETON' | 'BAD_VALUE';

/** Thrown by the segment database reader; never log and carry on with a corrupt asset. */
export class SegmentDatabaseError extends CodedError<SegmentDatabaseErrorCode> {
  constructor(code: SegmentDatabaseErrorCode, message: string) {
    super('SegmentDatabaseError', code, message);
  }
}
