import { describe, expect, it } from 'vitest';
import { blockedPort, describeBlockedPort } from '../../src/render/blockedPort';

describe('blockedPort', () => {
  it('must find the ports browsers refuse, for ws and http alike', () => {
    expect(blockedPort('ws://127.0.0.1:1/ws')).toBe(1);
    expect(blockedPort('http://example.org:6000/a.glb')).toBe(6000);
    expect(blockedPort(new URL('wss://host:10080/'))).toBe(10080);
  });

  it('must pass ordinary ports, default ports and strings that are no URL', () => {
    expect(blockedPort('ws://127.0.0.1:8080/ws')).toBeNull();
    expect(blockedPort('https://example.org/a.glb')).toBeNull();
    expect(blockedPort('not a url')).toBeNull();
  });

  it('must say that the browser refuses the port, and the name Chrome gives it', () => {
    expect(describeBlockedPort(1)).toBe("The browser refuses to connect to port 1, whatever runs there: it is on the browsers' list of unsafe ports (Chrome says ERR_UNSAFE_PORT).");
  });
});
