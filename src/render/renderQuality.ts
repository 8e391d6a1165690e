/**
 * Render quality tiers. A GPU draws the scene at full quality in well under a frame; a
 * software rasterizer (SwiftShader, llvmpipe: what a browser falls back to without a usable
 * GPU, and what headless test machines have) draws 4–10 frames per second and takes seconds to
 * start. There the cheaper tier keeps the look (same lights, materials and soft shadow) and
 * drops what costs most on a CPU: multisampling and the large shadow map.
 *
 * `?quality=auto` (the default) picks `low` for a software renderer, `high` otherwise;
 * `?quality=high` and `?quality=low` force a tier.
 */
export type RenderQuality = 'high' | 'low';

/** What the page asks for. */
export type QualityRequest = 'auto' | RenderQuality;

export const QUALITY_REQUESTS: readonly QualityRequest[] = ['auto', 'high', 'low'];

export interface QualitySettings {
  /** Multisampled drawing buffer (a context attribute: fixed when the context is made). */
  readonly antialias: boolean;
  /** Width and height of the key light's shadow map, texels. */
  readonly shadowMapSize: number;
}

export const QUALITY_SETTINGS: Readonly<Record<RenderQuality, QualitySettings>> = Object.freeze({
  high: Object.freeze({ antialias: true, shadowMapSize: 2048 }),
  // Measured in headless Chromium with SwiftShader at 1280×720: see README, Measured.
  low: Object.freeze({ antialias: false, shadowMapSize: 1024 }),
});

/** Renderer names of CPU rasterizers, as WEBGL_debug_renderer_info reports them. */
const SOFTWARE_RENDERER = /swiftshader|llvmpipe|softpipe|software|microsoft basic render/i;

/** True when `rendererName` (UNMASKED_RENDERER_WEBGL, or RENDERER) names a software rasterizer. Pure. */
export function isSoftwareRenderer(rendererName: string): boolean {
  return SOFTWARE_RENDERER.test(rendererName);
}

/** The renderer's name from WEBGL_debug_renderer_info, or the masked RENDERER string when the extension is absent. */
export function rendererName(gl: WebGL2RenderingContext): string {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(gl.getParameter(info === null ? gl.RENDERER : info.UNMASKED_RENDERER_WEBGL) ?? '');
}

export interface QualityContext {
  /** The canvas with the context: the one given, or a copy that took its place in the page. */
  readonly canvas: HTMLCanvasElement;
  readonly gl: WebGL2RenderingContext;
  readonly quality: RenderQuality;
  /** The renderer's name (for the debug hook and messages). */
  readonly renderer: string;
}

/**
 * Creates the WebGL 2 context for the requested tier. `auto` first makes the low tier's
 * context (no multisampling) and reads the renderer's name: a software renderer keeps it; on
 * a GPU a copy of the canvas (same id and attributes) takes the canvas's place in the page
 * with a multisampled context and the first context is released. The cheap case is the one
 * where creating a context is slow (a quarter of a second with SwiftShader); a GPU makes the
 * second one in milliseconds. Context attributes cannot change once a context exists, and
 * failIfMajorPerformanceCaveat does not tell here: Chromium grants SwiftShader contexts with it.
 *
 * @returns null when the browser gives no WebGL 2 context at all.
 */
export function createQualityContext(canvas: HTMLCanvasElement, request: QualityRequest, attributes: WebGLContextAttributes): QualityContext | null {
  const first: RenderQuality = request === 'high' ? 'high' : 'low';
  const gl = canvas.getContext('webgl2', { ...attributes, antialias: QUALITY_SETTINGS[first].antialias });
  if (gl === null) return null;
  const renderer = rendererName(gl);
  if (request !== 'auto' || isSoftwareRenderer(renderer)) return { canvas, gl, quality: first, renderer };
  const upgraded = canvas.cloneNode(false) as HTMLCanvasElement;
  const better = upgraded.getContext('webgl2', { ...attributes, antialias: QUALITY_SETTINGS.high.antialias });
  // A GPU that gives one context but not a second: keep the first, at the high tier's other settings.
  if (better === null) return { canvas, gl, quality: 'high', renderer };
  canvas.replaceWith(upgraded);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return { canvas: upgraded, gl: better, quality: 'high', renderer };
}

/**
 * Reads `quality` from a query string or URLSearchParams. Pure. Missing or empty: auto,
 * quietly; an unknown value: auto and a warning that says what is accepted.
 */
export function parseQuality(query: string | URLSearchParams): { readonly quality: QualityRequest; readonly warning: string | null } {
  const params = typeof query === 'string' ? new URLSearchParams(query) : query;
  const raw = params.get('quality');
  if (raw === null || raw.trim() === '') return { quality: 'auto', warning: null };
  const value = raw.trim().toLowerCase();
  if ((QUALITY_REQUESTS as readonly string[]).includes(value)) return { quality: value as QualityRequest, warning: null };
  return { quality: 'auto', warning: `Ignored quality=${raw}: use quality=auto, high or low.` };
}
