import { RecordingError } from '../../src/recording/RecordingError';
import { openRecording, type RecordingStream } from '../../src/recording/readRecordingFile';
import type { RecordedFrame, RecordingHeader } from '../../src/recording/recordingTypes';
import { guardEvents, sourceHeader, toSourceError, type SkeletonSource, type SkeletonSourceEvents } from './SkeletonSource';

/**
 * Plays a skeleton-recording v1 file with its recorded timing: each frame is emitted at its
 * `t` (ms) after the start of the loop. The whole file is validated when the source starts;
 * playback then streams the file again, so memory does not grow with its length.
 *
 * Emitted frames form one continuous stream: across loops `t` keeps increasing (each loop
 * starts one frame interval after the previous one's last frame) and `frame` keeps counting.
 */
export interface ReplaySourceOptions {
  /** Start again at the first frame after the last one. Default true. */
  loop?: boolean;
}

/** Creates a replay source for `file` (a skeleton-recording v1 path). */
export function createReplaySource(file: string, options: ReplaySourceOptions = {}): SkeletonSource {
  const loop = options.loop ?? true;
  // Until start() has read the file, the header is a placeholder naming the file.
  let header: RecordingHeader = sourceHeader(`replay of ${file}`);
  let running = false;
  let current: RecordingStream | undefined;
  let timer: NodeJS.Timeout | undefined;
  let wake: (() => void) | undefined;
  let playback: Promise<void> | undefined;

  /** Resolves at performance-clock time `due` (ms), or early when the source stops. */
  const sleepUntil = (due: number): Promise<void> =>
    new Promise<void>((resolve) => {
      const delay = due - performance.now();
      if (delay <= 0) return resolve();
      wake = resolve;
      timer = setTimeout(() => {
        wake = undefined;
        resolve();
      }, delay);
    });

  /** Reads the whole file once; returns first t, last t and the frame count, or throws RecordingError. */
  const validate = async (): Promise<{ firstT: number; lastT: number; count: number }> => {
    const recording = await openRecording(file);
    header = recording.header;
    let firstT = 0;
    let lastT = 0;
    let count = 0;
    for await (const frame of recording) {
      if (count === 0) firstT = frame.t;
      lastT = frame.t;
      count++;
    }
    if (count === 0) throw new RecordingError('EMPTY', { file, line: 2 }, '', 'the recording has a header but no frames');
    return { firstT, lastT, count };
  };

  const play = async (events: SkeletonSourceEvents, firstT: number, lastT: number): Promise<void> => {
    const frameInterval = 1000 / header.fps;
    let loopStart = performance.now();
    let loopOffset = 0;
    let frameIndex = 0;
    while (running) {
      current = await openRecording(file);
      for await (const recorded of current) {
        if (!running) break;
        const relative = recorded.t - firstT;
        await sleepUntil(loopStart + relative);
        if (!running) break;
        const frame: RecordedFrame = { t: loopOffset + relative, frame: frameIndex++, users: recorded.users };
        events.onFrame(frame);
      }
      current = undefined;
      if (!running || !loop) break;
      loopStart += lastT - firstT + frameInterval;
      loopOffset += lastT - firstT + frameInterval;
    }
  };

  return {
    get header() {
      return header;
    },
    async start(given: SkeletonSourceEvents): Promise<void> {
      if (running) return;
      const events = guardEvents(given);
      let range: { firstT: number; lastT: number; count: number };
      try {
        range = await validate();
      } catch (error) {
        throw toSourceError(error);
      }
      running = true;
      playback = play(events, range.firstT, range.lastT).then(
        () => {
          if (running) {
            running = false;
            events.onEnd();
          }
        },
        (error: unknown) => {
          // The file changed or vanished after validation: report it and end the stream.
          running = false;
          events.onError(toSourceError(error));
          events.onEnd();
        },
      );
    },
    async stop(): Promise<void> {
      running = false;
      if (timer !== undefined) clearTimeout(timer);
      wake?.();
      wake = undefined;
      await current?.close();
      await playback;
    },
  };
}
