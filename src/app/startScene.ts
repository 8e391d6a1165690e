import { type AvatarScene, createScene } from '../render/scene';
import type { MessageArea } from './messageArea';
import type { AppOptions } from './urlOptions';

/**
 * Creates the three.js scene on the page's canvas at the window's size, and marks the page
 * with the render quality tier (html[data-quality], which the stylesheet reads). Without WebGL
 * there is nothing to show: the message says so and what to try, and null is returned.
 */
export function startScene(canvas: HTMLCanvasElement, options: AppOptions, messages: MessageArea): AvatarScene | null {
  try {
    const scene = createScene({ canvas, background: options.background, framing: options.framing, mirror: options.mirror, quality: options.quality, width: window.innerWidth, height: window.innerHeight });
    document.documentElement.dataset.quality = scene.quality;
    return scene;
  } catch (error) {
    messages.show({
      kind: 'error',
      title: 'This browser could not start 3D graphics (WebGL 2)',
      detail: `${error instanceof Error ? error.message : String(error)}. Turn on hardware acceleration in the browser settings, update the graphics driver, or try another browser (Chrome, Edge, Firefox).`,
    });
    return null;
  }
}
