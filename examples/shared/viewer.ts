/**
 * Page bootstrap: renderer, scene with lights, camera, orbit controls, resize handling and the frame loop.
 * The scene's case content lives under `viewer.sync.root` (physics frame, z up); camera positions are given in
 * physics coordinates and converted by `SceneSync.toView`, the project's one z-up → y-up transform.
 */
import { AmbientLight, Color, DirectionalLight, HemisphereLight, PerspectiveCamera, Scene, Vector3, WebGLRenderer } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { SceneSync } from 'vessel-hydro/three';

/** Options of {@link createViewer}. */
export interface ViewerOptions {
  /** Camera position in the physics earth frame (x, y, z up) [m]. */
  cameraPosition: readonly [number, number, number];
  /** Point looked at, physics earth frame [m]; default the origin. */
  target?: readonly [number, number, number];
  /** Background colour; default a pale sky. */
  background?: string;
  /** Far clipping distance [m]; default 5000. */
  far?: number;
  /**
   * Render only when the view changes (camera moved by the controls or `setView`, canvas resized,
   * `requestRender()`) instead of every frame; the frame loop and its callbacks still run every frame. For pages
   * whose scene does not move by itself: a software-rendered page (headless Chromium) otherwise spends a whole
   * core redrawing the same picture. Default false.
   */
  onDemand?: boolean;
}

/** What {@link createViewer} returns. */
export interface Viewer {
  readonly renderer: WebGLRenderer;
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
  readonly controls: OrbitControls;
  /** Holds the case's objects and moves them from the simulation state. */
  readonly sync: SceneSync;
  /** The canvas drawn into. */
  readonly canvas: HTMLCanvasElement;
  /** Registers a per-frame callback receiving the wall-clock seconds since the previous frame. */
  onFrame(callback: (wallSeconds: number) => void): void;
  /** Moves the camera: position and target in physics coordinates [m]. */
  setView(position: readonly [number, number, number], target?: readonly [number, number, number]): void;
  /** Starts the animation loop (requestAnimationFrame). */
  start(): void;
  /** Draws the scene at the next frame (with `onDemand`, after changing the scene; otherwise every frame draws). */
  requestRender(): void;
  /** Scenes drawn since the start. */
  readonly renderCount: number;
}

/** Creates a full-size WebGL view inside `container` and returns its parts. */
export function createViewer(container: HTMLElement, options: ViewerOptions): Viewer {
  const renderer = new WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
  const canvas = renderer.domElement;
  canvas.classList.add('vh-canvas');
  container.appendChild(canvas);
  const scene = new Scene();
  scene.background = new Color(options.background ?? '#cfe3f2');
  scene.add(new HemisphereLight('#ffffff', '#335577', 1.2));
  scene.add(new AmbientLight('#ffffff', 0.35));
  const sun = new DirectionalLight('#ffffff', 1.8);
  sun.position.set(200, 400, 150);
  scene.add(sun);
  const camera = new PerspectiveCamera(50, 1, 0.5, options.far ?? 5000);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = true;
  const sync = new SceneSync();
  scene.add(sync.root);
  const scratch = new Vector3();
  const onDemand = options.onDemand === true;
  let dirty = true;
  let renders = 0;
  controls.addEventListener('change', () => {
    dirty = true;
  });

  const setView = (position: readonly [number, number, number], target: readonly [number, number, number] = [0, 0, 0]): void => {
    sync.toView(position[0], position[1], position[2], camera.position);
    sync.toView(target[0], target[1], target[2], scratch);
    controls.target.copy(scratch);
    controls.update();
    dirty = true;
  };
  setView(options.cameraPosition, options.target);

  const resize = (): void => {
    const w = Math.max(1, container.clientWidth);
    const h = Math.max(1, container.clientHeight);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    dirty = true;
  };
  resize();
  new ResizeObserver(resize).observe(container);

  const callbacks: ((wallSeconds: number) => void)[] = [];
  let last = -1;
  let running = false;
  const frame = (now: number): void => {
    const dt = last < 0 ? 0 : (now - last) / 1000;
    last = now;
    try {
      for (const cb of callbacks) cb(dt);
      controls.update();
      if (dirty || !onDemand) {
        dirty = false;
        renders++;
        renderer.render(scene, camera);
      }
    } catch (e) {
      // Stop rather than repeat the failure every frame; the page's error panel shows it.
      running = false;
      reportError(e);
      return;
    }
    requestAnimationFrame(frame);
  };
  return {
    renderer, scene, camera, controls, sync, canvas,
    onFrame: (cb) => callbacks.push(cb),
    setView,
    start: () => {
      if (running) return;
      running = true;
      requestAnimationFrame(frame);
    },
    requestRender: () => {
      dirty = true;
    },
    get renderCount() {
      return renders;
    },
  };
}
