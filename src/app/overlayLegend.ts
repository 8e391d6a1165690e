import { requireElement, setText } from './dom';

/** The overlay's legend (colours after the paper's figure 3) and the current segment id. */
export class OverlayLegend {
  private readonly root = requireElement('legend', HTMLElement);
  private readonly segment = requireElement('legend-segment', HTMLSpanElement);
  private shown = -2;

  setVisible(visible: boolean): void {
    this.root.hidden = !visible;
  }

  /** Called per display frame; touches the DOM only when the segment changes. */
  showSegment(segment: number): void {
    if (segment === this.shown) return;
    this.shown = segment;
    setText(this.segment, segment < 0 ? '–' : String(segment));
  }
}
