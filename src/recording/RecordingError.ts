import { CodedError } from '../errors/CodedError';

/**
 * Stable codes of skeleton-recording v1 errors. Callers branch on `code`, never on the message.
 *
 *   EMPTY          the file (or text) has no header line at all
 *   BAD_JSON       a line is not one JSON object (also: an empty line)
 *   BAD_HEADER     line 1 is not a valid v1 header
 *   BAD_FIELD      a frame field has the wrong type, range or shape, or is unknown
 *   NOT_MONOTONIC  a frame's `t` is smaller than the previous frame's
 *   NOT_FOUND      the file does not exist
 *   READ_FAILED    the file exists but could not be read (permissions, a directory, I/O)
 *   LINE_TOO_LONG  a line is longer than the reader accepts (MAX_RECORDING_LINE_BYTES)
 *   WRITE_FAILED   the writer could not create or write its file
 */
export type RecordingErrorCode = 'EMPTY' | 'BAD_JSON' | 'BAD_HEADER' | 'BAD_FIELD' | 'NOT_MONOTONIC' | 'NOT_FOUND' | 'READ_FAILED' | 'LINE_TOO_LONG' | 'WRITE_FAILED';

/** Where a value came from: file name (as given by the caller), 1-based line, field path prefix. */
export interface RecordingLocation {
  file?: string;
  line?: number;
}

/**
 * A recording that does not follow the spec. The message names file, line and field, e.g.
 * `take.skel.jsonl:812: users[0].joints[4]: expected 9 numbers or null`.
 */
export class RecordingError extends CodedError<RecordingErrorCode> {
  /** File name as given to the reader, or undefined for a bare string. */
  readonly file: string | undefined;
  /** 1-based line number, or undefined when not known. */
  readonly line: number | undefined;
  /** Field path inside the line (`users[0].joints[4]`), or '' when the whole line is at fault. */
  readonly field: string;
  /** What is wrong, without the location. */
  readonly reason: string;

  constructor(code: RecordingErrorCode, location: RecordingLocation, field: string, reason: string) {
    super('RecordingError', code, formatRecordingErrorMessage(location, field, reason));
    this.file = location.file;
    this.line = location.line;
    this.field = field;
    this.reason = reason;
  }
}

/** `file:line: field: reason`, leaving out the parts that are not known. */
export function formatRecordingErrorMessage(location: RecordingLocation, field: string, reason: string): string {
  let where = location.file ?? '';
  if (location.line !== undefined) where = where === '' ? `line ${location.line}` : `${where}:${location.line}`;
  const parts: string[] = [];
  if (where !== '') parts.push(where);
  if (field !== '') parts.push(field);
  parts.push(reason);
  return parts.join(': ');
}
