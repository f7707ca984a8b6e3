// Entry point: reads the URL, wires the DOM controls to the app, publishes window.torusApp and
// starts the renderer. Only wiring lives here.

import './style.css';
import { loadCompare, loadEmbed, loadInspector, loadStudyControls, loadVideo } from './app/feature-registry';
import { TorusApp } from './app/torus-app';
import { createTorusApi } from './app/torus-api';
import { GpuUnavailableError } from './gpu/gpu-context';
import { paramWarning, parseQuery, type ParamName, type ParamWarning } from './scene/params';
import { DEFAULT_STATE } from './scene/state';
import { bindGlideSwitch, CameraMover } from './ui/camera-mover';
import { bindControls } from './ui/controls';
import { bindExport, fillExportSizes } from './ui/export-controls';
import { showFatalError } from './ui/fatal-error';
import { FocusOrigin } from './ui/focus-origin';
import { FrameStats } from './ui/frame-stats';
import {
  AHEAD_PARAM,
  EMBED_PARAM,
  INSPECT_PARAM,
  fractionParams,
  parsePageSwitch,
  parseFraction,
  type Fraction,
} from './scene/page-params';
import { LazyInspectMode } from './ui/lazy-inspect-mode';
import { bindImageInput } from './ui/image-input';
import { pageShortcuts } from './ui/key-map';
import { Notices } from './ui/notices';
import { bindOrbitControls } from './ui/orbit-controls';
import { bindPanelToggle, bindStageClearance } from './ui/page-layout';
import { Readout } from './ui/readout';
import { buildSettingsPanel } from './ui/settings-panel';
import { bindShortcuts, listShortcuts } from './ui/shortcuts';
import type { StateNotices, WarningSource } from './ui/state-notices';
import { addressWithoutIgnored, bindCopyLink, bindUrlSync, EMBED_EXTRAS } from './ui/url-sync';

function element<T extends Element>(selector: string): T {
  const found = document.querySelector<T>(selector);
  if (!found) throw new Error(`index.html has no ${selector}`);
  return found;
}

const asked = new URLSearchParams(window.location.search);
// embed=1: the picture alone, for an iframe; the style sheet keeps the rest of the page out.
const askedEmbed = asked.get(EMBED_PARAM);
const embed = askedEmbed !== null && parsePageSwitch(askedEmbed);
const embedded = embed === true;
document.documentElement.classList.toggle('embed', embedded);

const canvas = element<HTMLCanvasElement>('#view');
const stage = element<HTMLElement>('#stage');
bindStageClearance(stage, element<HTMLElement>('.viewport'), canvas);
const loading = element<HTMLElement>('#loading');
const fatalPanel = element<HTMLElement>('#fatal');
const notices = new Notices(element<HTMLElement>('#notices'), element<HTMLButtonElement>('#dismiss-notices'));
const report = (error: unknown): void => void notices.show(error instanceof Error ? error.message : String(error));

// Reduced motion starts paused; under automation (tests, benchmarks) the frame-time display
// starts off, so that it costs nothing unless asked for with stats=1.
const prefersStill = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
const defaults = { ...DEFAULT_STATE, animate: !prefersStill, stats: !navigator.webdriver };
const parsed = parseQuery(window.location.search, defaults);
for (const warning of parsed.warnings) console.warn(warning.message);

const app = new TorusApp(canvas, parsed.state);
// The notices about the state load with the first of them: most pages never show one.
let stateNoticesLoad: Promise<StateNotices> | null = null;
const noticeState = (call: (made: StateNotices) => void): void => {
  stateNoticesLoad ??= import('./ui/state-notices').then(
    ({ StateNotices }) => new StateNotices(notices, app, embedded),
  );
  stateNoticesLoad.then(call).catch(report);
};
const stateNotices = {
  warn: (warning: ParamWarning, from: WarningSource) => noticeState((made) => made.warn(warning, from)),
  about: (message: string, about: ParamName) => noticeState((made) => made.about(message, about)),
};
app.on('notice', ({ message, about }) => (about ? stateNotices.about(message, about) : report(message)));
let source: WarningSource = 'link';
for (const warning of parsed.warnings) stateNotices.warn(warning, source);
// The inspector's point (page state, not scene state): opened once the first frame is drawn.
let inspectAt: Fraction | null = null;
const ignored = [...parsed.warnings];
const ignore = (name: string, value: string, reason: string) => {
  const warning = paramWarning(name, value, reason, null);
  console.warn(warning.message);
  stateNotices.warn(warning, 'link');
  ignored.push(warning);
};
if (typeof embed === 'string') ignore(EMBED_PARAM, askedEmbed ?? '', `${embed}; showing the whole page`);
// An embedded picture has no inspector.
const askedPoint = embedded ? null : asked.get(INSPECT_PARAM);
if (askedPoint !== null) {
  const point = parseFraction(askedPoint);
  if (point.ok) inspectAt = point.fraction;
  else ignore(INSPECT_PARAM, askedPoint, `${point.reason}; the inspector stays closed`);
}
// ahead=0: nothing is built ahead in idle time (a slow machine, or a test page timing something
// else); an embedded picture has no controls to build ahead for.
const askedAhead = asked.get(AHEAD_PARAM);
const ahead = askedAhead === null || parsePageSwitch(askedAhead);
if (typeof ahead === 'string') ignore(AHEAD_PARAM, askedAhead ?? '', `${ahead}; building ahead stays on`);
const buildAhead = ahead !== false && !embedded;
// The address shows only what is used, so that a reload is clean.
if (ignored.length > 0) {
  history.replaceState(history.state, '', addressWithoutIgnored(window.location.href, ignored, parsed.state, defaults));
}
app.on('warning', ({ warning }) => stateNotices.warn(warning, source));

const exportSize = element<HTMLSelectElement>('#export-size');
fillExportSizes(exportSize, app.scene.maxImageSize);
const ready = app.start().then(
  () => {
    source = 'change';
    loading.hidden = true;
    if (buildAhead) app.scene.startBuildingAhead();
    fillExportSizes(exportSize, app.scene.maxImageSize);
  },
  (error: unknown) => {
    loading.hidden = true;
    const message = error instanceof Error ? error.message : String(error);
    if (error instanceof GpuUnavailableError) console.warn(message);
    else console.error(error);
    showFatalError(fatalPanel, canvas, message);
    throw error;
  },
);
ready.catch(() => undefined);
window.torusApp = createTorusApi(app, ready);
app.on('fatal', ({ message }) => {
  console.error(message);
  showFatalError(fatalPanel, canvas, message);
});

const frameStats = new FrameStats(
  new Readout(element<HTMLElement>('#frame-readings'), element<HTMLElement>('#frame-stats')),
);
app.on('frame', ({ milliseconds, gpu, scale }) => {
  frameStats.note({ scale: `${Math.round(scale * 100)} %` });
  frameStats.record(milliseconds, gpu);
});
frameStats.show(parsed.state.stats, parsed.state.animate);
app.on('state', ({ state }) => frameStats.show(state.stats, state.animate));

bindControls(
  app,
  {
    pattern: element<HTMLSelectElement>('#pattern'),
    texture: element<HTMLButtonElement>('#texture'),
    pause: element<HTMLButtonElement>('#pause'),
    reset: element<HTMLButtonElement>('#reset-view'),
  },
  report,
);
const showPanel = bindPanelToggle(element<HTMLButtonElement>('#settings-toggle'), element<HTMLElement>('#panel'));
buildSettingsPanel(element<HTMLElement>('#settings-body'), app, report);

// The split picture's divider and count load when compare mode is first on.
let compareView: Promise<void> | null = null;
const showCompare = (on: boolean): void => {
  if (!on || compareView) return;
  const after = element<HTMLElement>('#setting-compare').parentElement ?? canvas;
  const viewport = element<HTMLElement>('.viewport');
  compareView = loadCompare().then((c) => c.createCompareView(app, { canvas, viewport, after }, report));
  compareView.catch((error: unknown) => ((compareView = null), report(error)));
};
void ready.then(
  () => {
    showCompare(app.getState().compare);
    app.on('state', ({ state }) => showCompare(state.compare));
  },
  () => undefined,
);

const inspectButton = element<HTMLButtonElement>('#inspect');
const makeInspectMode = async () =>
  (await loadInspector()).createInspectMode(
    app,
    {
      button: inspectButton,
      canvas,
      section: element<HTMLElement>('#inspector'),
      marker: element<HTMLElement>('#inspect-marker'),
      crosshair: element<HTMLElement>('#inspect-crosshair'),
      showPanel,
      settingsPanel: element<HTMLElement>('#panel'),
    },
    {
      section: element<HTMLElement>('#inspector'),
      summary: element<HTMLElement>('#inspect-summary'),
      plot: element<SVGSVGElement>('#inspect-plot'),
      roots: element<HTMLElement>('#inspect-roots'),
      details: element<HTMLElement>('#inspect-details'),
      copy: element<HTMLButtonElement>('#copy-inspection'),
      json: element<HTMLTextAreaElement>('#inspection-json'),
    },
    notices,
    report,
  );
const inspector = new LazyInspectMode(makeInspectMode, inspectButton, report);
element<HTMLButtonElement>('#close-inspector').addEventListener('click', () => void inspector.leave().catch(report));
void ready
  .then(() => (inspectAt ? inspector.enter(inspectAt) : undefined))
  .finally(() => (inspectAt = null))
  .catch(() => undefined);

const mover = new CameraMover(canvas, app, report);
bindGlideSwitch(element<HTMLInputElement>('#camera-glide'), element<HTMLElement>('#camera-glide-note'), mover);
bindOrbitControls(canvas, mover, app, report, {
  active: () => inspector.active,
  tap: (x, y) => inspector.tapAt(x, y),
});
const shortcuts = pageShortcuts(app, mover, inspector, notices).filter((s) => !embedded || s.keys[0] !== 'i');
bindShortcuts(shortcuts, canvas, new FocusOrigin(document), report);
listShortcuts(element<HTMLElement>('#keys'), shortcuts);

const imageFile = element<HTMLInputElement>('#image-file');
element<HTMLButtonElement>('#add-image').addEventListener('click', () => imageFile.click());
bindImageInput(imageFile, document.body, app, notices);

// Links carry the scene and, while the inspector shows a point (or until it opens the one the
// link asked for), that point.
const inspectorLink = {
  params: () => fractionParams(inspector.fraction ?? inspectAt),
  onChange: (listener: () => void) => inspector.subscribe(listener),
};
bindUrlSync(app, embedded ? EMBED_EXTRAS : inspectorLink);
if (embedded)
  void loadEmbed()
    .then((embedding) => embedding.showEmbedOverlay(app, stage, canvas, report))
    .catch(report);
element<HTMLButtonElement>('#copy-embed').addEventListener('click', () => {
  const field = element<HTMLInputElement>('#embed-field');
  void loadEmbed()
    .then((embedding) => embedding.copyEmbedCode(app, field, notices))
    .catch(report);
});
bindCopyLink(
  element<HTMLButtonElement>('#copy-link'),
  element<HTMLInputElement>('#link-field'),
  notices,
  app,
  inspectorLink,
);
bindExport(
  {
    size: exportSize,
    save: element<HTMLButtonElement>('#save-png'),
    progress: element<HTMLProgressElement>('#export-progress'),
  },
  app.scene,
  notices,
);
// The video's controls are bound once the first frame is drawn; its recorder loads on the first save.
// Its progress and outcome show in the notice area, as one notice.
const bindVideo = async (): Promise<void> => {
  const { bindVideoControls, VIDEO_NOTICE_KINDS } = await loadVideo();
  bindVideoControls(
    {
      size: element<HTMLInputElement>('#video-size'),
      sizeProblem: element<HTMLElement>('#video-size-problem'),
      fps: element<HTMLSelectElement>('#video-fps'),
      quality: element<HTMLSelectElement>('#video-quality'),
      format: element<HTMLSelectElement>('#video-format'),
      save: element<HTMLButtonElement>('#save-video'),
      progress: element<HTMLProgressElement>('#video-progress'),
      cancel: element<HTMLButtonElement>('#cancel-video'),
      note: element<HTMLElement>('#video-note'),
      status: element<HTMLElement>('#video-status'),
    },
    app,
    (event) => notices.follow('video', event.message, VIDEO_NOTICE_KINDS[event.kind]),
  );
};
void ready.then(bindVideo, () => undefined).catch(report);
// The study controls (typed values, field of view, presets, time, fullscreen) too.
const bindStudy = async (): Promise<void> =>
  (await loadStudyControls()).bindStudyControls(
    app,
    {
      fullscreen: element<HTMLButtonElement>('#fullscreen'),
      fullscreenRoot: document.documentElement,
      presets: element<HTMLElement>('#camera-presets'),
      motion: element<HTMLElement>('#group-motion'),
    },
    report,
  );
void ready.then(bindStudy, () => undefined).catch(report);
