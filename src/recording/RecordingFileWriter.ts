import { createWriteStream, type WriteStream } from 'node:fs';
import { RecordingError } from './RecordingError';
import { formatFrameLine, formatHeaderLine, roundTime } from './formatRecording';
import type { RecordedFrame, RecordingHeader } from './recordingTypes';
import { validateFrame, validateHeader } from './validateRecording';

/**
 * Writes a skeleton-recording v1 file (Node only). Every frame is validated before it is
 * written and `t` must not decrease, so the file is always one the reader accepts.
 */
export interface RecordingFileWriter {
  readonly file: string;
  /** Frames written so far. */
  readonly framesWritten: number;
  /** Appends one frame. Throws RecordingError (BAD_FIELD, NOT_MONOTONIC) and writes nothing if it is invalid. */
  write(frame: RecordedFrame): void;
  /** Flushes and closes the file. Rejects with the first write error, if any. Safe to call twice. */
  close(): Promise<void>;
}

/** Creates (truncates) `file` and writes the header line. Rejects with RecordingError WRITE_FAILED if it cannot be opened. */
export async function createRecordingFileWriter(file: string, header: RecordingHeader): Promise<RecordingFileWriter> {
  // Checking the header through the reader's validator keeps writer and reader in agreement.
  const checkedHeader = validateHeader(JSON.parse(formatHeaderLine(header)), { file, line: 1 });
  const stream: WriteStream = createWriteStream(file, { flags: 'w', encoding: 'utf8' });
  await new Promise<void>((resolve, reject) => {
    stream.once('open', () => resolve());
    stream.once('error', (error) => reject(new RecordingError('WRITE_FAILED', { file }, '', `cannot create the file (${error.message})`)));
  });
  let writeError: Error | undefined;
  stream.on('error', (error) => {
    writeError ??= error;
  });
  stream.write(formatHeaderLine(checkedHeader) + '\n');

  let framesWritten = 0;
  let previousT: number | undefined;
  let closing: Promise<void> | undefined;
  return {
    file,
    get framesWritten() {
      return framesWritten;
    },
    write(frame: RecordedFrame): void {
      if (closing !== undefined) throw new Error(`${file}: write after close`);
      const line = framesWritten + 2;
      const checked = validateFrame(frame, { file, line }, {});
      // Compare rounded times: rounding is monotonic, so valid input stays non-decreasing.
      const t = roundTime(checked.t);
      if (previousT !== undefined && t < previousT) {
        throw new RecordingError('NOT_MONOTONIC', { file, line }, 't', `${t} is smaller than the previous frame's t (${previousT})`);
      }
      previousT = t;
      stream.write(formatFrameLine(checked) + '\n');
      framesWritten++;
    },
    close(): Promise<void> {
      closing ??= new Promise<void>((resolve, reject) => {
        stream.end((error?: Error | null) => {
          const failure = writeError ?? error ?? undefined;
          if (failure !== undefined) reject(new RecordingError('WRITE_FAILED', { file }, '', `write failed (${failure.message})`));
          else resolve();
        });
      });
      return closing;
    },
  };
}
