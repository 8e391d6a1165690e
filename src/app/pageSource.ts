import { CameraSource } from '../camera/cameraSource';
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
}

/**
 * Starts `?source=camera` or `?source=video&url=`: pose estimation in the page feeds the same
 * pipeline as the bridge's frames (which are then not watched). Its status shows in the
 * connection pill; a failure shows a message and the controls.
 */
export function startPageSource(source: Exclude<SkeletonSourceOption, { kind: 'bridge' }>, options: AppOptions, targets: PageSourceTargets): CameraSource {
  const camera = new CameraSource(source.kind === 'camera' ? { kind: 'camera' } : { kind: 'video', url: source.url }, { modelComplexity: options.model, horizontalFovDegrees: options.fov }, {
    onFrame: (frame, capturedAt, capturedWall) => targets.acceptFrame(frame, capturedAt, capturedWall),
    posed: targets.nextPose,
    onStatus: (status) => {
      targets.statusPill.showSource(status.kind, status.text);
      if (status.kind === 'failed') targets.showControls();
    },
    onMessage: (message) => targets.messages.show(message),
  });
  (window as unknown as { __hotenCamera?: CameraSource }).__hotenCamera = camera;
  void camera.start();
  return camera;
}
