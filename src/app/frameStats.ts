import { LatencySamples } from './latencySamples';
import { RollingMean } from './rollingMean';

/** Display frames the means run over (about half a second at 60 Hz). */
const WINDOW_FRAMES = 30;
/** Frame times kept to count frames per second. */
const FPS_HISTORY = 240;

/** One reading of the stats, all in ms except fps. NaN when not measured yet. */
export interface StatsSnapshot {
  /** Display frames in the last second. */
  readonly fps: number;
  /** performance.now() at display − receivedAt of the pose shown (main-thread clock). */
  readonly frameAgeMs: number;
  /** Date.now() at display − the bridge's sentAt (wall clock, same machine or synced clocks). */
  readonly wireAgeMs: number;
  /** Worker time per frame. */
  readonly workerMs: number;
  /** Main-thread time in the render callback (apply pose + render). */
  readonly mainThreadMs: number;
  /** Poses that reached the main thread. */
  readonly posesReceived: number;
  /** Display frames that applied a worker pose. */
  readonly framesPosed: number;
  /** performance.now() when the first display frame that applied a worker pose had been drawn (its render returned), or null. */
  readonly firstPosedFrameAt: number | null;
  /**
   * Main-thread ms summed over all posed frames and over applying poses as they arrive
   * (per-frame mean = Δtotal / ΔframesPosed).
   */
  readonly mainThreadMsTotal: number;
  /** Date.now() − sentAt when a pose had been applied to the avatar (on arrival): p50 and p99 of the recent ones. */
  readonly sensorToPoseP50Ms: number;
  readonly sensorToPoseP99Ms: number;
  /** Of that, the worker's round trip (frame posted → pose back on the main thread): p50 and p99. */
  readonly workerRoundTripP50Ms: number;
  readonly workerRoundTripP99Ms: number;
}

/**
 * Measurements for the stats panel, the debug hook and the page benchmark. The per-frame
 * methods allocate nothing.
 */
export class FrameStats {
  private readonly frameTimes = new Float64Array(FPS_HISTORY);
  private frameNext = 0;
  private frameCount = 0;
  private lastFrameAt = 0;
  private readonly frameAge = new RollingMean(WINDOW_FRAMES);
  private readonly wireAge = new RollingMean(WINDOW_FRAMES);
  private readonly worker = new RollingMean(WINDOW_FRAMES);
  private readonly mainThread = new RollingMean(WINDOW_FRAMES);
  /** Main-thread ms summed over every posed frame and pose applied on arrival, for the benchmark (difference two readings). */
  mainThreadMsTotal = 0;
  /** Sensor-to-pose latency: bridge send → the pose applied to the avatar. */
  readonly sensorToPose = new LatencySamples(4096);
  /** Main-thread receipt of the frame → the pose back from the worker, ms. */
  readonly workerRoundTrip = new LatencySamples(4096);
  posesReceived = 0;
  framesPosed = 0;
  firstPosedFrameAt: number | null = null;

  /**
   * A pose arrived from the worker.
   *
   * @param roundTripMs performance.now() at arrival − the frame's receivedAt.
   */
  notePose(workerMs: number, roundTripMs: number): void {
    this.posesReceived++;
    this.worker.add(workerMs);
    this.workerRoundTrip.add(roundTripMs);
  }

  /**
   * A pose was applied to the avatar as it arrived.
   *
   * @param sentAt the bridge's Date.now() when it sent the frame, if known.
   * @param wallNow Date.now() once the pose was applied.
   * @param mainThreadMs time spent applying it (counted with the frames' main-thread time).
   */
  notePoseShown(sentAt: number | undefined, wallNow: number, mainThreadMs: number): void {
    if (sentAt !== undefined) this.sensorToPose.add(wallNow - sentAt);
    this.mainThreadMsTotal += mainThreadMs;
  }

  /**
   * A display frame ended.
   *
   * @param now performance.now() at the start of the frame.
   * @param mainThreadMs time spent in the frame callback.
   * @param posed whether a worker pose was applied.
   * @param receivedAt receivedAt of the pose shown (performance.now() ms), when posed.
   * @param wireAgeMs Date.now() − sentAt of the pose shown, or NaN.
   */
  noteFrame(now: number, mainThreadMs: number, posed: boolean, receivedAt: number, wireAgeMs: number): void {
    this.frameTimes[this.frameNext] = now;
    this.frameNext = (this.frameNext + 1) % FPS_HISTORY;
    if (this.frameCount < FPS_HISTORY) this.frameCount++;
    this.lastFrameAt = now;
    this.mainThread.add(mainThreadMs);
    if (!posed) return;
    // Drawn: the frame callback, render included, has returned.
    if (this.firstPosedFrameAt === null) this.firstPosedFrameAt = now + mainThreadMs;
    this.framesPosed++;
    this.mainThreadMsTotal += mainThreadMs;
    this.frameAge.add(now - receivedAt);
    this.wireAge.add(wireAgeMs);
  }

  /** Display frames within the second before the last frame. */
  get fps(): number {
    let count = 0;
    for (let i = 0; i < this.frameCount; i++) if (this.lastFrameAt - this.frameTimes[i] < 1000) count++;
    return count;
  }

  /** Allocates: for the panel (a few times a second) and the debug hook. */
  snapshot(): StatsSnapshot {
    return {
      fps: this.fps,
      frameAgeMs: this.frameAge.mean,
      wireAgeMs: this.wireAge.mean,
      workerMs: this.worker.mean,
      mainThreadMs: this.mainThread.mean,
      posesReceived: this.posesReceived,
      framesPosed: this.framesPosed,
      firstPosedFrameAt: this.firstPosedFrameAt,
      mainThreadMsTotal: this.mainThreadMsTotal,
      sensorToPoseP50Ms: this.sensorToPose.percentile(50),
      sensorToPoseP99Ms: this.sensorToPose.percentile(99),
      workerRoundTripP50Ms: this.workerRoundTrip.percentile(50),
      workerRoundTripP99Ms: this.workerRoundTrip.percentile(99),
    };
  }
}
