// The MIMesh morph viewer (index.html): loads a glTF file of `mimesh export` (the mesh is the
// base target, its morph targets the others), shows one slider per target (the base's too) and,
// for K = 3, a triangle picker whose point's barycentric coordinates are the weights. The
// weights t_0..t_{K-1} stay convex (>= 0, sum 1): moving one rescales the others. The glTF
// weights are t_1..t_{K-1}, so that the viewer shows eq. (6). The first view is that of
// `mimesh render` (vtkMIMeshRenderImage: VTK's camera reset, azimuth 30, elevation 15, zoom
// 1.3, a headlight, the same colour), so that its pictures compare with the OSMesa ones.
//
// URL parameters: model=FILE (default model.glb), bare (no panel: the test's screenshots),
// weights=t0,t1,... For scripts: window.mimesh (see the end of this file).
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

const params = new URLSearchParams(location.search);
if (params.has("bare")) {
  document.body.classList.add("bare");
}
const canvas = document.getElementById("view");
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
// Colours as VTK computes them (no sRGB encoding on output), so that the pictures compare.
renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
const scene = new THREE.Scene();
scene.background = new THREE.Color().setRGB(1, 1, 1, THREE.LinearSRGBColorSpace);
const camera = new THREE.PerspectiveCamera(30, 1, 0.01, 100);
const headlight = new THREE.DirectionalLight(0xffffff, Math.PI); // VTK's intensity 1, Lambert
headlight.position.set(0, 0, 0);
headlight.target.position.set(0, 0, -1);
camera.add(headlight, headlight.target);
scene.add(camera);
const controls = new OrbitControls(camera, canvas);
controls.addEventListener("change", () => render());

const state = { mesh: null, names: [], weights: [], faces: 0, vertices: 0 };

// Convex weights: `i` set to `value` (clamped to [0, 1]), the others scaled to share the rest in
// their proportions (evenly when they were all 0).
export function convexUpdate(weights, i, value) {
  const v = Math.min(1, Math.max(0, value));
  const others = weights.reduce((s, w, j) => (j === i ? s : s + w), 0);
  return weights.map((w, j) => {
    if (j === i) {
      return v;
    }
    return others > 0 ? (w * (1 - v)) / others : (1 - v) / (weights.length - 1);
  });
}

// Any non-negative weights made convex (all 0: the base).
function normalized(weights) {
  const w = weights.map((x) => Math.max(0, Number(x) || 0));
  const sum = w.reduce((s, x) => s + x, 0);
  return sum > 0 ? w.map((x) => x / sum) : w.map((_, j) => (j === 0 ? 1 : 0));
}

// VTK's vtkRenderer::ResetCamera: the camera on its view plane normal, at the distance where
// the bounding sphere of `box` fills the view angle, looking at the box's centre.
function resetCamera(box) {
  const center = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3());
  const radius = size.length() > 0 ? 0.5 * size.length() : 0.5;
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov) * 0.5);
  const normal = camera.position.clone().sub(controls.target).normalize();
  controls.target.copy(center);
  camera.position.copy(center).addScaledVector(normal, distance);
  // Wide clipping planes: the blends' boxes differ, and the controls move the camera.
  camera.near = distance * 0.01;
  camera.far = distance * 100;
  camera.lookAt(center);
}

// vtkMIMeshRenderImage's view: from +z with +y up, reset, azimuth 30, elevation 15, reset, zoom
// 1.3 (VTK's Zoom divides the view angle).
function vtkView() {
  const box = new THREE.Box3().setFromObject(state.mesh, true);
  camera.fov = 30;
  camera.up.set(0, 1, 0);
  controls.target.set(0, 0, 0);
  camera.position.set(0, 0, 1);
  resetCamera(box);
  const focal = controls.target.clone();
  const turn = (axis, degrees) => {
    const offset = camera.position.clone().sub(focal);
    offset.applyAxisAngle(axis.normalize(), THREE.MathUtils.degToRad(degrees));
    camera.position.copy(focal).add(offset);
    camera.lookAt(focal);
    camera.updateMatrixWorld();
  };
  turn(camera.up.clone(), 30); // Azimuth: about the view up
  const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
  turn(right.negate(), 15); // Elevation: about minus the camera's x axis
  camera.up.setFromMatrixColumn(camera.matrixWorld, 1); // OrthogonalizeViewUp
  camera.lookAt(focal);
  resetCamera(box);
  camera.fov = 30 / 1.3;
  camera.updateProjectionMatrix();
  controls.update();
}

function resize() {
  const width = canvas.clientWidth || window.innerWidth;
  const height = canvas.clientHeight || window.innerHeight;
  renderer.setSize(width, height, false);
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
}

function render() {
  renderer.render(scene, camera);
}

function showWeights() {
  const text = state.weights.map((w, j) => `${state.names[j]} ${w.toFixed(3)}`).join(", ");
  document.getElementById("weights").textContent = "weights: " + text;
  state.weights.forEach((w, j) => {
    const slider = document.getElementById("slider" + j);
    if (slider) {
      slider.value = String(w);
    }
  });
  drawPicker();
}

function setWeights(weights) {
  if (weights.length !== state.weights.length) {
    throw new Error(`${weights.length} weights for ${state.weights.length} targets`);
  }
  state.weights = normalized(weights);
  state.mesh.morphTargetInfluences.forEach((_, j) => {
    state.mesh.morphTargetInfluences[j] = state.weights[j + 1];
  });
  showWeights();
  render();
}

function makeSliders() {
  const box = document.getElementById("sliders");
  state.names.forEach((name, j) => {
    const label = document.createElement("label");
    label.textContent = name;
    const slider = document.createElement("input");
    Object.assign(slider, { type: "range", min: "0", max: "1", step: "0.001", id: "slider" + j });
    slider.addEventListener("input", () => setWeights(convexUpdate(state.weights, j, Number(slider.value))));
    label.appendChild(slider);
    box.appendChild(label);
  });
}

// The picker: a triangle with the three targets at its corners; a point's barycentric
// coordinates (clamped to the triangle) are the weights.
const picker = document.getElementById("picker");
const corners = [[110, 14], [14, 182], [206, 182]];

function barycentric(x, y) {
  const [[ax, ay], [bx, by], [cx, cy]] = corners;
  const d = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy);
  const l0 = ((by - cy) * (x - cx) + (cx - bx) * (y - cy)) / d;
  const l1 = ((cy - ay) * (x - cx) + (ax - cx) * (y - cy)) / d;
  return normalized([l0, l1, 1 - l0 - l1]);
}

function drawPicker() {
  if (picker.hidden) {
    return;
  }
  const g = picker.getContext("2d");
  g.clearRect(0, 0, picker.width, picker.height);
  g.beginPath();
  corners.forEach(([x, y], j) => (j === 0 ? g.moveTo(x, y) : g.lineTo(x, y)));
  g.closePath();
  g.fillStyle = "#eee";
  g.fill();
  g.stroke();
  g.fillStyle = "#000";
  g.font = "12px sans-serif";
  corners.forEach(([x, y], j) => {
    g.textAlign = ["center", "left", "right"][j];
    g.fillText(state.names[j], x, j === 0 ? y - 2 : y + 12);
  });
  const [px, py] = corners.reduce(([sx, sy], [x, y], j) => [sx + state.weights[j] * x, sy + state.weights[j] * y], [0, 0]);
  g.beginPath();
  g.arc(px, py, 4, 0, 2 * Math.PI);
  g.fillStyle = "#c00";
  g.fill();
}

function makePicker() {
  if (state.names.length !== 3) {
    return;
  }
  picker.hidden = false;
  const pick = (event) => {
    if (event.buttons & 1) {
      const r = picker.getBoundingClientRect();
      setWeights(barycentric(event.clientX - r.left, event.clientY - r.top));
    }
  };
  picker.addEventListener("pointerdown", pick);
  picker.addEventListener("pointermove", pick);
}

// The median time (ms) of `n` weight changes, each rendered and finished (a pixel read back),
// weights stepping along the sequence of the targets.
function timeWeightChanges(n) {
  const gl = renderer.getContext();
  const pixel = new Uint8Array(4);
  const times = [];
  for (let i = 0; i < n; ++i) {
    const s = (i + 0.5) / n;
    const w = state.weights.map((_, j) => Math.max(0, 1 - Math.abs(s * (state.weights.length - 1) - j)));
    const t0 = performance.now();
    setWeights(w);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  return times[Math.floor(times.length / 2)];
}

async function load(url) {
  const gltf = await new GLTFLoader().loadAsync(url);
  gltf.scene.traverse((o) => {
    if (o.isMesh && !state.mesh) {
      state.mesh = o;
    }
  });
  const mesh = state.mesh;
  if (!mesh) {
    throw new Error(url + " has no mesh");
  }
  const colour = new THREE.Color().setRGB(0.82, 0.72, 0.58, THREE.LinearSRGBColorSpace);
  // VTK's Phong specular (0.2, power 20) in three's normalized Blinn-Phong: the half-vector
  // exponent 4 times the power, the colour divided by its normalization (n + 2) / 8.
  const specular = (0.2 * 8) / (4 * 20 + 2);
  // The file's tangent-space normal map (mimesh export --normal-map) shades it, as glTF says.
  const original = mesh.material;
  mesh.material = new THREE.MeshPhongMaterial({
    color: colour,
    specular: new THREE.Color().setRGB(specular, specular, specular, THREE.LinearSRGBColorSpace),
    shininess: 4 * 20,
    side: THREE.DoubleSide,
    normalMap: (original && original.normalMap) || null,
  });
  if (original && original.normalMap && original.normalScale) {
    mesh.material.normalScale.copy(original.normalScale);
  }
  scene.add(gltf.scene);
  const targets = (mesh.geometry.userData.targetNames || mesh.userData.targetNames ||
    Object.keys(mesh.morphTargetDictionary || {}));
  state.names = [mesh.name || "base", ...targets];
  state.weights = state.names.map((_, j) => (j === 0 ? 1 : 0));
  const index = mesh.geometry.index;
  state.vertices = mesh.geometry.attributes.position.count;
  state.faces = (index ? index.count : state.vertices) / 3;
  document.getElementById("file").textContent = url;
  document.getElementById("stats").textContent =
    `${state.faces} faces, ${state.vertices} vertices, ${state.names.length} targets`;
  makeSliders();
  makePicker();
  resize();
  const start = params.get("weights");
  setWeights(start ? start.split(",").map(Number) : state.weights);
  vtkView();
  render();
}

window.addEventListener("resize", () => {
  resize();
  render();
});

// For scripts and the test: ready resolves when the model is shown; setWeights(t) takes K
// weights (made convex); vtkView() restores the first view after a weight change (the box of
// the blend, as `mimesh render` frames each picture).
window.mimesh = {
  ready: load(params.get("model") || "model.glb"),
  setWeights,
  vtkView: () => {
    vtkView();
    render();
  },
  timeWeightChanges,
  get weights() {
    return state.weights.slice();
  },
  get names() {
    return state.names.slice();
  },
  get faces() {
    return state.faces;
  },
  // VTK's terms: position, focal point, view up, view angle (degrees).
  get camera() {
    return { position: camera.position.toArray(), focalPoint: controls.target.toArray(),
      viewUp: camera.up.toArray(), viewAngle: camera.fov };
  },
};
