import { CameraSource } from '../camera/cameraSource';
import { browserConnectionEnvironment } from '../client/browserEnvironment';
import { PagePublisher, type PublisherState } from '../client/pagePublisher';
import type { RecordedFrame } from '../recording/recordingTypes';
import type { MessageArea } from './messageArea';
import type { StatusPill } from './statusPill';
import type { AppOptions, SkeletonSourceOption } from './urlOptions';

/** What a source in the page needs of main.ts. */
export interface PageSourceTargets {
  /** The one way frames take to the worker (user filter, privacy, worker). */
  readonly acceptFrame: (frame: RecordedFrame, receivedAt: number, sentAt?: number) => void;
  readonly statusPill: StatusPill;
  readonly messages: MessageArea;
  readonly showControls: () => void;
  /** Resolves when the worker's next pose has been applied (or after a short wait at the latest). */
  readonly nextPose: () => Promise<void>;
  /** The bridge room's WebSocket URL (for ?publish=1). */
  readonly socketUrl: string;
}

/**
 * The rate the camera page announces when it publishes: what the estimator gives without a GPU
 * (1–2 images a second), so that viewers do not take its pauses for a stalled sensor.
 */
export const PUBLISHED_FPS = 1;

/** A source in the page, and the publisher of its frames when ?publish=1. */
export interface PageSource {
  /** Sends a frame as the page sends it on (users chosen, privacy applied) to the bridge room, when publishing. */
  publish(frame: RecordedFrame): void;
  stop(): void;
}

/** The status pill's words for the publisher. */
export function describePublisher(state: PublisherState): string {
  switch (state.kind) {
    case 'connecting':
      return 'connecting to the bridge';
    case 'publishing':
      return `sent to room ${state.room}`;
    case 'refused':
      return 'not sent (refused)';
    case 'retrying':
      return `not sent · retrying in ${Math.ceil(state.inMs / 1000)} s`;
    case 'stopped':
      return 'not sent';
  }
}

/**
 * Starts `?source=camera` or `?source=video&url=`: pose estimation in the page feeds the same
 * pipeline as the bridge's frames (which are then not watched). Its status shows in the
 * connection pill; a failure shows a message and the controls.
 */
export function startPageSource(source: Exclude<SkeletonSourceOption, { kind: 'bridge' }>, options: AppOptions, targets: PageSourceTargets): PageSource {
  let cameraStatus: { kind: 'starting' | 'live' | 'failed'; text: string } = { kind: 'starting', text: 'Starting…' };
  let publisherText = '';
  const redraw = (): void => targets.statusPill.showSource(cameraStatus.kind, publisherText === '' ? cameraStatus.text : `${cameraStatus.text} · ${publisherText}`);
  const publisher = options.publish
    ? new PagePublisher(targets.socketUrl, browserConnectionEnvironment(), { token: options.token ?? undefined, fps: PUBLISHED_FPS, source: source.kind === 'camera' ? 'camera page' : `video page (${source.url.slice(0, 100)})` }, (state) => {
        publisherText = describePublisher(state);
        redraw();
        if (state.kind === 'refused' || state.kind === 'retrying') targets.messages.show({ kind: state.kind === 'refused' ? 'error' : 'warning', key: 'publish', title: 'The camera\u2019s frames do not reach the bridge', detail: state.kind === 'refused' ? `${state.reason} A page on the bridge\u2019s own computer needs no token but a room the bridge\u2019s own source does not feed (npm start -- --source none, or ?room=NAME); any other page needs ?token= with the bridge\u2019s --publish-token.` : `${state.reason} Trying again.`, timeoutMs: state.kind === 'retrying' ? 8000 : undefined });
      })
    : null;
  const camera = new CameraSource(source.kind === 'camera' ? { kind: 'camera' } : { kind: 'video', url: source.url }, { modelComplexity: options.model, horizontalFovDegrees: options.fov }, {
    onFrame: (frame, capturedAt, capturedWall) => targets.acceptFrame(frame, capturedAt, capturedWall),
    posed: targets.nextPose,
    onStatus: (status) => {
      cameraStatus = status;
      redraw();
      if (status.kind === 'failed') targets.showControls();
    },
    onMessage: (message) => targets.messages.show(message),
  });
  (window as unknown as { __hotenCamera?: CameraSource }).__hotenCamera = camera;
  void camera.start();
  publisher?.start();
  return {
    publish: (frame) => publisher?.send(frame),
    stop: () => {
      camera.stop();
      publisher?.stop();
    },
  };
}
