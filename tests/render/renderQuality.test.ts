import { describe, expect, it } from 'vitest';
import { createQualityContext, isSoftwareRenderer, parseQuality, QUALITY_SETTINGS } from '../../src/render/renderQuality';

/** Just enough of a WebGL 2 context: the renderer's name and its antialias attribute. */
function fakeContext(renderer: string, antialias: boolean) {
  const lost = { count: 0 };
  const gl = {
    RENDERER: 0x1f01,
    getExtension(name: string) {
      if (name === 'WEBGL_debug_renderer_info') return { UNMASKED_RENDERER_WEBGL: 0x9246 };
      if (name === 'WEBGL_lose_context') return { loseContext: () => lost.count++ };
      return null;
    },
    getParameter: (parameter: number) => (parameter === 0x9246 ? renderer : 'WebKit WebGL'),
    getContextAttributes: () => ({ antialias }),
  };
  return { gl: gl as unknown as WebGL2RenderingContext, lost };
}

/** A canvas whose contexts name `renderer`; records the attributes asked for and the replacement. */
function fakeCanvas(renderer: string) {
  const requests: WebGLContextAttributes[] = [];
  const contexts: ReturnType<typeof fakeContext>[] = [];
  const replaced: unknown[] = [];
  const make = (): HTMLCanvasElement =>
    ({
      getContext(kind: string, attributes: WebGLContextAttributes) {
        expect(kind).toBe('webgl2');
        requests.push(attributes);
        const context = fakeContext(renderer, attributes.antialias === true);
        contexts.push(context);
        return context.gl;
      },
      cloneNode: () => make(),
      replaceWith(other: unknown) {
        replaced.push(other);
      },
    }) as unknown as HTMLCanvasElement;
  return { canvas: make(), requests, contexts, replaced };
}

const SWIFTSHADER = 'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)';
const GPU = 'ANGLE (NVIDIA, NVIDIA GeForce RTX 3060 (0x00002504) Direct3D11 vs_5_0 ps_5_0, D3D11)';

describe('isSoftwareRenderer', () => {
  it.each([SWIFTSHADER, 'llvmpipe (LLVM 15.0.6, 256 bits)', 'Microsoft Basic Render Driver', 'Google SwiftShader'])('must call %s software', (name) => {
    expect(isSoftwareRenderer(name)).toBe(true);
  });

  it.each([GPU, 'Apple M2', 'Mesa Intel(R) UHD Graphics 620 (KBL GT2)', 'ANGLE (AMD, AMD Radeon RX 6800 XT, OpenGL 4.6)'])('must call %s a GPU', (name) => {
    expect(isSoftwareRenderer(name)).toBe(false);
  });
});

describe('parseQuality', () => {
  it('must default to auto quietly and accept auto, high and low in any case', () => {
    expect(parseQuality('')).toEqual({ quality: 'auto', warning: null });
    expect(parseQuality('?quality=')).toEqual({ quality: 'auto', warning: null });
    expect(parseQuality('?quality=HIGH').quality).toBe('high');
    expect(parseQuality(new URLSearchParams({ quality: ' low ' })).quality).toBe('low');
  });

  it('must fall back to auto with a warning naming what is accepted', () => {
    expect(parseQuality('?quality=ultra')).toEqual({ quality: 'auto', warning: 'Ignored quality=ultra: use quality=auto, high or low.' });
  });
});

describe('createQualityContext', () => {
  const attributes = { alpha: true, preserveDrawingBuffer: true };

  it('must keep the first, unsampled context on a software renderer and pick the low tier', () => {
    const canvas = fakeCanvas(SWIFTSHADER);
    const made = createQualityContext(canvas.canvas, 'auto', attributes);
    expect(made).toMatchObject({ canvas: canvas.canvas, quality: 'low', renderer: SWIFTSHADER });
    expect(canvas.requests).toEqual([{ ...attributes, antialias: QUALITY_SETTINGS.low.antialias }]);
    expect(canvas.replaced).toEqual([]);
  });

  it('must put a multisampled copy of the canvas in its place on a GPU and release the first context', () => {
    const canvas = fakeCanvas(GPU);
    const made = createQualityContext(canvas.canvas, 'auto', attributes);
    expect(made?.quality).toBe('high');
    expect(canvas.requests.map((r) => r.antialias)).toEqual([QUALITY_SETTINGS.low.antialias, QUALITY_SETTINGS.high.antialias]);
    expect(canvas.replaced).toEqual([made?.canvas]);
    expect(made?.canvas).not.toBe(canvas.canvas);
    expect(canvas.contexts[0].lost.count).toBe(1);
    expect(made?.gl).toBe(canvas.contexts[1].gl);
  });

  it('must make exactly the forced tier with ?quality=high or low, whatever the renderer', () => {
    const high = fakeCanvas(SWIFTSHADER);
    expect(createQualityContext(high.canvas, 'high', attributes)?.quality).toBe('high');
    expect(high.requests.map((r) => r.antialias)).toEqual([true]);
    const low = fakeCanvas(GPU);
    expect(createQualityContext(low.canvas, 'low', attributes)?.quality).toBe('low');
    expect(low.requests.map((r) => r.antialias)).toEqual([false]);
    expect(low.replaced).toEqual([]);
  });

  it('must give null without WebGL 2', () => {
    const canvas = { getContext: () => null } as unknown as HTMLCanvasElement;
    expect(createQualityContext(canvas, 'auto', attributes)).toBeNull();
  });
});
