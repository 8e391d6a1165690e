import { createRecordingFileWriter, type RecordingFileWriter } from '../src/recording/RecordingFileWriter';
import type { RecordedFrame, RecordingHeader } from '../src/recording/recordingTypes';
import { createThrottledLog, type Log } from './log';

/**
 * The bridge's --record: writes the frames the local source produced, after the privacy
 * filter, as a skeleton-recording v1 file. The file is opened at the first frame, so a
 * source that learns its header from its input (stdin) records that header. `t` is rebased
 * to the first recorded frame and `frame` counts from 0, as the format asks.
 */
export interface Recorder {
  readonly file: string;
  readonly framesWritten: number;
  /** Queues one frame for writing; never throws (failures are logged and the frame skipped). */
  write(frame: RecordedFrame): void;
  /** Writes what is queued and closes the file. Safe to call twice. */
  close(): Promise<void>;
}

/** Frames kept while the file is being opened (about 10 s at 30 fps); later ones are dropped and logged. */
const MAX_FRAMES_WHILE_OPENING = 300;

/** Creates a recorder for `file`; `header` is read at the first frame; `privacy` is noted in the header. */
export function createRecorder(file: string, header: () => RecordingHeader, privacy: boolean, log: Log): Recorder {
  const warn = createThrottledLog(log);
  let writer: RecordingFileWriter | undefined;
  let opening: Promise<void> | undefined;
  let failed = false;
  let closed: Promise<void> | undefined;
  const waiting: RecordedFrame[] = [];
  let firstT: number | undefined;
  let nextIndex = 0;

  const writeNow = (target: RecordingFileWriter, frame: RecordedFrame): void => {
    try {
      target.write(frame);
    } catch (error) {
      warn(`record: frame skipped: ${error instanceof Error ? error.message : String(error)}`);
    }
  };

  const open = (): Promise<void> => {
    const sourceHeader = header();
    const recordedHeader: RecordingHeader = {
      ...sourceHeader,
      extra: { ...sourceHeader.extra, privacy, recordedBy: 'hoten bridge --record' },
    };
    return createRecordingFileWriter(file, recordedHeader).then(
      (created) => {
        writer = created;
        for (const frame of waiting.splice(0)) writeNow(created, frame);
      },
      (error: unknown) => {
        failed = true;
        waiting.length = 0;
        log(`record: ${error instanceof Error ? error.message : String(error)}; not recording`);
      },
    );
  };

  return {
    file,
    get framesWritten() {
      return writer?.framesWritten ?? 0;
    },
    write(frame: RecordedFrame): void {
      if (failed || closed !== undefined) return;
      firstT ??= frame.t;
      const rebased: RecordedFrame = { t: frame.t - firstT, frame: nextIndex++, users: frame.users };
      if (writer !== undefined) return writeNow(writer, rebased);
      opening ??= open();
      if (waiting.length < MAX_FRAMES_WHILE_OPENING) waiting.push(rebased);
      else warn('record: file still opening, frame dropped');
    },
    close(): Promise<void> {
      closed ??= (async () => {
        await opening;
        if (writer === undefined) return;
        try {
          await writer.close();
          log(`record: ${writer.framesWritten} frames written to ${file}`);
        } catch (error) {
          log(`record: ${error instanceof Error ? error.message : String(error)}`);
        }
      })();
      return closed;
    },
  };
}
