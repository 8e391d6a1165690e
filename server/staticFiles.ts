import { createReadStream } from 'node:fs';
import { realpath, stat } from 'node:fs/promises';
import type { IncomingMessage, ServerResponse } from 'node:http';
import { extname, join, resolve, sep } from 'node:path';

/**
 * Static file serving for the built app (dist/). GET and HEAD only; '/' and directories
 * serve their index.html; anything outside the root (by '..', encoded or not, or through a
 * symbolic link) is a 404, as is every missing file. With no root the bridge answers '/'
 * with a short plain-text note, since the app may not be built yet.
 */

const MIME_TYPES: Readonly<Record<string, string>> = Object.freeze({
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.jsonl': 'application/x-ndjson; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.wasm': 'application/wasm',
  '.glb': 'model/gltf-binary',
  '.gltf': 'model/gltf+json',
  '.vrm': 'model/gltf-binary',
  '.bin': 'application/octet-stream',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.webp': 'image/webp',
  '.woff': 'font/woff',
  '.woff2': 'font/woff2',
});

/** MIME type for a file name, by extension; application/octet-stream when unknown. */
export function mimeTypeFor(fileName: string): string {
  return MIME_TYPES[extname(fileName).toLowerCase()] ?? 'application/octet-stream';
}

export type RequestHandler = (request: IncomingMessage, response: ServerResponse) => void;

const NOT_BUILT_TEXT = 'hoten bridge is running, but the app is not built (no dist/). Run `npm run build`, or `npm start`.\nWebSocket endpoint: /ws\n';

function sendText(response: ServerResponse, status: number, text: string, head: boolean): void {
  response.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8', 'Content-Length': Buffer.byteLength(text), 'X-Content-Type-Options': 'nosniff' });
  response.end(head ? undefined : text);
}

/** Maps a URL path to a file inside `root`, or null if it is not one (traversal, NUL, bad encoding). */
export function resolveStaticPath(root: string, urlPath: string): string | null {
  let decoded: string;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    // Malformed %-escapes cannot name a file: treated as not found, like any other bad path.
    return null;
  }
  if (decoded.includes('\0') || decoded.includes('\\')) return null;
  const segments = decoded.split('/').filter((segment) => segment !== '' && segment !== '.');
  if (segments.includes('..')) return null;
  return join(root, ...segments);
}

/** Creates the HTTP handler serving `root` (an absolute or relative directory), or the "not built" note when root is null. */
export function createStaticHandler(root: string | null): RequestHandler {
  const absoluteRoot = root === null ? null : resolve(root);
  let realRoot: Promise<string> | undefined;
  return (request, response) => {
    const head = request.method === 'HEAD';
    if (request.method !== 'GET' && !head) {
      response.setHeader('Allow', 'GET, HEAD');
      return sendText(response, 405, 'method not allowed\n', head);
    }
    const urlPath = (request.url ?? '/').split('?')[0].split('#')[0];
    if (absoluteRoot === null) {
      return urlPath === '/' ? sendText(response, 200, NOT_BUILT_TEXT, head) : sendText(response, 404, 'not found\n', head);
    }
    const candidate = resolveStaticPath(absoluteRoot, urlPath);
    if (candidate === null) return sendText(response, 404, 'not found\n', head);
    realRoot ??= realpath(absoluteRoot);
    serveFile(candidate, realRoot, response, head).catch((error: unknown) => {
      const code = (error as NodeJS.ErrnoException).code;
      if (code !== 'ENOENT' && code !== 'ENOTDIR' && code !== 'NOT_INSIDE_ROOT') {
        process.stderr.write(`[bridge] static: ${String(error)}\n`);
      }
      if (!response.headersSent) sendText(response, 404, 'not found\n', head);
      else response.destroy();
    });
  };
}

async function serveFile(candidate: string, realRootPromise: Promise<string>, response: ServerResponse, head: boolean): Promise<void> {
  let file = candidate;
  let info = await stat(file);
  if (info.isDirectory()) {
    file = join(file, 'index.html');
    info = await stat(file);
  }
  if (!info.isFile()) throw Object.assign(new Error('not a file'), { code: 'ENOENT' });
  // A symbolic link inside dist/ must not lead outside it.
  const [real, realRoot] = await Promise.all([realpath(file), realRootPromise]);
  if (real !== realRoot && !real.startsWith(realRoot + sep)) throw Object.assign(new Error('outside root'), { code: 'NOT_INSIDE_ROOT' });
  response.writeHead(200, {
    'Content-Type': mimeTypeFor(file),
    'Content-Length': info.size,
    'X-Content-Type-Options': 'nosniff',
    // index.html names hashed assets; it must be fetched again after a rebuild.
    'Cache-Control': file.endsWith('.html') ? 'no-cache' : 'public, max-age=300',
  });
  if (head) {
    response.end();
    return;
  }
  const stream = createReadStream(real);
  stream.on('error', (error) => {
    process.stderr.write(`[bridge] static: ${error.message}\n`);
    response.destroy();
  });
  stream.pipe(response);
}
