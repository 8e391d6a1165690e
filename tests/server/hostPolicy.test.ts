import { describe, expect, it } from 'vitest';
import { createHostPolicy, isLoopbackName, parseAllowedHost, parseAuthority } from '../../server/hostPolicy';

const policy = (extra: Partial<Parameters<typeof createHostPolicy>[0]> = {}) =>
  createHostPolicy({ port: 18960, listenHost: '127.0.0.1', interfaceAddresses: () => ['127.0.0.1', '192.168.7.20', 'fe80::1'], ...extra });

describe('parseAuthority', () => {
  it('must read names, IPv4, bracketed IPv6 and ports, lower-cased, with the default port when none is given', () => {
    expect(parseAuthority('LocalHost:8080')).toEqual({ name: 'localhost', port: 8080 });
    expect(parseAuthority('127.0.0.1')).toEqual({ name: '127.0.0.1', port: 80 });
    expect(parseAuthority('[::1]:9')).toEqual({ name: '[::1]', port: 9 });
    expect(parseAuthority('example.org.', 443)).toEqual({ name: 'example.org', port: 443 });
  });

  it('must refuse what is not a host', () => {
    for (const text of ['', ' ', 'a b', 'host:0', 'host:65536', 'host:x', '::1', '[::1', '[zz]:80', 'a:1:2', 'user@host', 'x'.repeat(300)]) {
      expect(parseAuthority(text), text).toBeNull();
    }
  });
});

describe('isLoopbackName', () => {
  it('must know localhost, 127.0.0.0/8 and [::1], and nothing that only looks like them', () => {
    for (const name of ['localhost', '127.0.0.1', '127.9.8.7', '[::1]']) expect(isLoopbackName(name), name).toBe(true);
    for (const name of ['localhost.evil.example', '127.0.0.1.evil.example', '1.2.3.4', '[::2]', '0.0.0.0']) expect(isLoopbackName(name), name).toBe(false);
  });
});

describe('parseAllowedHost', () => {
  it('must tell a name for any port from a name with one port', () => {
    expect(parseAllowedHost('studio.lan')).toEqual({ name: 'studio.lan', port: null });
    expect(parseAllowedHost('studio.lan:8080')).toEqual({ name: 'studio.lan', port: 8080 });
    expect(parseAllowedHost('[fd00::5]:8080')).toEqual({ name: '[fd00::5]', port: 8080 });
    expect(parseAllowedHost('bad name')).toBeNull();
  });
});

describe('HostPolicy', () => {
  it('must refuse the DNS-rebinding probe, a missing Host and a Host with another port', () => {
    const hosts = policy();
    expect(hosts.checkHost('evil.example:18960')).toMatchObject({ ok: false });
    expect(hosts.checkHost(undefined)).toMatchObject({ ok: false, reason: 'the request has no Host header' });
    expect(hosts.checkHost('127.0.0.1:18961')).toMatchObject({ ok: false });
    expect(hosts.checkHost('localhost')).toMatchObject({ ok: false });
    const refusal = hosts.checkHost('evil.example:18960');
    expect(!refusal.ok && refusal.reason).toContain('--allowed-host');
  });

  it('must answer to loopback names on its own port and to its --host', () => {
    const hosts = policy({ listenHost: '192.168.7.20' });
    for (const host of ['127.0.0.1:18960', 'localhost:18960', '[::1]:18960', '127.0.0.2:18960', '192.168.7.20:18960']) {
      expect(hosts.checkHost(host), host).toMatchObject({ ok: true });
    }
    expect(hosts.checkHost('192.168.7.21:18960')).toMatchObject({ ok: false });
  });

  it('must answer to this machine\'s addresses when it listens on every interface, but never to a name', () => {
    const hosts = policy({ listenHost: '0.0.0.0' });
    expect(hosts.checkHost('192.168.7.20:18960')).toMatchObject({ ok: true });
    expect(hosts.checkHost('[fe80::1]:18960')).toMatchObject({ ok: true });
    expect(hosts.checkHost('10.1.1.1:18960')).toMatchObject({ ok: false });
    expect(hosts.checkHost('studio.lan:18960')).toMatchObject({ ok: false });
  });

  it('must answer to --allowed-host names, on any port or on the one given', () => {
    const hosts = policy({ allowedHosts: ['studio.lan', 'proxy.example:443'] });
    expect(hosts.checkHost('studio.lan:18960')).toMatchObject({ ok: true });
    expect(hosts.checkHost('studio.lan')).toMatchObject({ ok: true });
    expect(hosts.checkHost('proxy.example:443')).toMatchObject({ ok: true });
    expect(hosts.checkHost('proxy.example:8443')).toMatchObject({ ok: false });
    expect(() => policy({ allowedHosts: ['not a host'] })).toThrow('--allowed-host');
  });

  it('must compare a page\'s Origin against the same names, not against its Host', () => {
    const hosts = policy({ allowedHosts: ['proxy.example'], allowedOrigins: ['https://studio.example'] });
    expect(hosts.isOriginAllowed(undefined)).toBe(true);
    expect(hosts.isOriginAllowed('http://127.0.0.1:18960')).toBe(true);
    expect(hosts.isOriginAllowed('https://proxy.example')).toBe(true);
    expect(hosts.isOriginAllowed('https://studio.example')).toBe(true);
    for (const origin of ['http://evil.example:18960', 'http://localhost:5173', 'null', 'file://', 'chrome-extension://abc', 'not a url']) {
      expect(hosts.isOriginAllowed(origin), origin).toBe(false);
    }
    expect(policy({ allowedOrigins: ['*'] }).isOriginAllowed('http://evil.example')).toBe(true);
  });

  it('must count only pages of its own names as its own pages, not --allow-origin pages', () => {
    const hosts = policy({ allowedOrigins: ['http://127.0.0.1:5173', '*'] });
    expect(hosts.isOwnPage(undefined)).toBe(true);
    expect(hosts.isOwnPage('http://localhost:18960')).toBe(true);
    expect(hosts.isOwnPage('http://127.0.0.1:5173')).toBe(false);
    expect(hosts.isOwnPage('https://evil.example')).toBe(false);
  });
});
