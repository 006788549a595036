// A first page with the scene builders: a box barge heaving, rolling and pitching in a regular wave.
// Motions come from the closed-form expressions of Jensen et al. (2004); the scene from vessel-hydro/three.
import { AmbientLight, Color, DirectionalLight, PerspectiveCamera, Scene, WebGLRenderer } from 'three';
import { RegularWave, jensenMotions } from 'vessel-hydro';
import { OceanSurface, SceneSync, BoxObject } from 'vessel-hydro/three';

const period = 7; // s
const wave = new RegularWave({ amplitude: 0.5, period, heading: (150 * Math.PI) / 180 });
// Complex heave, roll and pitch per metre of wave amplitude at the body origin (e^{+iωt}).
const rao = jensenMotions(
  { length: 42, beam: 8, draft: 2.5, blockCoefficient: 0.95, waterplaneCoefficient: 0.97, gmt: 1.4 },
  { omega: wave.omega, heading: wave.heading },
);

// three.js: renderer, camera, lights. SceneSync.root holds everything in physics coordinates (z up).
const container = document.getElementById('viewport')!;
const renderer = new WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
container.appendChild(renderer.domElement);
const scene = new Scene();
scene.background = new Color('#dfe9f2');
const camera = new PerspectiveCamera(40, 1, 0.5, 2000);
camera.position.set(55, 30, 60); // three.js is y up
camera.lookAt(0, 0, 0);
scene.add(new AmbientLight('#ffffff', 0.6));
const sun = new DirectionalLight('#ffffff', 1.6);
sun.position.set(50, 100, 30);
scene.add(sun);

const sync = new SceneSync();
scene.add(sync.root);
sync.addBody(new BoxObject({ length: 42, breadth: 8, height: 4, draft: 2.5 }));
// The ocean is drawn from the same elevation function as the physics.
sync.setOcean(new OceanSurface((x, y, t) => wave.elevation(x, y, t), { size: 240, segments: 96 }));

function resize(): void {
  const { clientWidth: w, clientHeight: h } = container;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

// One clock: simulation time is wall time since start, never a frame count.
const pose = new Float64Array(6); // x, y, z [m], roll, pitch, yaw [rad]
const start = performance.now();
const status = document.getElementById('status')!;
let frames = 0;
renderer.setAnimationLoop(() => {
  const t = (performance.now() - start) / 1000;
  const c = Math.cos(wave.omega * t);
  const s = Math.sin(wave.omega * t);
  // x(t) = Re{A ξ e^{iωt}} = A (Re ξ cos ωt − Im ξ sin ωt)
  pose[2] = wave.amplitude * (rao.heave.re * c - rao.heave.im * s);
  pose[3] = wave.amplitude * (rao.roll.re * c - rao.roll.im * s);
  pose[4] = wave.amplitude * (rao.pitch.re * c - rao.pitch.im * s);
  sync.update({ time: t, poses: pose });
  renderer.render(scene, camera);
  if (++frames % 15 === 1) status.textContent = `t = ${t.toFixed(1)} s, heave ${pose[2].toFixed(2)} m, roll ${((pose[3] * 180) / Math.PI).toFixed(2)}°`;
  if (frames === 3) document.body.dataset.ready = 'true';
});
