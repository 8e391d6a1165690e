import { describe, expect, it } from 'vitest';
import { parseAppOptions } from '../../src/app/urlOptions';

describe('parseAppOptions', () => {
  it('must give the defaults for an empty query', () => {
    expect(parseAppOptions('')).toEqual({
      server: null,
      room: 'default',
      background: { kind: 'room' },
      ui: true,
      mirror: false,
      framing: 'full',
      privacy: false,
      avatar: null,
      overlay: false,
      stats: false,
      quality: 'auto',
      user: { kind: 'all' },
      source: { kind: 'bridge' },
      fov: 65,
      model: 0,
      publish: false,
      token: null,
      warnings: [],
    });
  });

  it('must read every option', () => {
    const options = parseAppOptions('?server=ws://127.0.0.1:9001/ws&room=studio&bg=transparent&ui=0&mirror=1&framing=upper&privacy=true&avatar=https://x.org/a.vrm&overlay&stats=yes&quality=low');
    expect(options).toMatchObject({
      server: 'ws://127.0.0.1:9001/ws',
      room: 'studio',
      background: { kind: 'transparent' },
      ui: false,
      mirror: true,
      framing: 'upper',
      privacy: true,
      avatar: 'https://x.org/a.vrm',
      overlay: true,
      stats: true,
      quality: 'low',
    });
    expect(options.warnings).toEqual([]);
  });

  it('must accept colours with and without an encoded #', () => {
    expect(parseAppOptions('bg=%23336699').background).toEqual({ kind: 'color', color: '#336699' });
    expect(parseAppOptions('bg=00B140').background).toEqual({ kind: 'color', color: '#00b140' });
    expect(parseAppOptions('bg=green').background).toEqual({ kind: 'green' });
  });

  it('must turn http(s) servers into ws(s) and refuse other schemes with a warning', () => {
    expect(parseAppOptions('server=https://bridge.example:8443/ws').server).toBe('wss://bridge.example:8443/ws');
    const bad = parseAppOptions('server=ftp://x/ws');
    expect(bad.server).toBeNull();
    expect(bad.warnings[0]).toMatch(/ws:\/\//);
    expect(parseAppOptions('server=not a url').warnings[0]).toMatch(/not a URL/);
  });

  it('must keep defaults and explain every bad value', () => {
    const options = parseAppOptions('room=bad name!&framing=side&ui=maybe&bg=purple&quality=ultra');
    expect(options.room).toBe('default');
    expect(options.quality).toBe('auto');
    expect(options.framing).toBe('full');
    expect(options.ui).toBe(true);
    expect(options.background).toEqual({ kind: 'room' });
    expect(options.warnings).toHaveLength(5);
    expect(options.warnings.join(' ')).toMatch(/quality=auto, high or low/);
    expect(options.warnings.join(' ')).toMatch(/room=bad name!/);
    expect(options.warnings.join(' ')).toMatch(/framing=full or framing=upper/);
    expect(options.warnings.join(' ')).toMatch(/ui=1 or ui=0/);
  });
});
