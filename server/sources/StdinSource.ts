import type { Readable } from 'node:stream';
import { RecordingError } from '../../src/recording/RecordingError';
import { MAX_RECORDING_LINE_BYTES, parseRecordingLine } from '../../src/recording/parseRecordingLine';
import type { RecordingHeader } from '../../src/recording/recordingTypes';
import { guardEvents, SourceError, sourceHeader, type SkeletonSource, type SkeletonSourceEvents } from './SkeletonSource';

/**
 * Frames piped in as JSON lines in the skeleton-recording v1 format. The first line may be
 * the header or directly a frame. A bad line (invalid JSON, an invalid field, a `t` smaller
 * than the previous frame's, a line longer than maxLineBytes) is reported through onError
 * with its line number and skipped; the source never throws on input.
 */
export interface StdinSourceOptions {
  /** Stream to read; default process.stdin. */
  input?: Readable;
  /** Name used in error messages (`stdin:12: users[0].id: ...`). Default 'stdin'. */
  name?: string;
  /** Longest accepted line, bytes; longer lines are skipped. Default MAX_RECORDING_LINE_BYTES (1 MiB), as for files. */
  maxLineBytes?: number;
}

const NEWLINE = 0x0a;

/** Creates a source reading recording-format lines from stdin (or `options.input`). */
export function createStdinSource(options: StdinSourceOptions = {}): SkeletonSource {
  const input = options.input ?? process.stdin;
  const name = options.name ?? 'stdin';
  const maxLineBytes = options.maxLineBytes ?? MAX_RECORDING_LINE_BYTES;
  let header: RecordingHeader = sourceHeader(name);
  let running = false;
  let detach: (() => void) | undefined;

  return {
    get header() {
      return header;
    },
    async start(given: SkeletonSourceEvents): Promise<void> {
      if (running) return;
      running = true;
      const events = guardEvents(given);
      let lineNumber = 0;
      let previousT: number | undefined;
      // Bytes of the line being assembled; split on '\n' bytes, which never occur inside a UTF-8 sequence.
      let pending: Buffer[] = [];
      let pendingBytes = 0;
      let overlong = false;

      const handleLine = (bytes: Buffer): void => {
        lineNumber++;
        const location = { file: name, line: lineNumber };
        if (overlong) {
          overlong = false;
          events.onError(new SourceError('SOURCE_INVALID', `${name}:${lineNumber}: line longer than ${maxLineBytes} bytes, skipped`));
          return;
        }
        const text = bytes.toString('utf8');
        if (text.trim() === '') return;
        let parsed: ReturnType<typeof parseRecordingLine>;
        try {
          parsed = parseRecordingLine(text, { ...location, previousT });
        } catch (error) {
          const message = error instanceof RecordingError ? error.message : `${name}:${lineNumber}: ${String(error)}`;
          events.onError(new SourceError('SOURCE_INVALID', `${message} (line skipped)`));
          return;
        }
        if (parsed.kind === 'header') {
          if (lineNumber === 1) header = parsed.header;
          else events.onError(new SourceError('SOURCE_INVALID', `${name}:${lineNumber}: format: a header is only allowed on line 1 (line skipped)`));
          return;
        }
        previousT = parsed.frame.t;
        events.onFrame(parsed.frame);
      };

      const onData = (chunk: Buffer | string): void => {
        let data = typeof chunk === 'string' ? Buffer.from(chunk, 'utf8') : chunk;
        for (let newline = data.indexOf(NEWLINE); newline !== -1; newline = data.indexOf(NEWLINE)) {
          const tail = data.subarray(0, newline);
          if (!overlong && pendingBytes + tail.length <= maxLineBytes) pending.push(tail);
          else overlong = true;
          handleLine(pending.length === 1 ? pending[0] : Buffer.concat(pending));
          pending = [];
          pendingBytes = 0;
          data = data.subarray(newline + 1);
        }
        if (data.length === 0) return;
        if (overlong || pendingBytes + data.length > maxLineBytes) {
          // Keep nothing of an overlong line: memory stays bounded whatever arrives.
          overlong = true;
          pending = [];
          pendingBytes = 0;
        } else {
          // Copy: the stream may reuse the chunk's memory.
          pending.push(Buffer.from(data));
          pendingBytes += data.length;
        }
      };
      const onEnd = (): void => {
        if (pendingBytes > 0 || overlong) handleLine(Buffer.concat(pending));
        pending = [];
        pendingBytes = 0;
        stopListening();
        running = false;
        events.onEnd();
      };
      const onError = (error: Error): void => {
        events.onError(new SourceError('SOURCE_FAILED', `${name}: read failed (${error.message})`));
      };
      const stopListening = (): void => {
        input.off('data', onData);
        input.off('end', onEnd);
        input.off('error', onError);
      };
      detach = stopListening;
      input.on('data', onData);
      input.on('end', onEnd);
      input.on('error', onError);
    },
    async stop(): Promise<void> {
      if (!running) return;
      running = false;
      detach?.();
      detach = undefined;
      input.pause();
    },
  };
}
