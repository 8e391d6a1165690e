import { requireElement, setText } from './dom';
import type { StatsSnapshot } from './frameStats';

/** Redraws per second: the numbers are means, faster updates would only flicker. */
const REFRESH_MS = 250;

function ms(value: number): string {
  return Number.isFinite(value) ? `${value.toFixed(1)} ms` : '–';
}

/** The stats panel (key S): render fps, frame age, sensor-to-screen age, worker and main-thread time, and the people shown. */
export class StatsPanel {
  private readonly root = requireElement('stats', HTMLElement);
  private readonly fps = requireElement('stat-fps', HTMLElement);
  private readonly age = requireElement('stat-age', HTMLElement);
  private readonly wire = requireElement('stat-wire', HTMLElement);
  private readonly worker = requireElement('stat-worker', HTMLElement);
  private readonly main = requireElement('stat-main', HTMLElement);
  private readonly people = requireElement('stat-people', HTMLElement);
  private readonly read: () => StatsSnapshot;
  private readonly readPeople: () => string;
  private timer: number | null = null;

  /** @param readPeople the people line (describePeople in peopleSummary.ts). */
  constructor(read: () => StatsSnapshot, readPeople: () => string = () => '–') {
    this.read = read;
    this.readPeople = readPeople;
  }

  setVisible(visible: boolean): void {
    this.root.hidden = !visible;
    if (visible && this.timer === null) {
      this.refresh();
      this.timer = window.setInterval(() => this.refresh(), REFRESH_MS);
    } else if (!visible && this.timer !== null) {
      window.clearInterval(this.timer);
      this.timer = null;
    }
  }

  private refresh(): void {
    const stats = this.read();
    setText(this.fps, `${stats.fps} fps`);
    setText(this.age, ms(stats.frameAgeMs));
    setText(this.wire, ms(stats.wireAgeMs));
    setText(this.worker, ms(stats.workerMs));
    setText(this.main, ms(stats.mainThreadMs));
    setText(this.people, this.readPeople());
  }
}
