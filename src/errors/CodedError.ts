/**
 * An error with a stable `code` callers branch on, and a message that says what is wrong and
 * what to do. Each module has its own subclass (SegmentDatabaseError, RecordingError, …) with its
 * own union of codes; `name` is the subclass's name.
 */
export class CodedError<Code extends string> extends Error {
  readonly code: Code;
  constructor(name: string, code: Code, message: string, options?: { cause?: unknown }) {
    super(message, options);
    this.name = name;
    this.code = code;
  }
}
