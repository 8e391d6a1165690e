import { requireElement } from './dom';

export type MessageKind = 'error' | 'warning' | 'info';

/** One message for the person at the screen: what happened and what to do. */
export interface UserMessage {
  readonly kind: MessageKind;
  /** What happened, short. */
  readonly title: string;
  /** Details and what to do. */
  readonly detail: string;
  /** Messages with the same key replace each other (e.g. one per failing subsystem). */
  readonly key?: string;
  /** Removes the message after this many ms; errors stay until dismissed when absent. */
  readonly timeoutMs?: number;
}

/** Messages kept for the debug hook. */
const HISTORY = 50;

/**
 * The message area under the status bar. Messages are never only logged: each is shown here
 * (and written to the console as a warning, for bug reports).
 */
export class MessageArea {
  private readonly root = requireElement('messages', HTMLDivElement);
  private readonly byKey = new Map<string, HTMLElement>();
  /** Every message shown, newest last (for window.__hoten.messages()). */
  readonly history: UserMessage[] = [];

  show(message: UserMessage): void {
    this.history.push(message);
    if (this.history.length > HISTORY) this.history.shift();
    console.warn(`hoten: ${message.title} ${message.detail}`);
    if (message.key !== undefined) this.byKey.get(message.key)?.remove();
    const element = document.createElement('div');
    element.className = 'message';
    element.dataset.kind = message.kind;
    element.setAttribute('role', message.kind === 'error' ? 'alert' : 'status');
    const title = document.createElement('div');
    title.className = 'title';
    title.textContent = message.title;
    const detail = document.createElement('div');
    detail.className = 'detail';
    detail.textContent = message.detail;
    const close = document.createElement('button');
    close.className = 'close';
    close.type = 'button';
    close.setAttribute('aria-label', 'Dismiss');
    close.textContent = '×';
    close.addEventListener('click', () => this.remove(element, message.key));
    element.append(title, close, detail);
    this.root.append(element);
    if (message.key !== undefined) this.byKey.set(message.key, element);
    if (message.timeoutMs !== undefined) window.setTimeout(() => this.remove(element, message.key), message.timeoutMs);
  }

  /** Removes the message shown under `key`, if any (the problem went away). */
  clear(key: string): void {
    const element = this.byKey.get(key);
    if (element !== undefined) this.remove(element, key);
  }

  private remove(element: HTMLElement, key: string | undefined): void {
    element.remove();
    if (key !== undefined && this.byKey.get(key) === element) this.byKey.delete(key);
  }
}
