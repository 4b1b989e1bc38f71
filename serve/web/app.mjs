// The page `kouxing serve` serves at /: kouxing's head (GET /head.glb, ARKit's 52 shapes as its
// morph targets) in three.js, driven by what the service streams over /ws (docs/serve.md): each
// chunk's audio is scheduled on Web Audio back to back, and the face shows the ARKit weights of
// the frame the audio clock is at. ?test: silent, the face set by window.kouxing.seek(ms) instead
// of the clock (for the browser test); ?token=T for a service that needs its token.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const params = new URLSearchParams(location.search);
const token = params.get('token');
const testMode = params.has('test');
const canvas = document.getElementById('head');
const statusLine = document.getElementById('status');
const syllableRow = document.getElementById('syllables');
const say = (text) => { statusLine.textContent = text; };

const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(testMode ? 1 : window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color().setRGB(0.16, 0.17, 0.19, THREE.SRGBColorSpace);
// A warm key above right, a cool fill from the left, a hemisphere's light from all round: as
// kouxing's own renderer lights the head.
scene.add(new THREE.HemisphereLight(0xffffff, 0xe0c8b8, 2.0));
for (const [colour, intensity, x, y, z] of [[0xfff7ea, 1.5, 0.45, 0.55, 0.7], [0xb0c0e0, 0.9, -0.65, 0.1, 0.55]]) {
  const light = new THREE.DirectionalLight(colour, intensity);
  light.position.set(x, y, z);
  scene.add(light);
}

const withToken = (path) => (token ? `${path}${path.includes('?') ? '&' : '?'}token=${encodeURIComponent(token)}` : path);
const gltf = await new GLTFLoader().loadAsync(withToken('/head.glb'));
scene.add(gltf.scene);
const camera = gltf.cameras[0] || new THREE.PerspectiveCamera(20, 4 / 3, 0.01, 10);
const faces = [];  // every primitive of the head: each has the morph targets
scene.traverse((o) => { if (o.isMesh && o.morphTargetDictionary) faces.push(o); });

function fitCanvas() {
  const width = testMode ? Number(params.get('width') || 640) : canvas.clientWidth;
  const height = testMode ? Number(params.get('height') || 480) : Math.round(width * 3 / 4);
  renderer.setSize(width, height, testMode);
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
}
fitCanvas();
window.addEventListener('resize', fitCanvas);

let arkitNames = [];
// One ARKit weight row on every primitive (null: all at rest).
function showWeights(row) {
  for (const face of faces) {
    for (let k = 0; k < arkitNames.length; ++k) {
      const index = face.morphTargetDictionary[arkitNames[k]];
      if (index !== undefined) face.morphTargetInfluences[index] = row ? row[k] : 0;
    }
  }
}

// The sentence being received or played.
let sentence = null;
let audio = null;  // Web Audio, made on the first Speak (browsers start sound only after a gesture)
let sentenceEnded = null;
let nextId = 1;

function fromBase64Pcm(text) {
  const bytes = Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
  const samples = new Int16Array(bytes.buffer, 0, bytes.length >> 1);
  const floats = new Float32Array(samples.length);
  for (let i = 0; i < samples.length; ++i) floats[i] = samples[i] / 32768;
  return floats;
}

function showSyllables(syllables) {
  syllableRow.replaceChildren(...syllables.map((s) => {
    const span = document.createElement('span');
    span.textContent = s.text;
    span.title = s.pinyin;
    return span;
  }));
}

const socket = new WebSocket(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}${withToken('/ws')}`);
const opened = new Promise((resolve, reject) => {
  socket.addEventListener('open', resolve);
  socket.addEventListener('error', () => reject(new Error('the WebSocket did not open')));
});
socket.addEventListener('close', () => say('the service closed the connection'));
socket.addEventListener('message', (event) => {
  const m = JSON.parse(event.data);
  if (m.type === 'hello') {
    arkitNames = m.arkit;
  } else if (m.type === 'error') {
    say(`${m.code}: ${m.message}`);
    if (sentence && m.id === sentence.id) sentenceEnded?.resolve({ error: m });
  } else if (!sentence || m.id !== sentence.id) {
    // a sentence stopped or replaced: what is still on its way is dropped
  } else if (m.type === 'start') {
    Object.assign(sentence, { start: m, fps: m.fps, weights: [], samplesQueued: 0 });
    showSyllables(m.syllables);
    say(`${m.syllables.length} syllables, ${(m.durationMs / 1000).toFixed(1)} s`);
  } else if (m.type === 'chunk') {
    m.arkit.weights.forEach((row, i) => { sentence.weights[m.arkit.frame + i] = row; });
    if (!testMode && audio && m.samples > 0) {
      const buffer = audio.createBuffer(1, m.samples, sentence.start.sampleRate);
      buffer.copyToChannel(fromBase64Pcm(m.audio), 0);
      const source = audio.createBufferSource();
      source.buffer = buffer;
      source.connect(audio.destination);
      if (sentence.t0 === undefined) sentence.t0 = audio.currentTime + 0.05;
      source.start(sentence.t0 + sentence.samplesQueued / sentence.start.sampleRate);
      sentence.samplesQueued += m.samples;
      sentence.sources.push(source);
    }
  } else if (m.type === 'end') {
    sentence.ended = m;
    sentenceEnded?.resolve({ start: sentence.start, end: m });
  }
});

async function speak(text) {
  await opened;
  stop();
  if (!testMode && !audio) audio = new AudioContext();
  sentence = { id: `page-${nextId++}`, sources: [] };
  let resolve;
  const done = new Promise((r) => { resolve = r; });
  sentenceEnded = { resolve };
  socket.send(JSON.stringify({ type: 'say', v: 1, id: sentence.id, text }));
  say('speaking…');
  return done;
}

function stop() {
  if (!sentence) return;
  if (!sentence.ended) socket.send(JSON.stringify({ type: 'stop', v: 1, id: sentence.id }));
  for (const s of sentence.sources) s.stop();
  sentence = null;
  showWeights(null);
}

document.getElementById('form').addEventListener('submit', (event) => {
  event.preventDefault();
  window.kouxing.lastSentence = speak(document.getElementById('text').value);
});
document.getElementById('stop').addEventListener('click', stop);

// The frame the audio clock is at, drawn each display frame.
function draw() {
  if (!testMode && sentence?.t0 !== undefined && sentence.weights.length) {
    const t = audio.currentTime - sentence.t0;
    const frame = Math.max(0, Math.floor(t * sentence.fps));
    showWeights(sentence.weights[Math.min(frame, sentence.weights.length - 1)]);
    const ms = t * 1000;
    syllableRow.childNodes.forEach((span, i) => {
      const s = sentence.start.syllables[i];
      span.className = ms >= s.startMs && ms < s.endMs ? 'now' : '';
    });
    if (sentence.ended && frame >= sentence.weights.length) showWeights(null);
  }
  renderer.render(scene, camera);
  if (!testMode) requestAnimationFrame(draw);
}
draw();
say('ready: type a sentence (Han characters or pinyin) and press Speak');

// The test hook: the last sentence asked for (its start and end messages, once ended), and the
// face set to a time of it and drawn, its picture read back (RGBA, top row first).
window.kouxing = {
  lastSentence: null,
  seek(ms) {
    const frame = Math.floor((ms * sentence.fps) / 1000);
    showWeights(sentence.weights[Math.min(frame, sentence.weights.length - 1)]);
    renderer.render(scene, camera);
    return frame;
  },
  pixels() {
    const gl = renderer.getContext();
    const { width, height } = renderer.domElement;
    const raw = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, raw);
    const rows = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; ++y) rows.set(raw.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
    return { width, height, rgba: Array.from(rows) };
  },
  png: () => renderer.domElement.toDataURL('image/png'),
  ready: true,
};
