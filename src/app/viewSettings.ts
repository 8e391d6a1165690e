import type { AppState, AppStore } from '../client/appState';
import type { AvatarScene } from '../render/scene';
import type { OverlayLegend } from './overlayLegend';
import type { RenderLoop } from './renderLoop';
import type { StatsPanel } from './statsPanel';

/** Everything a view setting changes. */
export interface ViewTargets {
  readonly scene: AvatarScene;
  readonly loop: RenderLoop;
  readonly statsPanel: StatsPanel;
  readonly legend: OverlayLegend;
  /** The element holding every control (#ui). */
  readonly controls: HTMLElement;
  /** <html>: gets the class "transparent" for ?bg=transparent. */
  readonly root: HTMLElement;
}

/**
 * Applies the view settings of the store (UI shown, overlay, stats, mirror, framing,
 * background) to the scene and the page, now and on every change.
 */
export function bindViewSettings(store: AppStore, targets: ViewTargets): void {
  const apply = (state: AppState, previous: AppState | null): void => {
    if (previous === null || state.ui !== previous.ui) {
      targets.controls.hidden = !state.ui;
      targets.scene.setControlsShown(state.ui);
    }
    if (previous === null || state.overlay !== previous.overlay) {
      targets.loop.setOverlayVisible(state.overlay);
      targets.legend.setVisible(state.overlay);
    }
    if (previous === null || state.stats !== previous.stats) targets.statsPanel.setVisible(state.stats);
    if (previous === null || state.mirror !== previous.mirror) {
      targets.scene.setMirror(state.mirror);
      targets.loop.setMirror(state.mirror);
    }
    if (previous === null || state.framing !== previous.framing) targets.scene.setFraming(state.framing);
    if (previous === null || state.background !== previous.background) {
      targets.scene.setBackground(state.background);
      // The page behind the canvas must be transparent too, or OBS would see its colour.
      targets.root.classList.toggle('transparent', state.background.kind === 'transparent');
    }
  };
  apply(store.state, null);
  store.subscribe((state, previous) => apply(state, previous));
}
