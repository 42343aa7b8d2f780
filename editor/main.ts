/**
 * The Hermite editor: wires the model (document, commands, history, autosave), the view (HiDPI layers), the
 * interaction (pointer, keyboard) and the panels. Built only on the library's public API (`'hermite'`).
 * @module
 */
import type { HermiteHook } from './hook.ts';
import { Actions } from './interact/actions.ts';
import type { EditorContext } from './interact/context.ts';
import { installKeyboard } from './interact/keyboard.ts';
import { PointerController } from './interact/pointer.ts';
import { built } from './model/build.ts';
import { selectionToString, toJSONDocument } from './model/document.ts';
import { exampleSession } from './model/example.ts';
import { currentCurve } from './model/io.ts';
import { restoreSession } from './model/restore.ts';
import { type Change, Store } from './model/store.ts';
import type { Session, Tool } from './model/types.ts';
import { ApproxPanel } from './panels/approx-dialog.ts';
import { Autosave } from './panels/autosave.ts';
import { SweepDock } from './panels/dock3d.ts';
import { $, setText } from './panels/dom.ts';
import { EditMenu } from './panels/edit-menu.ts';
import { GraphView } from './panels/graph.ts';
import { mirrorIntersections } from './panels/intersections-legend.ts';
import { ImportExport } from './panels/io.ts';
import { mirrorPaths, PathsPanel, pathsOf } from './panels/paths-panel.ts';
import { SegmentPanel } from './panels/segment-panel.ts';
import { SplinePanel } from './panels/spline-panel.ts';
import { Toolbar } from './panels/toolbar.ts';
import { Renderer } from './view/renderer.ts';
import { emptyTransient } from './view/targets.ts';
import { screenPoint, screenToWorld, worldXYToScreen } from './view/viewport.ts';

/** Status announcements of slider and drag steps wait this long for the gesture to settle. */
const ANNOUNCE_DELAY = 250;

async function start(): Promise<void> {
  const root = $('#editor', HTMLElement);
  const canvas = $('#view', HTMLCanvasElement);
  const status = $('#status', HTMLOutputElement);
  const savedBadge = $('#saved', HTMLElement);

  const restored = await restoreSession(exampleSession);
  const initial: Session = restored.session;
  const restoreNote = restored.record ? 'Restored your last session.' : '';
  const store = new Store(initial);
  const transient = emptyTransient();
  let lastAnnounce = 0;
  const announce = (msg: string) => {
    lastAnnounce = performance.now();
    if (status.value !== msg) status.value = msg;
  };
  let tool: Tool = 'select';
  const renderer = new Renderer($('#scene', HTMLCanvasElement), canvas, store, () => transient);
  const ctx: EditorContext = {
    store,
    renderer,
    canvas,
    transient,
    get tool() {
      return tool;
    },
    penDrawing: false,
    spaceHeld: false,
    get dragging() {
      return pointer.dragging;
    },
    setTool(next: Tool) {
      if (tool === 'pen' && next !== 'pen') {
        // The pen's last pull selected the end knot's out handle, which an open end does not draw: select the knot.
        const sel = store.content.selection;
        const { knots, closed } = store.content.doc.spline;
        if (sel?.kind === 'out' && sel.index === knots.length - 1 && !closed)
          store.select({ kind: 'knot', index: sel.index });
      }
      tool = next;
      ctx.penDrawing = false;
      transient.pen = null;
      transient.pull = null;
      canvas.style.cursor = next !== 'select' ? 'crosshair' : '';
      update('mode');
    },
    announce,
  };
  const pointer = new PointerController(ctx);
  const actions = new Actions(ctx);
  const io = new ImportExport(ctx);
  const dock = new SweepDock(ctx);
  const toolbar = new Toolbar(ctx, actions, io, dock);
  const splinePanel = new SplinePanel(ctx, actions);
  const segmentPanel = new SegmentPanel(ctx);
  const graph = new GraphView(store, announce, canvas);
  io.onOpened = () => renderer.refit();
  io.onPastePath = (text) => {
    if (!actions.pasteText(text)) throw new RangeError('the path data draws nothing');
  };
  const pathsPanel = new PathsPanel(ctx);
  new EditMenu(actions);
  const approx = new ApproxPanel(ctx);
  dock.onToggle = () => store.setDock3d(dock.isOpen);

  // ---- Autosave.
  const autosave = new Autosave(
    { store, root, badge: savedBadge, busy: () => pointer.dragging || graph.dragging, announce },
    restored,
  );

  // ---- Mirrors: panels, data-* attributes.
  const mirror = () => {
    const session = store.session;
    const model = session.content.doc.spline;
    const d = root.dataset;
    d.mode = session.mode;
    d.tool = tool;
    d.knots = String(model.knots.length);
    d.segments = String(built(model).spline?.segmentCount ?? 0);
    d.selection = selectionToString(session.content.selection);
    mirrorPaths(d, session.content);
    d.revision = String(store.revision);
    d.undoDepth = String(store.history.depth);
    d.canUndo = String(store.history.canUndo);
    d.canRedo = String(store.history.canRedo);
    d.overlays = Object.entries(session.overlays)
      .filter(([, on]) => on)
      .map(([k]) => k)
      .join(',');
    setText(
      $('#hud-mode', HTMLElement),
      session.mode === 'segment'
        ? 'Segment'
        : session.mode === 'graph'
          ? 'Graph'
          : tool === 'pen'
            ? 'Spline · Pen'
            : 'Spline',
    );
    setText($('#hud-zoom', HTMLElement), `${Math.round(renderer.view.scale * 100)}%`);
  };
  let pendingLabel: { text: string; at: number } | null = null;
  const update = (change: Change | 'frame', label: string | null = null) => {
    if (change !== 'frame') {
      renderer.invalidate(true, true);
      if (change === 'load') renderer.refit();
      if (store.mode !== 'spline' && dock.isOpen) void dock.setOpen(false); // the sweep is of the spline
      toolbar.update();
      approx.update();
      if (store.mode === 'spline') splinePanel.update();
      pathsPanel.update();
      dock.update();
      graph.update();
      mirror();
      if (label && change === 'content') {
        const at = performance.now();
        pendingLabel = { text: label, at };
        setTimeout(() => {
          if (pendingLabel?.at === at && lastAnnounce < at && !pointer.dragging) announce(label);
        }, ANNOUNCE_DELAY);
      }
    }
    if (store.mode === 'segment') segmentPanel.update();
  };
  store.subscribe((change, label) => update(change, label));
  renderer.onFrame = () => {
    // A mode without a stored view gets the fitted one, so every saved document carries its view.
    if (!store.view && renderer.top.width > 0) autosave.quietly(() => store.setView(renderer.view));
    update('frame');
    mirrorIntersections(root, store, renderer);
  };

  installKeyboard(ctx, actions, {
    openFile: () => io.pickFile(),
    saveNow: () => {
      void autosave
        .flush()
        .then(() =>
          announce(
            autosave.failed
              ? 'Could not save in this browser'
              : autosave.target === 'none'
                ? 'Saved'
                : `Saved (${autosave.target})`,
          ),
        );
    },
    showHelp: () => toolbar.showHelp(),
  });

  const hook: HermiteHook = Object.freeze({
    snapshot: () => toJSONDocument(store.session),
    path: () => currentCurve(store.session)?.toSVGPath() ?? '',
    paths: () => pathsOf(store.content.doc),
    worldToClient(x: number, y: number) {
      const r = canvas.getBoundingClientRect();
      const s = worldXYToScreen(renderer.viewport, x, y);
      return { x: r.left + canvas.clientLeft + s.x, y: r.top + canvas.clientTop + s.y };
    },
    clientToWorld(x: number, y: number) {
      const r = canvas.getBoundingClientRect();
      const w = screenToWorld(
        renderer.viewport,
        screenPoint(x - r.left - canvas.clientLeft, y - r.top - canvas.clientTop),
      );
      return { x: w.x, y: w.y };
    },
    stats: () => ({
      sceneTimes: renderer.sceneTimes.slice(),
      undoDepth: store.history.depth,
      revision: store.revision,
      savedRevision: autosave.savedRevision,
      cachedFrames: renderer.cachedFrames,
    }),
  });
  Object.defineProperty(window, '__hermite', { value: hook, enumerable: false, writable: false, configurable: false });

  toolbar.update();
  splinePanel.update();
  pathsPanel.update();
  segmentPanel.update();
  graph.update();
  mirror();
  if (store.dock3d && store.mode === 'spline') void dock.setOpen(true).then(() => toolbar.update());
  announce(restoreNote || 'Drag knots and handles; double-click the curve to add a knot. Press ? for shortcuts.');
  root.dataset.ready = 'true';
}

void start();
