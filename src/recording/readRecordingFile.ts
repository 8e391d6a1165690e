import { open, type FileHandle } from 'node:fs/promises';
import { createInterface, type Interface } from 'node:readline';
import { pipeline, Transform } from 'node:stream';
import { RecordingError } from './RecordingError';
import { MAX_RECORDING_LINE_BYTES, parseFrameLine, parseHeaderLine } from './parseRecordingLine';
import type { RecordedFrame, RecordingHeader } from './recordingTypes';

/**
 * Streaming reader of skeleton-recording v1 files (Node only). The header is read and checked
 * when the file is opened; frames are then read one line at a time, so memory does not grow
 * with the length of the file, nor with the length of a line: one longer than maxLineBytes is
 * refused (LINE_TOO_LONG) before it is held. Every line is validated; the first bad one throws.
 */

export interface OpenRecordingOptions {
  /** Longest accepted line, bytes, without its line break. Default MAX_RECORDING_LINE_BYTES (1 MiB). */
  maxLineBytes?: number;
}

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

const LF = 0x0a;
const CR = 0x0d;

/**
 * Passes bytes through until a line (split where readline splits: LF, CR LF or a lone CR) grows
 * past `maxLineBytes`, then fails with LINE_TOO_LONG naming that line. Bytes before it pass, so
 * the lines in front are read (and judged) first.
 */
function limitLineLength(file: string, maxLineBytes: number): Transform {
  let line = 1;
  let lineBytes = 0;
  let previousWasCr = false;
  return new Transform({
    transform(chunk: Buffer, _encoding, done) {
      let nextLf = chunk.indexOf(LF);
      let nextCr = chunk.indexOf(CR);
      for (let at = 0; at < chunk.length; ) {
        const next = nextLf < 0 ? nextCr : nextCr < 0 ? nextLf : Math.min(nextLf, nextCr);
        const end = next < 0 ? chunk.length : next;
        if (end > at) {
          lineBytes += end - at;
          previousWasCr = false;
        }
        if (lineBytes > maxLineBytes) {
          this.push(chunk.subarray(0, Math.max(0, end - lineBytes)));
          done(new RecordingError('LINE_TOO_LONG', { file, line }, '', `line is longer than ${maxLineBytes} bytes; every line must be one frame, and a frame is a few kilobytes`));
          return;
        }
        if (next < 0) break;
        const isCr = next === nextCr;
        if (isCr || !previousWasCr) line++;
        previousWasCr = isCr;
        lineBytes = 0;
        at = next + 1;
        if (isCr) nextCr = chunk.indexOf(CR, at);
        else nextLf = chunk.indexOf(LF, at);
      }
      done(null, chunk);
    },
  });
}

/** Opens a recording and reads its header. Rejects with RecordingError (NOT_FOUND, EMPTY, BAD_HEADER, LINE_TOO_LONG, ...). */
export async function openRecording(file: string, options: OpenRecordingOptions = {}): Promise<RecordingStream> {
  let handle: FileHandle;
  try {
    handle = await open(file, 'r');
  } catch (error) {
    throw toReadError(file, error);
  }
  const input = handle.createReadStream();
  const limited = limitLineLength(file, options.maxLineBytes ?? MAX_RECORDING_LINE_BYTES);
  // Errors of either stream reach the line iterator through `limited`; the callback has nothing to add.
  pipeline(input, limited, () => undefined);
  const lines: Interface = createInterface({ input: limited, crlfDelay: Infinity });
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
      throw error instanceof RecordingError ? error : toReadError(file, error);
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
export async function readRecordingFile(file: string, options: OpenRecordingOptions = {}): Promise<{ header: RecordingHeader; frames: RecordedFrame[] }> {
  const recording = await openRecording(file, options);
  const frames: RecordedFrame[] = [];
  for await (const frame of recording) frames.push(frame);
  return { header: recording.header, frames };
}
