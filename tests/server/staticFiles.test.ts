import { mkdirSync, symlinkSync, writeFileSync } from 'node:fs';
import { request } from 'node:http';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startBridge, type BridgeHandle } from '../../server/bridge';
import { mimeTypeFor, resolveStaticPath } from '../../server/staticFiles';
import { createTempDir } from '../recording/testFiles';
import { createMemoryLog } from './bridgeTestKit';

const temp = createTempDir('static');
afterAll(() => temp.cleanup());

/** A raw GET (no URL normalisation by a client library), returning status, type and body. */
function get(port: number, path: string, method = 'GET'): Promise<{ status: number; type: string | undefined; body: string }> {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port, path, method }, (res) => {
      let body = '';
      res.setEncoding('latin1');
      res.on('data', (chunk: string) => (body += chunk));
      res.on('end', () => resolve({ status: res.statusCode ?? 0, type: res.headers['content-type'], body }));
    });
    req.on('error', reject);
    req.end();
  });
}

describe('static files', () => {
  let bridge: BridgeHandle;
  beforeAll(async () => {
    const dist = `${temp.dir}/dist`;
    mkdirSync(`${dist}/assets`, { recursive: true });
    writeFileSync(`${dist}/index.html`, '<!doctype html><title>hoten</title>');
    writeFileSync(`${dist}/assets/app.js`, 'export {};');
    writeFileSync(`${dist}/assets/synth.wasm`, Buffer.from([0, 0x61, 0x73, 0x6d]));
    writeFileSync(`${dist}/avatar.glb`, 'glTF');
    writeFileSync(`${dist}/segments.bin`, Buffer.from([1, 2, 3]));
    writeFileSync(`${temp.dir}/secret.txt`, 'secret');
    symlinkSync(`${temp.dir}/secret.txt`, `${dist}/link.txt`);
    bridge = await startBridge({ port: 0, staticRoot: dist, log: createMemoryLog().log });
  });
  afterAll(() => bridge.close());

  it('must serve index.html for / and files with their MIME types', async () => {
    expect(await get(bridge.port, '/')).toMatchObject({ status: 200, type: 'text/html; charset=utf-8', body: '<!doctype html><title>hoten</title>' });
    expect(await get(bridge.port, '/assets/app.js')).toMatchObject({ status: 200, type: 'text/javascript; charset=utf-8' });
    expect(await get(bridge.port, '/assets/synth.wasm')).toMatchObject({ status: 200, type: 'application/wasm' });
    expect(await get(bridge.port, '/avatar.glb')).toMatchObject({ status: 200, type: 'model/gltf-binary' });
    expect(await get(bridge.port, '/segments.bin?v=2')).toMatchObject({ status: 200, type: 'application/octet-stream' });
    expect(await get(bridge.port, '/', 'HEAD')).toMatchObject({ status: 200, body: '' });
    expect((await get(bridge.port, '/', 'POST')).status).toBe(405);
  });

  it('must answer 404 for missing files and for every way out of the root', async () => {
    for (const path of ['/missing.js', '/../secret.txt', '/assets/../../secret.txt', '/%2e%2e/secret.txt', '/..%2fsecret.txt', '/%2e%2e%5csecret.txt', '/link.txt', '/%00', '/%E0%A4%A']) {
      expect((await get(bridge.port, path)).status, path).toBe(404);
    }
  });

  it('must map paths and MIME types', () => {
    expect(resolveStaticPath('/root', '/a/./b.js')).toBe('/root/a/b.js');
    expect(resolveStaticPath('/root', '/a/../b.js')).toBeNull();
    expect(mimeTypeFor('x.WASM')).toBe('application/wasm');
    expect(mimeTypeFor('x.unknown')).toBe('application/octet-stream');
  });

  it('must serve a short note at / when the app is not built', async () => {
    const bare = await startBridge({ port: 0, staticRoot: null, log: createMemoryLog().log });
    const root = await get(bare.port, '/');
    expect(root.status).toBe(200);
    expect(root.body).toContain('not built');
    expect((await get(bare.port, '/index.html')).status).toBe(404);
    await bare.close();
  });
});
