import type { UserMessage } from '../app/messageArea';
import type { RecordedFrame } from '../recording/recordingTypes';
import { type CameraModel, LandmarkMapper } from './landmarkMapping';
import { type ModelComplexity, PoseEstimator } from './poseEstimator';

/** Where the camera source's images come from: the user's camera, or a video file played on a loop. */
export type CameraInput = { readonly kind: 'camera' } | { readonly kind: 'video'; readonly url: string };

export interface CameraSourceOptions {
  readonly modelComplexity: ModelComplexity;
  readonly horizontalFovDegrees: number;
}

/** What the source tells the page. */
export interface CameraSourceEvents {
  /**
   * One estimated frame (recording v1 form; users empty when nobody was found).
   *
   * @param capturedAt performance.now() when the image was taken from the video.
   * @param capturedWall Date.now() then (the frame's "sent" time, for the latency figures).
   */
  onFrame(frame: RecordedFrame, capturedAt: number, capturedWall: number): void;
  /**
   * Resolves once the frame just handed on has been posed (or soon after, at the latest): the
   * next estimate holds this thread for hundreds of ms, and the worker's pose must not wait
   * behind it.
   */
  posed?(): Promise<void>;
  onStatus(status: CameraStatus): void;
  onMessage(message: UserMessage): void;
}

export type CameraStatus =
  | { readonly kind: 'starting'; readonly text: string }
  | { readonly kind: 'live'; readonly text: string }
  | { readonly kind: 'failed'; readonly text: string };

/** Counters for the stats and the benchmark. */
export interface CameraCounters {
  /** Images run through the estimator. */
  processed: number;
  /** Of those, images with a person found. */
  detected: number;
  /** Estimator time of each image, ms (the newest 256). */
  readonly estimateMs: number[];
  /** Loops of a video played to the end. */
  loops: number;
}

/** Long side of the image handed to the estimator, pixels. */
export const STILL_LONG_SIDE = 640;

const VIDEO_ERRORS: Readonly<Record<number, string>> = { 1: 'the download was stopped', 2: 'a network error', 3: 'the file could not be decoded', 4: 'the address or the format is not supported' };

/**
 * The camera source: the user's camera (getUserMedia) or a video file, each image run through
 * the pose estimator as fast as it goes (one at a time; images that arrive meanwhile are not
 * queued), each result mapped to the 15 joints (LandmarkMapper) and handed on with its own
 * time: the video's time for a file, the capture time for a camera. Failures become a message
 * saying what to do; nothing throws out of it.
 */
export class CameraSource {
  readonly counters: CameraCounters = { processed: 0, detected: 0, estimateMs: [], loops: 0 };
  private readonly input: CameraInput;
  private readonly options: CameraSourceOptions;
  private readonly events: CameraSourceEvents;
  private readonly video: HTMLVideoElement;
  /** The image handed to the estimator: the video's current frame, copied (a paused or hidden video's frame may not reach WebGL uploads). */
  private readonly still: HTMLCanvasElement;
  private estimator: PoseEstimator | null = null;
  private mapper: LandmarkMapper | null = null;
  private running = false;
  private stream: MediaStream | null = null;
  private frameIndex = 0;
  private startedAt = 0;
  private lastVideoMs = Number.NEGATIVE_INFINITY;
  private loopOffsetMs = 0;
  private lastT = Number.NEGATIVE_INFINITY;

  constructor(input: CameraInput, options: CameraSourceOptions, events: CameraSourceEvents) {
    this.input = input;
    this.options = options;
    this.events = events;
    this.video = document.createElement('video');
    this.video.className = 'camera-input';
    this.video.muted = true;
    this.video.playsInline = true;
    this.video.setAttribute('aria-hidden', 'true');
    this.still = document.createElement('canvas');
  }

  /**
   * Copies the video's current frame into the still canvas, at most STILL_LONG_SIDE pixels on
   * its long side: the estimator looks at 256 × 256 pixels of it anyway, and a smaller image is
   * cheaper to copy and upload (its aspect, which the camera model needs, is kept).
   */
  private grab(): HTMLCanvasElement {
    const { videoWidth, videoHeight } = this.video;
    const scale = Math.min(1, STILL_LONG_SIDE / Math.max(videoWidth, videoHeight, 1));
    const width = Math.max(1, Math.round(videoWidth * scale));
    const height = Math.max(1, Math.round(videoHeight * scale));
    if (this.still.width !== width || this.still.height !== height) {
      this.still.width = width;
      this.still.height = height;
    }
    this.still.getContext('2d')?.drawImage(this.video, 0, 0, width, height);
    return this.still;
  }

  /** The video element the estimator reads (kept out of sight in the page). */
  get element(): HTMLVideoElement {
    return this.video;
  }

  async start(): Promise<void> {
    if (this.running) return;
    this.running = true;
    document.body.append(this.video);
    this.events.onStatus({ kind: 'starting', text: this.input.kind === 'camera' ? 'Camera · asking for access…' : 'Video · loading…' });
    try {
      if (this.input.kind === 'camera') await this.openCamera();
      else await this.openVideo(this.input.url);
      this.events.onStatus({ kind: 'starting', text: 'Loading the pose estimator…' });
      this.estimator = await PoseEstimator.create(this.options.modelComplexity);
    } catch (error) {
      this.fail(error instanceof Error ? error.message : String(error));
      return;
    }
    if (!this.running) return;
    this.mapper = new LandmarkMapper(this.cameraModel());
    this.startedAt = performance.now();
    void this.loop();
  }

  stop(): void {
    this.running = false;
    for (const track of this.stream?.getTracks() ?? []) track.stop();
    this.stream = null;
    this.video.pause();
    this.video.remove();
    void this.estimator?.close();
    this.estimator = null;
  }

  private cameraModel(): CameraModel {
    const aspect = this.video.videoWidth > 0 && this.video.videoHeight > 0 ? this.video.videoWidth / this.video.videoHeight : 16 / 9;
    return { horizontalFovDegrees: this.options.horizontalFovDegrees, aspect };
  }

  private async openCamera(): Promise<void> {
    const media = navigator.mediaDevices;
    if (media === undefined || typeof media.getUserMedia !== 'function') {
      throw new Error('This page cannot use a camera here: browsers allow cameras only on secure pages. Open it as http://127.0.0.1:… or http://localhost:… on this computer, or over https.');
    }
    try {
      this.stream = await media.getUserMedia({ video: { width: { ideal: 1280 }, height: { ideal: 720 } }, audio: false });
    } catch (error) {
      const name = error instanceof DOMException ? error.name : '';
      if (name === 'NotAllowedError' || name === 'SecurityError') throw new Error('The camera was refused. Allow it for this page (the camera icon in the address bar, or the browser\u2019s site settings) and reload.');
      if (name === 'NotFoundError' || name === 'OverconstrainedError') throw new Error('No camera was found. Connect one (or close other programs that hold it) and reload, or use ?source=video&url=FILE.mp4.');
      if (name === 'NotReadableError') throw new Error('The camera is in use by another program or could not be started. Close the other program and reload.');
      throw new Error(`The camera could not be opened: ${error instanceof Error ? error.message : String(error)}.`);
    }
    this.video.srcObject = this.stream;
    await this.play();
  }

  private async openVideo(url: string): Promise<void> {
    let resolved: URL;
    try {
      resolved = new URL(url, document.baseURI);
    } catch {
      throw new Error(`"${url}" is not a video address. Give url=NAME.mp4 (next to the page) or a full http(s) address.`);
    }
    this.video.loop = true;
    this.video.src = resolved.href;
    await new Promise<void>((resolve, reject) => {
      this.video.onloadeddata = () => resolve();
      this.video.onerror = () => {
        const code = this.video.error?.code ?? 0;
        reject(new Error(`Could not play the video ${resolved.href}: ${VIDEO_ERRORS[code] ?? 'unknown error'}. Check the address; a video on another server needs the bridge started with --allow-connect ${resolved.origin}.`));
      };
    });
    await this.play();
  }

  private async play(): Promise<void> {
    try {
      await this.video.play();
    } catch (error) {
      throw new Error(`The video would not start: ${error instanceof Error ? error.message : String(error)}.`);
    }
  }

  /** Time of the image now in the video, ms, non-decreasing over loops. */
  private imageTime(now: number): number {
    if (this.input.kind === 'camera') return now - this.startedAt;
    const videoMs = this.video.currentTime * 1000;
    if (videoMs < this.lastVideoMs) {
      this.loopOffsetMs += (Number.isFinite(this.video.duration) ? this.video.duration * 1000 : this.lastVideoMs);
      this.counters.loops++;
    }
    this.lastVideoMs = videoMs;
    return Math.max(this.lastT, this.loopOffsetMs + videoMs);
  }

  private async loop(): Promise<void> {
    let reportedLive = false;
    while (this.running && this.estimator !== null && this.mapper !== null) {
      if (this.video.readyState < 2) {
        await new Promise((resolve) => setTimeout(resolve, 50));
        continue;
      }
      const capturedAt = performance.now();
      const capturedWall = Date.now();
      const t = this.imageTime(capturedAt);
      let user;
      try {
        const result = await this.estimator.estimate(this.grab());
        user = this.mapper.map(result.image, result.world, t);
      } catch (error) {
        this.fail(`The pose estimator failed: ${error instanceof Error ? error.message : String(error)}. Reload the page.`);
        return;
      }
      if (!this.running) return;
      const counters = this.counters;
      counters.processed++;
      if (user !== null) counters.detected++;
      counters.estimateMs.push(performance.now() - capturedAt);
      if (counters.estimateMs.length > 256) counters.estimateMs.shift();
      this.lastT = t;
      const posed = this.events.posed?.();
      this.events.onFrame({ t, frame: this.frameIndex++, users: user === null ? [] : [user] }, capturedAt, capturedWall);
      if (!reportedLive || counters.processed % 10 === 0) {
        reportedLive = true;
        this.events.onStatus({ kind: 'live', text: `${this.input.kind === 'camera' ? 'Camera' : 'Video'} · ${this.poseRate().toFixed(1)} poses/s` });
      }
      // Let the pose of this image be applied, and the page draw, before the next estimate holds the thread.
      await (posed ?? new Promise((resolve) => setTimeout(resolve, 0)));
    }
  }

  /** Estimates per second over the newest ones. */
  poseRate(): number {
    const times = this.counters.estimateMs;
    if (times.length === 0) return 0;
    const mean = times.reduce((sum, ms) => sum + ms, 0) / times.length;
    return mean > 0 ? 1000 / mean : 0;
  }

  private fail(message: string): void {
    this.running = false;
    this.events.onStatus({ kind: 'failed', text: 'Camera source stopped' });
    this.events.onMessage({ kind: 'error', key: 'camera', title: this.input.kind === 'camera' ? 'The camera source could not start' : 'The video source could not start', detail: message });
  }
}
