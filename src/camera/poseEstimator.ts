import type { PoseLandmark } from './landmarkMapping';

/**
 * @mediapipe/pose in the page: its classic script (pose.js, served from the app's own build
 * under mediapipe/pose/, with its wasm, graph and model files; nothing is fetched from another
 * origin) defines a global `Pose`. The library loads as page scripts and infers through a WebGL
 * context of its own, so it runs on the main thread; send() is awaited one frame at a time.
 */

/** Where the build puts the estimator's files (vite.config.ts). */
export const POSE_FILES_PATH = 'mediapipe/pose/';

/** modelComplexity: 0 (lite, fastest) or 1 (full); the heavy model is not shipped. */
export type ModelComplexity = 0 | 1;

export interface PoseResult {
  /** Normalised image landmarks, or undefined when no person was found. */
  readonly image: readonly PoseLandmark[] | undefined;
  /** World landmarks (metres, origin between the hips), or undefined. */
  readonly world: readonly PoseLandmark[] | undefined;
}

interface MediaPipeResults {
  poseLandmarks?: PoseLandmark[];
  poseWorldLandmarks?: PoseLandmark[];
}

interface MediaPipePose {
  setOptions(options: Record<string, unknown>): void;
  onResults(listener: (results: MediaPipeResults) => void): void;
  initialize(): Promise<void>;
  send(inputs: { image: HTMLVideoElement | HTMLCanvasElement | HTMLImageElement }): Promise<void>;
  close(): Promise<void>;
}

type PoseConstructor = new (config: { locateFile: (file: string) => string }) => MediaPipePose;

/** The estimator could not start: its files are missing, blocked, or the browser lacks WebGL / WebAssembly. */
export class PoseEstimatorError extends Error {
  override readonly name = 'PoseEstimatorError';
}

let scriptLoad: Promise<PoseConstructor> | null = null;

/** Adds pose.js to the page once; resolves with the global Pose constructor. */
function loadPoseScript(baseUri: string): Promise<PoseConstructor> {
  scriptLoad ??= new Promise<PoseConstructor>((resolve, reject) => {
    const script = document.createElement('script');
    script.src = new URL(`${POSE_FILES_PATH}pose.js`, baseUri).href;
    script.async = true;
    script.onload = () => {
      const constructor = (globalThis as unknown as { Pose?: PoseConstructor }).Pose;
      if (typeof constructor === 'function') resolve(constructor);
      else reject(new PoseEstimatorError(`${script.src} loaded but defined no Pose: the file is not @mediapipe/pose's pose.js. Rebuild the app (npm run build).`));
    };
    script.onerror = () => reject(new PoseEstimatorError(`Could not load the pose estimator from ${script.src}. Rebuild the app (npm run build) so that dist/${POSE_FILES_PATH} holds @mediapipe/pose's files.`));
    document.head.append(script);
  });
  scriptLoad.catch(() => {
    scriptLoad = null;
  });
  return scriptLoad;
}

/** One MediaPipe Pose instance; estimate() runs one image through it. */
export class PoseEstimator {
  private readonly pose: MediaPipePose;
  private latest: MediaPipeResults | null = null;

  private constructor(pose: MediaPipePose) {
    this.pose = pose;
    pose.onResults((results) => {
      this.latest = results;
    });
  }

  /** Loads the library and its model; the first call takes seconds (wasm, graph, model). */
  static async create(modelComplexity: ModelComplexity, baseUri = document.baseURI): Promise<PoseEstimator> {
    const Pose = await loadPoseScript(baseUri);
    const pose = new Pose({ locateFile: (file) => new URL(`${POSE_FILES_PATH}${file}`, baseUri).href });
    pose.setOptions({ modelComplexity, smoothLandmarks: true, enableSegmentation: false, smoothSegmentation: false, minDetectionConfidence: 0.5, minTrackingConfidence: 0.5, selfieMode: false });
    try {
      await pose.initialize();
    } catch (error) {
      throw new PoseEstimatorError(`The pose estimator did not start: ${error instanceof Error ? error.message : String(error)}. It needs WebGL and WebAssembly; turn on hardware acceleration or try another browser.`);
    }
    return new PoseEstimator(pose);
  }

  /** Estimates the pose in one image (a video's current frame). */
  async estimate(image: HTMLVideoElement | HTMLCanvasElement | HTMLImageElement): Promise<PoseResult> {
    this.latest = null;
    await this.pose.send({ image });
    const results = this.latest as MediaPipeResults | null;
    return { image: results?.poseLandmarks, world: results?.poseWorldLandmarks };
  }

  close(): Promise<void> {
    return this.pose.close();
  }
}
