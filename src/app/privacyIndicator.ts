import { requireElement, setText } from './dom';
import type { PrivacyStatus } from './privacyStatus';

/** The privacy pill at the top right: what leaves the sensor's computer (see privacyStatus.ts). */
export class PrivacyIndicator {
  private readonly root = requireElement('privacy-indicator', HTMLDivElement);
  private readonly text = requireElement('privacy-text', HTMLSpanElement);

  show(status: PrivacyStatus): void {
    this.root.dataset.level = status.level;
    this.root.title = status.detail;
    setText(this.text, status.title);
  }
}
