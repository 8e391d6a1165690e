import type { RecordedUser } from '../recording/recordingTypes';
import type { FrameMessage, PoseMessage, ReadyMessage, WorkerErrorCode, WorkerReply, WorkerRequest } from '../worker/messages';
import type { SynthesisConfig } from '../synthesis/synthesisConfig';

/** The part of a Web Worker the client uses (a fake one in tests). */
export interface WorkerLike {
  postMessage(message: WorkerRequest, transfer: Transferable[]): void;
  terminate(): void;
  onmessage: ((event: MessageEvent) => void) | null;
  onerror: ((event: ErrorEvent) => void) | null;
  onmessageerror: ((event: MessageEvent) => void) | null;
}

/** A failure in or around the worker, for the message area. */
export interface WorkerFailure {
  /** The worker's stable code, or CRASHED for an uncaught error / unreadable message. */
  readonly code: WorkerErrorCode | 'CRASHED';
  /** What failed and what to do. */
  readonly message: string;
  /** True when the worker cannot produce poses any more (crash, bad database). */
  readonly fatal: boolean;
}

export interface SynthesisWorkerEvents {
  onReady?(ready: ReadyMessage): void;
  /** A pose arrived; `arrivedAt` is now() on the main thread. */
  onPose?(pose: PoseMessage, arrivedAt: number): void;
  onError?(failure: WorkerFailure): void;
}

/**
 * Frames the worker may have queued at once: about a second of sensor frames. The synthesis
 * needs every frame (its reliability cues compare each frame with the one before), and a
 * frame takes the worker a few ms, so the bursts that follow a busy main thread are passed on
 * whole. Only a worker that is this far behind loses frames: then just the newest one waits
 * here and older ones are dropped (counted), so latency and memory never grow without bound.
 */
export const MAX_FRAMES_IN_FLIGHT = 30;

/**
 * Main-thread side of the synthesis worker (src/worker/messages.ts): init with the segment
 * database (transferred), frames with bounded flow control, config, dispose. Every error the
 * worker reports, and every crash, is passed to onError; nothing is swallowed.
 */
export class SynthesisWorkerClient {
  private readonly worker: WorkerLike;
  private readonly events: SynthesisWorkerEvents;
  private readonly now: () => number;
  private nextId = 1;
  private ready = false;
  private disposed = false;
  /** Ids of the frames the worker has and has not answered yet (at most MAX_FRAMES_IN_FLIGHT). */
  private readonly inFlight: number[] = [];
  private pending: FrameMessage | null = null;
  /** True once the worker has answered anything (it runs and has our messages). */
  private answeredOnce = false;
  private readonly onFirstAnswer: (() => void)[] = [];
  /** Frames replaced by a newer one before the worker could take them. */
  droppedFrames = 0;

  constructor(worker: WorkerLike, events: SynthesisWorkerEvents, now: () => number = () => performance.now()) {
    this.worker = worker;
    this.events = events;
    this.now = now;
    worker.onmessage = (event) => this.handleReply(event.data);
    worker.onerror = (event) => {
      // Stop the browser's own "uncaught" console line: the error is shown to the user instead.
      event.preventDefault();
      const where = event.filename ? ` (${event.filename}:${event.lineno ?? 0})` : '';
      this.fail({ code: 'CRASHED', message: `The synthesis worker stopped: ${event.message ?? 'unknown error'}${where}. Reload the page; if it happens again, report it with this text.`, fatal: true });
    };
    worker.onmessageerror = () => {
      this.fail({ code: 'CRASHED', message: 'A message from the synthesis worker could not be read. Reload the page.', fatal: false });
    };
  }

  get isReady(): boolean {
    return this.ready;
  }

  /**
   * Sends the segment database, or its absolute URL for the worker to download itself (then
   * neither the download nor the parse waits for this thread). A buffer is transferred:
   * unusable here afterwards.
   */
  init(database: ArrayBuffer | string, config: Partial<SynthesisConfig> = {}): void {
    if (typeof database === 'string') this.post({ type: 'init', id: this.nextId++, databaseUrl: database, config }, []);
    else this.post({ type: 'init', id: this.nextId++, database, config }, [database]);
  }

  /**
   * Hands one sensor frame to the worker.
   *
   * @param t sensor time, ms (frame.t).
   * @param users the frame's users (every person; the worker synthesizes each).
   * @param receivedAt performance.now() when the wire message arrived.
   * @param sentAt the bridge's Date.now() send time, when known.
   */
  sendFrame(t: number, users: RecordedUser[], receivedAt: number, sentAt?: number): void {
    if (this.disposed) return;
    const message: FrameMessage = { type: 'frame', id: this.nextId++, t, users, receivedAt, sentAt };
    if (!this.ready || this.inFlight.length >= MAX_FRAMES_IN_FLIGHT) {
      if (this.pending !== null) this.droppedFrames++;
      this.pending = message;
      return;
    }
    this.inFlight.push(message.id);
    this.post(message, []);
  }

  /**
   * Resolves once the worker has answered anything (`loading` comes right after it received
   * an init with a URL), or after `timeoutMs`; never rejects. In Chromium a new worker starts,
   * and gets the messages posted before it started, only through tasks on this thread, so a
   * page that is about to hold this thread for long (creating the scene) waits for this first.
   */
  whenStarted(timeoutMs: number): Promise<void> {
    if (this.answeredOnce || this.disposed) return Promise.resolve();
    return new Promise((resolve) => {
      const timer = setTimeout(resolve, timeoutMs);
      this.onFirstAnswer.push(() => {
        clearTimeout(timer);
        resolve();
      });
    });
  }

  /** Changes privacy / K / half-life in the worker. */
  configure(config: Partial<SynthesisConfig>): void {
    this.post({ type: 'config', id: this.nextId++, config }, []);
  }

  /** Asks the worker to release everything and terminates it. */
  dispose(): void {
    if (this.disposed) return;
    this.post({ type: 'dispose', id: this.nextId++ }, []);
    this.disposed = true;
    this.ready = false;
    this.pending = null;
    this.worker.onmessage = null;
    this.worker.onerror = null;
    this.worker.onmessageerror = null;
    this.worker.terminate();
  }

  private post(message: WorkerRequest, transfer: Transferable[]): void {
    if (this.disposed) return;
    this.worker.postMessage(message, transfer);
  }

  private flushPending(): void {
    if (this.pending === null || !this.ready || this.inFlight.length >= MAX_FRAMES_IN_FLIGHT) return;
    const message = this.pending;
    this.pending = null;
    this.inFlight.push(message.id);
    this.post(message, []);
  }

  private handleReply(data: unknown): void {
    const reply = data as WorkerReply;
    if (reply === null || typeof reply !== 'object' || typeof reply.type !== 'string') {
      this.fail({ code: 'BAD_MESSAGE', message: 'The synthesis worker sent a message without a type. Reload the page.', fatal: false });
      return;
    }
    if (!this.answeredOnce) {
      this.answeredOnce = true;
      for (const callback of this.onFirstAnswer.splice(0)) callback();
    }
    switch (reply.type) {
      case 'loading':
        break;
      case 'ready':
        this.ready = true;
        this.events.onReady?.(reply);
        this.flushPending();
        break;
      case 'pose':
        this.answered(reply.id);
        this.events.onPose?.(reply, this.now());
        this.flushPending();
        break;
      case 'error': {
        // A frame's error frees its slot like a pose does.
        this.answered(reply.id);
        const fatal = reply.code === 'BAD_DATABASE' || reply.code === 'DATABASE_UNAVAILABLE';
        const advice = reply.code === 'BAD_DATABASE' ? ' The segment database (segments.bin) is damaged or from another version: rebuild it with npm run build:segments, or reinstall.' : '';
        this.fail({ code: reply.code, message: `Synthesis: ${reply.message}.${advice}`, fatal });
        this.flushPending();
        break;
      }
      case 'disposed':
        break;
      default:
        console.warn(`synthesis worker client: unknown reply type ${JSON.stringify((reply as { type: string }).type)}`);
    }
  }

  private answered(id: number): void {
    const index = this.inFlight.indexOf(id);
    if (index >= 0) this.inFlight.splice(index, 1);
  }

  private fail(failure: WorkerFailure): void {
    if (failure.fatal) this.ready = false;
    this.events.onError?.(failure);
  }
}
