import { defineConfig } from 'vite';

// The app is served from dist/ by the bridge (npm start) or by vite's dev server (npm run dev).
export default defineConfig({
  root: '.',
  publicDir: 'public',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
  },
  worker: {
    format: 'es',
  },
  server: {
    host: '127.0.0.1',
  },
});
