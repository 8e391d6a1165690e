import { requireElement, setText } from './dom';
import { OVERLAY_LABELS } from './overlayColors';

/** What the privacy entry of the legend says: absent, joints the bridge did not send, or joints this page ignores. */
export type LegendPrivacy = 'off' | 'not-sent' | 'ignored';

/** Legend text of the privacy entry while privacy works on this page only (the bridge still sends the joints). */
export const IGNORED_HERE_LABEL = 'ignored here: privacy';

/** The overlay's legend (colours after the paper's figure 3), the privacy entry while privacy is on, and the current segment id. */
export class OverlayLegend {
  private readonly root = requireElement('legend', HTMLElement);
  private readonly segment = requireElement('legend-segment', HTMLSpanElement);
  private readonly privacyEntry = requireElement('legend-withheld', HTMLLIElement);
  private readonly privacyText = requireElement('legend-withheld-text', HTMLSpanElement);
  private shown = -2;
  private privacyShown: LegendPrivacy | null = null;

  setVisible(visible: boolean): void {
    this.root.hidden = !visible;
  }

  /** Called per display frame; touches the DOM only when the segment changes. */
  showSegment(segment: number): void {
    if (segment === this.shown) return;
    this.shown = segment;
    setText(this.segment, segment < 0 ? '–' : String(segment));
  }

  /** Called per display frame with the overlay shown; touches the DOM only when the privacy state changes. */
  showPrivacy(privacy: LegendPrivacy): void {
    if (privacy === this.privacyShown) return;
    this.privacyShown = privacy;
    this.privacyEntry.hidden = privacy === 'off';
    if (privacy !== 'off') setText(this.privacyText, privacy === 'not-sent' ? OVERLAY_LABELS.withheld : IGNORED_HERE_LABEL);
  }
}
