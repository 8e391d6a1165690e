import { formatFrameLine, formatHeaderLine } from '../recording/formatRecording';
import type { RecordedFrame } from '../recording/recordingTypes';
import { SENSOR_JOINTS } from '../skeleton/sensorJoints';

/** Most frames one take keeps: 30 minutes at 30 fps (about 60 MB of text); recording stops there. */
export const MAX_TAKE_FRAMES = 30 * 60 * 30;

/**
 * Records what a source in the page sends on (skeleton-recording v1: after privacy, so a
 * take made in privacy mode holds only head and arms): frames are kept as lines, times start
 * at 0 with the first frame and never go back, frame numbers count from 0. Pure: the page
 * turns text() into a download.
 */
export class TakeRecorder {
  private readonly lines: string[] = [];
  private firstT = Number.NaN;
  private lastT = 0;
  private readonly source: string;

  /** @param source the header's `source` text (what made the take). */
  constructor(source: string) {
    this.source = source;
  }

  get frames(): number {
    return this.lines.length;
  }

  /** True once MAX_TAKE_FRAMES are kept; later frames are not. */
  get full(): boolean {
    return this.lines.length >= MAX_TAKE_FRAMES;
  }

  /** Keeps one frame as sent (its users already filtered and privacy applied). */
  add(frame: RecordedFrame): void {
    if (this.full) return;
    if (Number.isNaN(this.firstT)) this.firstT = frame.t;
    const t = Math.max(this.lastT, frame.t - this.firstT);
    this.lastT = t;
    this.lines.push(formatFrameLine({ t, frame: this.lines.length, users: frame.users }, { includeTruth: false }));
  }

  /** The take as a .skel.jsonl text; fps is the take's own mean rate. */
  text(): string {
    const seconds = this.lastT / 1000;
    const fps = this.lines.length > 1 && seconds > 0 ? Number(((this.lines.length - 1) / seconds).toFixed(2)) : 30;
    const header = formatHeaderLine({ format: 'skeleton-recording', version: 1, fps, units: 'mm', joints: SENSOR_JOINTS, source: this.source });
    return [header, ...this.lines].join('\n') + '\n';
  }
}
