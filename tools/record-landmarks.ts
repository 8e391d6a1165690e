/**
 * npm run record:landmarks [-- --out DIR] [--model 0|1] [VIDEO.mp4 ...]
 *
 * Records what the page's pose estimator (@mediapipe/pose) finds in each video (default: the
 * two clips in ../shared/media) for the camera source's tests: the video is played once at a
 * quarter of its speed (so that the estimator, 1–2 images a second here, samples it densely)
 * and every result is kept: `{"video", "width", "height", "model", "frames": [{"t": ms,
 * "image": [[x, y, z, visibility] × 33] | null, "world": [...] | null}]}`, rounded to 4
 * decimals, written as DIR/NAME.landmarks.json (default DIR tests/fixtures/camera). The tests
 * run these through the landmark mapping and the pipeline without a browser.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { basename, extname, join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { DEFAULT_VIDEOS, openVideoPage, startCameraHarness } from './cameraPage';
import { REPO_ROOT } from './repoPaths';

const log = (line: string): void => void process.stderr.write(`[record:landmarks] ${line}\n`);

interface Captured {
  t: number;
  image: number[][] | null;
  world: number[][] | null;
}

type RecorderWindow = Window & {
  __hotenCamera: { element: HTMLVideoElement; estimator: { estimate(image: unknown): Promise<{ image?: { x: number; y: number; z: number; visibility?: number }[]; world?: { x: number; y: number; z: number; visibility?: number }[] }> } };
  __captured: Captured[];
};

const { values, positionals } = parseArgs({ allowPositionals: true, options: { out: { type: 'string' }, model: { type: 'string' } } });
const model = values.model === '1' ? 1 : 0;
const outDir = resolve(values.out ?? join(REPO_ROOT, 'tests/fixtures/camera'));
const videos = positionals.length > 0 ? positionals.map((path) => resolve(path)) : DEFAULT_VIDEOS;
const harness = await startCameraHarness(videos, log);
try {
  mkdirSync(outDir, { recursive: true });
  for (const video of videos) {
    const page = await openVideoPage(harness, video, `&model=${model}`, log);
    await page.evaluate(() => {
      const w = window as unknown as RecorderWindow;
      const camera = w.__hotenCamera;
      const estimator = camera.estimator;
      const original = estimator.estimate.bind(estimator);
      w.__captured = [];
      camera.element.currentTime = 0;
      camera.element.playbackRate = 0.25;
      estimator.estimate = async (image: unknown) => {
        const t = camera.element.currentTime;
        const result = await original(image);
        // (No named helpers in here: the page runs this as it is, without the bundler's helpers.)
        const [imageList, worldList] = [result.image, result.world].map((list) => (list === undefined ? null : list.map((l) => [l.x, l.y, l.z, l.visibility ?? 0].map((v) => Math.round(v * 1e4) / 1e4))));
        w.__captured.push({ t: Math.round(t * 1000), image: imageList, world: worldList });
        return result;
      };
    });
    // Until the video starts over: its time goes back.
    let last = -1;
    for (;;) {
      await page.waitForTimeout(500);
      const now = await page.evaluate(() => (window as unknown as RecorderWindow).__hotenCamera.element.currentTime);
      if (now < last - 0.5) break;
      last = now;
    }
    const result = await page.evaluate(() => {
      const w = window as unknown as RecorderWindow;
      return { width: w.__hotenCamera.element.videoWidth, height: w.__hotenCamera.element.videoHeight, frames: w.__captured };
    });
    const frames: Captured[] = [];
    for (const frame of result.frames) {
      if (frames.length > 0 && frame.t <= frames[frames.length - 1].t) break;
      frames.push(frame);
    }
    const name = basename(video, extname(video));
    const file = join(outDir, `${name}.landmarks.json`);
    writeFileSync(file, `${JSON.stringify({ video: basename(video), width: result.width, height: result.height, model, frames })}\n`);
    log(`${file}: ${frames.length} results, ${frames.filter((f) => f.image !== null).length} with a person`);
    await page.close();
  }
} finally {
  await harness.close();
}
