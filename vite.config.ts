import { defineConfig } from 'vite';

// The app is served from dist/ by the bridge (npm start) or by vite's dev server (npm run dev).
export default defineConfig({
  root: '.',
  publicDir: 'public',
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
