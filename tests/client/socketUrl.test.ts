import { describe, expect, it } from 'vitest';
import { resolveSocketUrl } from '../../src/client/socketUrl';

describe('resolveSocketUrl', () => {
  it('must use the page origin and /ws by default', () => {
    expect(resolveSocketUrl(null, 'default', 'http://127.0.0.1:8080/?bg=green')).toBe('ws://127.0.0.1:8080/ws');
    expect(resolveSocketUrl(null, 'default', 'https://example.org/app/index.html#x')).toBe('wss://example.org/ws');
  });

  it('must put a non-default room in the query', () => {
    expect(resolveSocketUrl(null, 'studio-2', 'http://localhost:8080/')).toBe('ws://localhost:8080/ws?room=studio-2');
    expect(resolveSocketUrl('ws://10.0.0.5:9000/ws', 'studio', 'http://localhost:5173/')).toBe('ws://10.0.0.5:9000/ws?room=studio');
  });

  it('must keep a room the server URL names already', () => {
    expect(resolveSocketUrl('ws://h:1/ws?room=a', 'b', 'http://x/')).toBe('ws://h:1/ws?room=a');
  });
});
