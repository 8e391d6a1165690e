import type { RecordedFrame, RecordedJoint, RecordingHeader } from '../src/recording/recordingTypes';
import { guardEvents, sourceHeader, type SkeletonSource, type SkeletonSourceEvents } from './sources/SkeletonSource';

/**
 * A source that makes frames up: one user standing at z = 2000 mm, every joint swaying on a
 * sine, at a fixed rate. For benchmarks and demos without files. Each frame's `t` is the
 * emit time on `clock` minus the clock at start(), so a receiver that knows `startedAt`
 * (same clock) can tell how long the frame took to reach it.
 */
export interface SyntheticSourceOptions {
  fps?: number;
  /** Milliseconds; default performance.timeOrigin + performance.now() (wall clock, sub-ms). */
  clock?: () => number;
  /** Called after each frame with how long the consumer's onFrame took, ms (for the bridge: validation, privacy, serialisation and the send loop). */
  onEmitted?: (durationMs: number) => void;
}

export interface SyntheticSource extends SkeletonSource {
  /** Clock reading when start() was called (t = 0), ms; NaN before. */
  readonly startedAt: number;
}

/** Rest positions of the 15 joints, mm (a person facing the sensor; left at +x). */
const REST: readonly (readonly [number, number, number])[] = [
  [0, 1650, 2000], [0, 1500, 2000], [180, 1450, 2000], [-180, 1450, 2000], [420, 1450, 2000],
  [-420, 1450, 2000], [650, 1450, 2000], [-650, 1450, 2000], [0, 1150, 2000], [100, 950, 2000],
  [-100, 950, 2000], [100, 520, 2000], [-100, 520, 2000], [100, 80, 2000], [-100, 80, 2000],
];

/** Creates the synthetic source (default 30 fps). */
export function createSyntheticSource(options: SyntheticSourceOptions = {}): SyntheticSource {
  const fps = options.fps ?? 30;
  const clock = options.clock ?? (() => performance.timeOrigin + performance.now());
  const header: RecordingHeader = sourceHeader(`synthetic ${fps} fps`, fps);
  let startedAt = Number.NaN;
  let timer: NodeJS.Timeout | undefined;

  const makeFrame = (index: number, t: number): RecordedFrame => {
    const phase = (2 * Math.PI * t) / 2000;
    const joints = REST.map(([x, y, z], j): RecordedJoint => {
      const sway = 40 * Math.sin(phase + j * 0.4);
      const hasOrientation = j !== 6 && j !== 7 && j !== 13 && j !== 14;
      return [x + sway, y + sway / 4, z + sway / 2, 1, 0, Math.sin(phase / 2) * 0.1, 0, Math.cos(phase / 2), hasOrientation ? 1 : 0];
    });
    return { t, frame: index, users: [{ id: 1, state: 'tracked', joints }] };
  };

  return {
    header,
    get startedAt() {
      return startedAt;
    },
    async start(given: SkeletonSourceEvents): Promise<void> {
      const events = guardEvents(given);
      startedAt = clock();
      const interval = 1000 / fps;
      let index = 0;
      // Deadlines from the start time: the rate does not drift with timer lateness.
      const tick = (): void => {
        const t = clock() - startedAt;
        events.onFrame(makeFrame(index, t));
        options.onEmitted?.(clock() - startedAt - t);
        index++;
        timer = setTimeout(tick, Math.max(0, index * interval - (clock() - startedAt)));
      };
      timer = setTimeout(tick, 0);
    },
    async stop(): Promise<void> {
      if (timer !== undefined) clearTimeout(timer);
      timer = undefined;
    },
  };
}
