import { open, type FileHandle } from 'node:fs/promises';
import { createInterface, type Interface } from 'node:readline';
import { RecordingError } from './RecordingError';
import { parseFrameLine, parseHeaderLine } from './parseRecordingLine';
import type { RecordedFrame, RecordingHeader } from './recordingTypes';

/**
 * Streaming reader of skeleton-recording v1 files (Node only). The header is read and checked
 * when the file is opened; frames are then read one line at a time, so memory does not grow
 * with the length of the file. Every line is validated; the first bad one throws.
 */

/** An open recording: its header, and its frames as an async iterable (iterate once). */
export interface RecordingStream extends AsyncIterable<RecordedFrame> {
  readonly file: string;
  readonly header: RecordingHeader;
  /** Closes the file early; iterating to the end or breaking out of `for await` also closes it. */
  close(): Promise<void>;
}

function toReadError(file: string, error: unknown): RecordingError {
  const code = (error as NodeJS.ErrnoException | undefined)?.code;
  if (code === 'ENOENT') return new RecordingError('NOT_FOUND', { file }, '', 'file not found');
  const detail = error instanceof Error ? error.message : String(error);
  return new RecordingError('READ_FAILED', { file }, '', `cannot read the file (${detail})`);
}

/** Opens a recording and reads its header. Rejects with RecordingError (NOT_FOUND, EMPTY, BAD_HEADER, ...). */
export async function openRecording(file: string): Promise<RecordingStream> {
  let handle: FileHandle;
  try {
    handle = await open(file, 'r');
  } catch (error) {
    throw toReadError(file, error);
  }
  const input = handle.createReadStream({ encoding: 'utf8' });
  const lines: Interface = createInterface({ input, crlfDelay: Infinity });
  const iterator = lines[Symbol.asyncIterator]();
  let closed = false;
  const close = async (): Promise<void> => {
    if (closed) return;
    closed = true;
    lines.close();
    input.destroy();
    // Destroying the stream closes the handle (autoClose); closing twice is reported as EBADF.
    await new Promise<void>((resolve) => (input.closed ? resolve() : input.once('close', () => resolve())));
  };
  const next = async (): Promise<IteratorResult<string>> => {
    try {
      return await iterator.next();
    } catch (error) {
      await close();
      throw toReadError(file, error);
    }
  };

  const first = await next();
  if (first.done === true) {
    await close();
    throw new RecordingError('EMPTY', { file, line: 1 }, '', 'file is empty; line 1 must be the header');
  }
  let header: RecordingHeader;
  try {
    header = parseHeaderLine(first.value, { file, line: 1 });
  } catch (error) {
    await close();
    throw error;
  }

  async function* frames(): AsyncGenerator<RecordedFrame> {
    let line = 1;
    let previousT: number | undefined;
    try {
      for (;;) {
        const result = await next();
        if (result.done === true) return;
        line++;
        const frame = parseFrameLine(result.value, { file, line, previousT });
        previousT = frame.t;
        yield frame;
      }
    } finally {
      await close();
    }
  }

  let iterated = false;
  return {
    file,
    header,
    close,
    [Symbol.asyncIterator](): AsyncIterator<RecordedFrame> {
      if (iterated) throw new Error(`${file}: a RecordingStream can be iterated only once`);
      iterated = true;
      return frames();
    },
  };
}

/** Reads a whole recording into memory (tests, evaluation). Rejects with the first RecordingError. */
export async function readRecordingFile(file: string): Promise<{ header: RecordingHeader; frames: RecordedFrame[] }> {
  const recording = await openRecording(file);
  const frames: RecordedFrame[] = [];
  for await (const frame of recording) frames.push(frame);
  return { header: recording.header, frames };
}
