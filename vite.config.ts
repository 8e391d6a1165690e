import { copyFileSync, createReadStream, existsSync, mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';

/**
 * The pose estimator of the camera source (@mediapipe/pose) is a classic script that loads its
 * wasm, graph and model files next to itself. They are served from the app's own build, under
 * mediapipe/pose/, never from a CDN: copied into dist/ by the build and served from
 * node_modules by the dev server. The heavy model (modelComplexity 2, 27 MB) is left out.
 */
export const MEDIAPIPE_POSE_FILES = [
  'pose.js',
  'pose_solution_packed_assets_loader.js',
  'pose_solution_packed_assets.data',
  'pose_solution_simd_wasm_bin.js',
  'pose_solution_simd_wasm_bin.wasm',
  'pose_solution_wasm_bin.js',
  'pose_solution_wasm_bin.wasm',
  'pose_web.binarypb',
  'pose_landmark_lite.tflite',
  'pose_landmark_full.tflite',
];
const MEDIAPIPE_POSE_DIR = resolve('node_modules/@mediapipe/pose');
const MEDIAPIPE_POSE_URL = 'mediapipe/pose';

function mediapipePose(): Plugin {
  let outDir = 'dist';
  return {
    name: 'hoten-mediapipe-pose',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    configureServer(server) {
      server.middlewares.use((request, response, next) => {
        const path = (request.url ?? '').split('?')[0];
        const name = path.startsWith(`/${MEDIAPIPE_POSE_URL}/`) ? path.slice(MEDIAPIPE_POSE_URL.length + 2) : '';
        if (!MEDIAPIPE_POSE_FILES.includes(name)) return next();
        response.setHeader('Content-Type', name.endsWith('.js') ? 'text/javascript' : name.endsWith('.wasm') ? 'application/wasm' : 'application/octet-stream');
        createReadStream(join(MEDIAPIPE_POSE_DIR, name)).pipe(response);
      });
    },
    writeBundle() {
      const target = join(outDir, MEDIAPIPE_POSE_URL);
      mkdirSync(target, { recursive: true });
      for (const name of MEDIAPIPE_POSE_FILES) {
        const from = join(MEDIAPIPE_POSE_DIR, name);
        if (!existsSync(from)) throw new Error(`${from} is missing: run npm install (the camera source needs @mediapipe/pose)`);
        copyFileSync(from, join(target, name));
      }
    },
  };
}

// The app is served from dist/ by the bridge (npm start) or by vite's dev server (npm run dev).
export default defineConfig({
  root: '.',
  publicDir: 'public',
  plugins: [mediapipePose()],
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    // The renderer's chunk (three.js, three-vrm, the view: about 815 kB) loads after the page's
    // small first module has started the worker and the socket (src/main.ts); one chunk is right
    // for it, so vite's 500 kB warning would only be noise.
    chunkSizeWarningLimit: 900,
  },
  worker: {
    format: 'es',
  },
  server: {
    host: '127.0.0.1',
  },
});
