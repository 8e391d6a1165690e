import { describeConnectionState, type ConnectionState } from '../client/connectionState';
import { requireElement, setText } from './dom';

/** How often the retry countdown is redrawn while disconnected, ms. */
const COUNTDOWN_MS = 250;

/**
 * The connection pill at the top left: a coloured dot (data-kind) and one line of text, with
 * "Retry now" while disconnected. The full reason is in the pill's tooltip.
 */
export class StatusPill {
  private readonly root = requireElement('status', HTMLDivElement);
  private readonly text = requireElement('status-text', HTMLSpanElement);
  private readonly retry = requireElement('status-retry', HTMLButtonElement);
  private state: ConnectionState = { kind: 'stopped' };
  private timer: number | null = null;

  constructor(onRetry: () => void) {
    this.retry.addEventListener('click', onRetry);
  }

  show(state: ConnectionState): void {
    this.state = state;
    this.root.dataset.kind = state.kind;
    this.retry.hidden = state.kind !== 'disconnected' && state.kind !== 'failed';
    this.root.title = state.kind === 'disconnected' || state.kind === 'failed' ? state.reason : 'url' in state ? state.url : '';
    this.redraw();
    if (state.kind === 'disconnected' && this.timer === null) {
      this.timer = window.setInterval(() => this.redraw(), COUNTDOWN_MS);
    } else if (state.kind !== 'disconnected' && this.timer !== null) {
      window.clearInterval(this.timer);
      this.timer = null;
    }
  }

  /** A source in the page (camera, video) instead of the bridge: its own line and dot. */
  showSource(kind: 'starting' | 'live' | 'failed', text: string): void {
    if (this.timer !== null) window.clearInterval(this.timer);
    this.timer = null;
    this.root.dataset.kind = kind === 'starting' ? 'connecting' : kind;
    this.retry.hidden = true;
    this.root.title = text;
    setText(this.text, text);
  }

  private redraw(): void {
    setText(this.text, describeConnectionState(this.state, performance.now()));
  }
}
