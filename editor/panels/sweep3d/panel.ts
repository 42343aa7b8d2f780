/**
 * The 3-D sweep panel: previews a profile swept along the editor's 2-D spline lifted to 3-D by a height per knot, in
 * rotation-minimizing or Frenet frames, with orbit controls, a radius slider and OBJ/GLB export. Renders with three.js
 * when WebGL is available, else with a Canvas 2D painter's-algorithm fallback of the same mesh.
 *
 * Test state on the root element (read-only): `data-frames` ('rmf' | 'frenet'), `data-vertices`, `data-triangles`,
 * `data-renderer` ('webgl' | 'canvas2d'), `data-radius`, and `data-error` while the last update failed.
 * @module
 */
import { type HermiteSpline, type Mesh, toGLB, toOBJ } from 'hermite';
import { download } from '../dom.ts';
import {
  buildScene,
  circleProfile,
  type FrameKind,
  liftPath,
  pathExtent,
  profileExtent,
  type SceneData,
} from './geometry.ts';
import { installStyles } from './styles.ts';
import { type RendererKind, type SceneView, webglAvailable } from './view.ts';
import { CanvasView } from './view-canvas.ts';
import { WebGLView } from './view-webgl.ts';

/** What the panel sweeps. */
export interface SweepInput {
  /** The editor's 2-D spline, world units. */
  path2d: HermiteSpline;
  /** One z per knot of `path2d` (missing ones repeat the last, extra ones are ignored). */
  heights: readonly number[];
  /** A 2-D profile spline, closed for caps and a solid tube; default a circle of radius `radius`. */
  profile?: HermiteSpline;
  /** Outer radius of the profile, world units: the circle's radius, or a custom profile scaled to it. */
  radius?: number;
}

export interface SweepPanel {
  /** Rebuilds the preview. Geometry errors (from `sweep`) are shown in the status line, not thrown. */
  update(input: SweepInput): void;
  setFrames(kind: FrameKind): void;
  /** The current mesh as Wavefront OBJ. Throws if no mesh has been built yet. */
  exportOBJ(): string;
  /** The current mesh as binary glTF 2.0. Throws if no mesh has been built yet. */
  exportGLB(): Uint8Array;
  /** The panel root, already appended to the host. */
  readonly element: HTMLElement;
  dispose(): void;
}

export interface SweepPanelOptions {
  /** Called with the status line's text whenever it changes. */
  onStatus?(text: string): void;
  /** Force a renderer; default 'auto' (WebGL if available, else Canvas 2D). */
  renderer?: 'auto' | RendererKind;
  /** The base name of the panel's OBJ and GLB downloads (both alike); default 'sweep'. */
  fileName?(): string;
  /** Called when the user picks frames or lets go of the radius slider (to save them). */
  onSettings?(settings: { frames: FrameKind; radius: number | null }): void;
}

const html = <K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Partial<HTMLElementTagNameMap[K]> = {},
  attrs: Record<string, string> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] => {
  const el = Object.assign(document.createElement(tag), props);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  el.append(...children);
  return el;
};

/** Three significant digits, without exponent for everyday sizes. */
const fmt = (x: number) => (Math.abs(x) >= 1000 ? x.toFixed(0) : Number(x.toPrecision(3)).toString());

function createView(viewport: HTMLElement, choice: 'auto' | RendererKind): SceneView {
  const canvas = () => {
    const c = html('canvas', {}, { 'aria-hidden': 'true' });
    viewport.prepend(c);
    return c;
  };
  if (choice !== 'canvas2d' && webglAvailable()) {
    const c = canvas();
    try {
      return new WebGLView(c);
    } catch {
      c.remove();
    }
  }
  return new CanvasView(canvas());
}

export function createSweepPanel(host: HTMLElement, options: SweepPanelOptions = {}): SweepPanel {
  installStyles(host.ownerDocument);
  const root = html('section', { className: 'sweep3d' }, { 'aria-label': '3D sweep preview' });
  const title = html('span', { className: 'sweep3d-title', textContent: '3D sweep' });
  const rmf = html('button', { type: 'button', textContent: 'RMF', title: 'Rotation-minimizing frames' });
  const frenet = html('button', { type: 'button', textContent: 'Frenet', title: 'Frenet frames: they flip' });
  const frameGroup = html('div', { className: 'sweep3d-seg' }, { role: 'group', 'aria-label': 'Frames' }, rmf, frenet);
  const slider = html('input', { type: 'range', min: '0', max: '1', step: 'any' }, { 'aria-label': 'Radius' });
  const radiusOut = html('output', {}, { 'aria-hidden': 'true' });
  const radiusLabel = html('label', { className: 'sweep3d-radius' }, {}, 'Radius', slider, radiusOut);
  const fitButton = html('button', { type: 'button', textContent: 'Fit', title: 'Fit the view (double-click, 0)' });
  const objButton = html('button', { type: 'button', textContent: 'Export OBJ' });
  const glbButton = html('button', { type: 'button', textContent: 'Export GLB' });
  const actions = html('div', { className: 'sweep3d-actions' }, {}, fitButton, objButton, glbButton);
  const toolbar = html('div', { className: 'sweep3d-toolbar' }, { role: 'toolbar' }, title, frameGroup, radiusLabel);
  toolbar.append(actions);
  const legend = html('div', { className: 'sweep3d-legend' }, { 'aria-hidden': 'true' });
  legend.append(
    html('span', { className: 'n', textContent: 'N normal' }),
    html('span', { className: 'b', textContent: 'B binormal' }),
    html('span', { className: 's', textContent: 'stripe: profile start' }),
  );
  const hint = html('div', {
    className: 'sweep3d-hint',
    textContent: 'drag: orbit · shift-drag: pan · wheel: zoom · double-click: fit',
  });
  const viewport = html(
    'div',
    { className: 'sweep3d-viewport', tabIndex: 0 },
    { role: 'img', 'aria-label': 'Swept mesh; arrow keys orbit, + and − zoom, 0 fits' },
    legend,
    hint,
  );
  const status = html('output', { className: 'sweep3d-status' }, { 'aria-live': 'polite' });
  root.append(toolbar, viewport, status);
  host.append(root);

  const view = createView(viewport, options.renderer ?? 'auto');
  root.dataset.renderer = view.kind;

  let frames: FrameKind = 'rmf';
  let input: SweepInput | undefined;
  let path3d: HermiteSpline | undefined;
  let radius: number | undefined;
  let scene: SceneData | undefined;
  let mesh: Mesh | undefined;
  let queued = 0;
  let disposed = false;

  const setStatus = (text: string, error = false) => {
    status.textContent = text;
    status.toggleAttribute('data-error', error);
    options.onStatus?.(text);
  };

  const syncFrames = () => {
    root.dataset.frames = frames;
    rmf.setAttribute('aria-pressed', String(frames === 'rmf'));
    frenet.setAttribute('aria-pressed', String(frames === 'frenet'));
  };

  const rebuild = () => {
    cancelAnimationFrame(queued);
    queued = 0;
    if (!input || !path3d || radius === undefined) return;
    try {
      const custom = input.profile;
      const profile = custom ?? circleProfile(radius);
      const scale = custom ? radius / (profileExtent(custom) || 1) : 1;
      const next = buildScene({ path: path3d, profile, scale, radius, frames });
      view.setScene(next, scene === undefined);
      scene = next;
      mesh = next.mesh;
      const vertices = mesh.positions.length / 3;
      const triangles = mesh.indices.length / 3;
      root.dataset.vertices = String(vertices);
      root.dataset.triangles = String(triangles);
      root.removeAttribute('data-error');
      const kind = frames === 'rmf' ? 'RMF' : 'Frenet';
      const renderer = view.kind === 'webgl' ? 'WebGL' : 'Canvas 2D';
      setStatus(
        `${vertices.toLocaleString('en-US')} vertices · ${triangles.toLocaleString('en-US')} triangles · ` +
          `${kind} frames · ${path3d.closed ? 'closed' : 'open'} path · ${renderer}`,
      );
    } catch (e) {
      root.dataset.error = e instanceof Error ? e.message : String(e);
      setStatus(`Cannot sweep: ${root.dataset.error}`, true);
    }
  };

  const schedule = () => {
    if (!queued) queued = requestAnimationFrame(rebuild);
  };

  const showRadius = () => {
    if (radius === undefined) return;
    slider.value = String(radius);
    radiusOut.textContent = fmt(radius);
    root.dataset.radius = String(radius);
  };

  const settingsChanged = () => options.onSettings?.({ frames, radius: radius ?? null });
  rmf.addEventListener('click', () => {
    panel.setFrames('rmf');
    settingsChanged();
  });
  frenet.addEventListener('click', () => {
    panel.setFrames('frenet');
    settingsChanged();
  });
  slider.addEventListener('change', settingsChanged);
  slider.addEventListener('input', () => {
    radius = Number(slider.value);
    radiusOut.textContent = fmt(radius);
    root.dataset.radius = String(radius);
    schedule();
  });
  fitButton.addEventListener('click', () => view.fit());
  viewport.addEventListener('dblclick', () => view.fit());
  objButton.addEventListener('click', () => {
    if (mesh) download(`${options.fileName?.() ?? 'sweep'}.obj`, new Blob([panel.exportOBJ()], { type: 'model/obj' }));
  });
  glbButton.addEventListener('click', () => {
    if (mesh)
      download(
        `${options.fileName?.() ?? 'sweep'}.glb`,
        new Blob([panel.exportGLB() as Uint8Array<ArrayBuffer>], { type: 'model/gltf-binary' }),
      );
  });
  viewport.addEventListener('keydown', (e) => {
    const step = ((e.shiftKey ? 15 : 5) * Math.PI) / 180;
    const keys: Record<string, () => void> = {
      ArrowLeft: () => view.rotate(step, 0),
      ArrowRight: () => view.rotate(-step, 0),
      ArrowUp: () => view.rotate(0, step),
      ArrowDown: () => view.rotate(0, -step),
      '+': () => view.zoom(1 / 1.15),
      '=': () => view.zoom(1 / 1.15),
      '-': () => view.zoom(1.15),
      '0': () => view.fit(),
      Home: () => view.fit(),
    };
    const action = keys[e.key];
    if (action) {
      e.preventDefault();
      action();
    }
  });

  const resize = () => view.resize(viewport.clientWidth, viewport.clientHeight, window.devicePixelRatio || 1);
  const observer = new ResizeObserver(resize);
  observer.observe(viewport);
  resize();
  syncFrames();
  setStatus('No path yet');

  const panel: SweepPanel = {
    element: root,
    update(next) {
      if (disposed) return;
      input = next;
      try {
        path3d = liftPath(next.path2d, next.heights);
      } catch (e) {
        path3d = undefined;
        root.dataset.error = e instanceof Error ? e.message : String(e);
        setStatus(`Cannot build the 3D path: ${root.dataset.error}`, true);
        return;
      }
      const extent = pathExtent(path3d);
      if (next.radius !== undefined && Number.isFinite(next.radius) && next.radius > 0) radius = next.radius;
      else if (radius === undefined)
        radius = next.profile ? profileExtent(next.profile) || 0.035 * extent : 0.035 * extent;
      slider.min = String(0.004 * extent);
      slider.max = String(Math.max(0.1 * extent, 1.25 * radius));
      showRadius();
      rebuild();
    },
    setFrames(kind) {
      if (kind !== 'rmf' && kind !== 'frenet') throw new RangeError(`frames must be 'rmf' or 'frenet', got ${kind}`);
      if (kind === frames) return;
      frames = kind;
      syncFrames();
      rebuild();
    },
    exportOBJ() {
      if (!mesh) throw new Error('no mesh yet: call update() first');
      return toOBJ(mesh);
    },
    exportGLB() {
      if (!mesh) throw new Error('no mesh yet: call update() first');
      return toGLB(mesh);
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      cancelAnimationFrame(queued);
      observer.disconnect();
      view.dispose();
      root.remove();
    },
  };
  return panel;
}
