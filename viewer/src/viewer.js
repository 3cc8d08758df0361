// The asset viewer: model.glb lit by the learned light (environment.hdr) or any lat-long HDR the user picks,
// orbit and zoom, the light turned about the up axis, and an unlit base-colour view. `npm run build` bundles this
// file with three.js into dist/viewer.js, which the factored-neus binary includes and serves (`view`) or inlines
// (`viewer.html`).
//
// The page sets `window.FACTORED_NEUS_VIEWER = { model, environment, userEnvironment }` (URLs, data: URLs too)
// before this script runs. Colour handling matches the tool's PNGs: linear radiance, no tone mapping, the sRGB
// curve with clipping at 1 (three.js's NoToneMapping + SRGBColorSpace output), so a lit view compares with
// `render`'s `_rerender.png` and the unlit view with `_base_color.png` / `_albedo.png`.
//
// `window.viewer` is the page's programmatic side (bench/browser_check.mjs drives it): `ready` (a promise),
// `setView({ cameraToWorld, projection, width, height })` (column-major 4 × 4 arrays, three.js's camera axes),
// `setMode('lit' | 'base' | 'normal' | 'coverage')`, `setLightRotation(degrees)` and `render()`.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { HDRLoader } from 'three/examples/jsm/loaders/HDRLoader.js';
import { EXRLoader } from 'three/examples/jsm/loaders/EXRLoader.js';
import { RoomEnvironment } from 'three/examples/jsm/environments/RoomEnvironment.js';

const config = window.FACTORED_NEUS_VIEWER || {};
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.outputColorSpace = THREE.SRGBColorSpace;
renderer.toneMapping = THREE.NoToneMapping;
renderer.setClearColor(0x000000, 1);
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.01, 100);
camera.position.set(0, 0.8, 3);
const controls = new OrbitControls(camera, renderer.domElement);
controls.addEventListener('change', () => render());

const state = { mode: 'lit', rotation: 0, background: false, light: null, fixedView: false };
const lights = {};
// 'coverage' (white on black) is not in the panel: checks use it to find the pixels the model covers.
const materials = { lit: new Map(), base: new Map(), normal: new Map(), coverage: new Map() };
const white = new THREE.MeshBasicMaterial({ color: 0xffffff });
let model = null;

function render() {
  renderer.render(scene, camera);
}

function applyLight() {
  const texture = lights[state.light] || null;
  scene.environment = texture;
  scene.background = state.background && texture && state.mode === 'lit' ? texture : null;
  const turn = new THREE.Euler(0, THREE.MathUtils.degToRad(state.rotation), 0);
  scene.environmentRotation.copy(turn);
  scene.backgroundRotation.copy(turn);
  render();
}

function applyMode() {
  if (!model) return;
  model.traverse((object) => {
    if (object.isMesh) object.material = materials[state.mode].get(object);
  });
  applyLight();
}

function loadEnvironment(url, name) {
  const loader = /\.exr$/i.test(name) ? new EXRLoader() : new HDRLoader();
  return loader.loadAsync(url).then((texture) => {
    texture.mapping = THREE.EquirectangularReflectionMapping;
    lights[name] = texture;
    addLightOption(name);
    return name;
  });
}

function frame(object) {
  const box = new THREE.Box3().setFromObject(object);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  controls.target.copy(sphere.center);
  const distance = sphere.radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
  camera.position.copy(sphere.center).add(new THREE.Vector3(0, 0.4, 1).normalize().multiplyScalar(distance));
  camera.near = distance / 100;
  camera.far = distance * 10;
  camera.updateProjectionMatrix();
  controls.update();
}

function loadModel(url) {
  return new GLTFLoader().loadAsync(url).then((gltf) => {
    model = gltf.scene;
    model.traverse((object) => {
      if (!object.isMesh) return;
      const lit = object.material;
      materials.lit.set(object, lit);
      materials.base.set(object, new THREE.MeshBasicMaterial({ map: lit.map }));
      materials.normal.set(object, new THREE.MeshNormalMaterial({ normalMap: lit.normalMap }));
      materials.coverage.set(object, white);
    });
    scene.add(model);
    frame(model);
  });
}

// The panel.
const panel = document.createElement('div');
panel.id = 'panel';
panel.innerHTML = `
  <label>view <select id="mode">
    <option value="lit">lit</option><option value="base">base colour (unlit)</option>
    <option value="normal">normals</option></select></label>
  <label>light <select id="light"></select></label>
  <label>light file <input id="file" type="file" accept=".hdr,.exr"></label>
  <label>turn light <input id="rotation" type="range" min="-180" max="180" value="0" step="1">
    <span id="degrees">0°</span></label>
  <label><input id="background" type="checkbox"> show the light</label>
  <div class="hint">drag: orbit · wheel: zoom · right-drag: pan</div>`;
document.body.appendChild(panel);
const $ = (id) => panel.querySelector('#' + id);

function addLightOption(name) {
  const option = document.createElement('option');
  option.value = name;
  option.textContent = name;
  $('light').appendChild(option);
}

$('mode').addEventListener('change', (e) => {
  state.mode = e.target.value;
  applyMode();
});
$('light').addEventListener('change', (e) => {
  state.light = e.target.value;
  applyLight();
});
$('rotation').addEventListener('input', (e) => setLightRotation(Number(e.target.value)));
$('background').addEventListener('change', (e) => {
  state.background = e.target.checked;
  applyLight();
});
$('file').addEventListener('change', (e) => {
  const file = e.target.files[0];
  if (!file) return;
  const url = URL.createObjectURL(file);
  loadEnvironment(url, file.name)
    .then((name) => {
      state.light = name;
      $('light').value = name;
      applyLight();
    })
    .catch((error) => status(`cannot read ${file.name}: ${error.message || error}`));
});

function setLightRotation(degrees) {
  state.rotation = degrees;
  $('rotation').value = degrees;
  $('degrees').textContent = `${degrees}°`;
  applyLight();
}

function status(text) {
  let line = document.getElementById('status');
  if (!line) {
    line = document.createElement('div');
    line.id = 'status';
    document.body.appendChild(line);
  }
  line.textContent = text;
}

window.addEventListener('resize', () => {
  if (state.fixedView) return;
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  render();
});

const neutral = 'neutral room';
addLightOption(neutral);
const pending = [loadModel(config.model)];
for (const [url, name] of [
  [config.environment, 'learned light (environment.hdr)'],
  [config.userEnvironment, config.userEnvironmentName || 'your light'],
]) {
  if (url) pending.push(loadEnvironment(url, /\.exr$/i.test(url) ? name + '.exr' : name));
}

const ready = Promise.all(pending).then((names) => {
  const loaded = names.filter((n) => typeof n === 'string');
  state.light = loaded.length ? loaded[loaded.length - 1] : neutral;
  // three.js's neutral room stands in when the asset has no light (a run without stage 3).
  lights[neutral] = new THREE.PMREMGenerator(renderer).fromScene(new RoomEnvironment(), 0.04).texture;
  $('light').value = state.light;
  applyMode();
  status('');
});
ready.catch((error) => status(`cannot load the asset: ${error.message || error}`));
status('loading…');

window.viewer = {
  ready,
  setView({ cameraToWorld, projection, width, height }) {
    state.fixedView = true;
    controls.enabled = false;
    renderer.setPixelRatio(1);
    renderer.setSize(width, height);
    camera.matrixAutoUpdate = false;
    camera.matrixWorld.fromArray(cameraToWorld);
    camera.matrix.copy(camera.matrixWorld);
    camera.matrixWorldInverse.copy(camera.matrixWorld).invert();
    camera.projectionMatrix.fromArray(projection);
    camera.projectionMatrixInverse.copy(camera.projectionMatrix).invert();
    render();
  },
  setMode(mode) {
    state.mode = mode;
    if (mode !== 'coverage') $('mode').value = mode;
    applyMode();
  },
  setLightRotation,
  render,
};
