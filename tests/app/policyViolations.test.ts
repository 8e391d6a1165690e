import { describe, expect, it } from 'vitest';
import { describePolicyViolation } from '../../src/app/policyViolations';

describe('describePolicyViolation', () => {
  it('must name the blocked origin and the bridge flag that allows it, for a download or a connection', () => {
    const message = describePolicyViolation({ blockedURI: 'https://models.example/people/ann.vrm', effectiveDirective: 'connect-src' });
    expect(message).toMatchObject({ kind: 'error', key: 'policy:https://models.example' });
    expect(message?.detail).toContain('--allow-connect https://models.example');
    const socket = describePolicyViolation({ blockedURI: 'ws://10.0.0.5:8080/ws', effectiveDirective: 'connect-src' });
    expect(socket?.detail).toContain('--allow-connect ws://10.0.0.5:8080');
    expect(describePolicyViolation({ blockedURI: 'https://cdn.example/t.png', effectiveDirective: 'img-src' })?.detail).toContain('an image');
  });

  it('must not offer the flag for scripts, and stay silent for inline, eval and extension reports', () => {
    const script = describePolicyViolation({ blockedURI: 'https://cdn.example/x.js', effectiveDirective: 'script-src-elem' });
    expect(script?.detail).not.toContain('--allow-connect');
    for (const blockedURI of ['inline', 'eval', 'chrome-extension://abc/x.js', '']) {
      expect(describePolicyViolation({ blockedURI, effectiveDirective: 'script-src' }), blockedURI).toBeNull();
    }
  });
});
