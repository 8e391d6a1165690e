import { describe, expect, it } from 'vitest';
import { parseBridgeArgs } from '../../server/cli';

describe('parseBridgeArgs', () => {
  it('must give the documented defaults', () => {
    expect(parseBridgeArgs([])).toEqual({
      kind: 'run',
      options: { source: undefined, loop: true, record: undefined, privacy: false, publishToken: undefined, host: '127.0.0.1', port: 8080, maxViewers: 1000, staticRoot: undefined, noStatic: false, allowedOrigins: [], allowedHosts: [], allowConnect: [], exitOnEnd: false },
    });
  });

  it('must read every flag, in both --flag value and --flag=value forms', () => {
    const parsed = parseBridgeArgs([
      '--source=replay:take.skel.jsonl', '--no-loop', '--record', 'out.skel.jsonl', '--privacy', '--publish-token', 'tok', '--host', '0.0.0.0',
      '--port', '0', '--max-viewers', '5', '--static', 'build', '--no-static', '--allow-origin', 'https://a.example', '--allow-origin=*', '--exit-on-end',
      '--allowed-host', 'studio.lan', '--allowed-host=proxy.example:443', '--allow-connect', 'https://models.example',
    ]);
    expect(parsed).toEqual({
      kind: 'run',
      options: { source: 'replay:take.skel.jsonl', loop: false, record: 'out.skel.jsonl', privacy: true, publishToken: 'tok', host: '0.0.0.0', port: 0, maxViewers: 5, staticRoot: 'build', noStatic: true, allowedOrigins: ['https://a.example', '*'], allowedHosts: ['studio.lan', 'proxy.example:443'], allowConnect: ['https://models.example'], exitOnEnd: true },
    });
  });

  it('must accept every source form and take the token from the environment', () => {
    for (const source of ['stdin', 'none', 'nite2', 'nite2:/opt/NiTE2/libNiTE2.so', 'replay:a:b.jsonl']) {
      expect(parseBridgeArgs(['--source', source])).toMatchObject({ kind: 'run', options: { source } });
    }
    expect(parseBridgeArgs([], { HOTEN_PUBLISH_TOKEN: 'from-env' })).toMatchObject({ options: { publishToken: 'from-env' } });
    expect(parseBridgeArgs(['--publish-token', 'flag'], { HOTEN_PUBLISH_TOKEN: 'env' })).toMatchObject({ options: { publishToken: 'flag' } });
  });

  it('must report bad flags and values instead of throwing', () => {
    expect(parseBridgeArgs(['--help'])).toEqual({ kind: 'help' });
    for (const argv of [['--port', '99999'], ['--port', 'x'], ['--max-viewers', '0'], ['--source', 'camera'], ['--source', 'replay:'], ['--bogus'], ['positional'], ['--port'],
      ['--allowed-host', 'a b'], ['--allowed-host', 'host:99999'], ['--allowed-host', ''], ['--allow-connect', 'models.example'], ['--allow-connect', 'https://a.example/path'], ['--allow-connect', 'file:///etc']]) {
      expect(parseBridgeArgs(argv).kind, argv.join(' ')).toBe('error');
    }
  });
});
