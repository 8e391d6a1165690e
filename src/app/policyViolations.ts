import type { MessageArea, UserMessage } from './messageArea';

/**
 * When the bridge's Content-Security-Policy (docs/security.md) blocks a request, the page
 * says what was blocked and how to allow it, instead of leaving a bare "Failed to fetch".
 */

/** The fields of a SecurityPolicyViolationEvent this needs. */
export interface PolicyViolation {
  readonly blockedURI: string;
  readonly effectiveDirective: string;
}

/** The message for one violation; null for one that needs no words (a browser extension's, or an inline one the page never makes). */
export function describePolicyViolation(violation: PolicyViolation): UserMessage | null {
  const blocked = violation.blockedURI;
  if (!URL.canParse(blocked)) return null;
  const url = new URL(blocked);
  if (url.protocol !== 'http:' && url.protocol !== 'https:' && url.protocol !== 'ws:' && url.protocol !== 'wss:') return null;
  const origin = url.origin;
  const what = violation.effectiveDirective === 'img-src' ? 'an image' : violation.effectiveDirective === 'connect-src' ? 'a download or connection' : 'a resource';
  if (violation.effectiveDirective !== 'connect-src' && violation.effectiveDirective !== 'img-src') {
    return { kind: 'error', key: `policy:${origin}`, title: 'The page\'s security policy blocked a file', detail: `It blocked ${what} from ${origin} (${violation.effectiveDirective}). The page runs only its own code.` };
  }
  return {
    kind: 'error',
    key: `policy:${origin}`,
    title: 'The page\'s security policy blocked a request',
    detail: `It blocked ${what} to ${origin}: the page may load avatars from and connect to its own bridge only. To allow ${origin}, start the bridge with --allow-connect ${origin}.`,
  };
}

/** Shows a message for every policy violation of this document from now on. */
export function watchPolicyViolations(messages: MessageArea): void {
  document.addEventListener('securitypolicyviolation', (event) => {
    const message = describePolicyViolation(event);
    if (message !== null) messages.show(message);
  });
}
