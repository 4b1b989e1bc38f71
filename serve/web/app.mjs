// The page `kouxing serve` serves at /: kouxing's head (GET /head.glb, ARKit's 52 shapes as its
// morph targets) in three.js, driven by what the service streams over /ws (docs/serve.md): each
// chunk's audio is scheduled on Web Audio back to back, and the face shows the ARKit weights of
// the frame the audio clock is at, the head turned on its `neck` node by the frame's head
// rotations. ?test: silent, the face set by window.kouxing.seek(ms) instead of the clock (for the
// browser test); ?token=T for a service that needs its token; ?still, ?seed=N (stream.mjs).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { Stream, bindForm, lightSyllable, litScene, pcm16, pictureSize, readPixels, showSyllables, status, testMode,
  withToken } from '/stream.mjs';

const canvas = document.getElementById('head');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(testMode ? 1 : window.devicePixelRatio);
const scene = litScene(THREE);
const gltf = await new GLTFLoader().loadAsync(withToken('/head.glb'));
scene.add(gltf.scene);
const camera = gltf.cameras[0] || new THREE.PerspectiveCamera(20, 4 / 3, 0.01, 10);
const faces = [];  // every primitive of the head: each has the morph targets
scene.traverse((o) => { if (o.isMesh && o.morphTargetDictionary) faces.push(o); });
const neck = gltf.scene.getObjectByName('neck');  // the head turns about it

function fit() {
  const { width, height } = pictureSize(canvas);
  renderer.setSize(width, height, testMode);
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
}
fit();
window.addEventListener('resize', fit);

const stream = new Stream();
// One frame: its ARKit weight row on every primitive, and the head's turn (the stream's head
// rotations: Live Link's yaw, pitch and roll in radians; the exported glTF's neck turns by yaw
// about +Y, then −pitch about +X, then −roll about +Z, pipeline/export.cpp). Null: at rest.
function showFrame(row, turn) {
  for (const face of faces) {
    stream.arkitNames.forEach((name, k) => {
      const index = face.morphTargetDictionary[name];
      if (index !== undefined) face.morphTargetInfluences[index] = row ? row[k] : 0;
    });
  }
  if (neck) neck.rotation.set(turn ? -turn[1] : 0, turn ? turn[0] : 0, turn ? -turn[2] : 0, 'YXZ');
}

let sentence = null;  // {start, weights by frame, t0 (audio clock at its start), sources}
let audio = null;     // Web Audio, made on the first Speak (browsers start sound only after a gesture)

function speak(text) {
  stop();
  if (!testMode && !audio) audio = new AudioContext();
  const s = { weights: [], turns: [], sources: [], samplesQueued: 0 };
  sentence = s;
  return stream.say(text, {
    start(m) {
      s.start = m;
      showSyllables(m.syllables);
      status(`${m.syllables.length} syllables, ${(m.durationMs / 1000).toFixed(1)} s`);
    },
    chunk(m) {
      m.arkit.weights.forEach((row, i) => { s.weights[m.arkit.frame + i] = row; });
      m.head.rotations.forEach((turn, i) => { s.turns[m.head.frame + i] = turn; });
      if (testMode || m.samples === 0) return;
      const samples = pcm16(m.audio);
      const buffer = audio.createBuffer(1, samples.length, s.start.sampleRate);
      buffer.copyToChannel(Float32Array.from(samples, (v) => v / 32768), 0);
      const source = audio.createBufferSource();
      source.buffer = buffer;
      source.connect(audio.destination);
      if (s.t0 === undefined) s.t0 = audio.currentTime + 0.05;
      source.start(s.t0 + s.samplesQueued / s.start.sampleRate);
      s.samplesQueued += samples.length;
      s.sources.push(source);
    },
    end(m) { s.ended = m; },
  });
}

function stop() {
  stream.stop();
  for (const source of sentence?.sources || []) source.stop();
  sentence = null;
  showFrame(null, null);
}
bindForm(speak, stop);

// The frame the audio clock is at, drawn each display frame.
function draw() {
  const s = sentence;
  if (!testMode && s?.t0 !== undefined && s.weights.length) {
    const t = audio.currentTime - s.t0;
    const frame = Math.max(0, Math.floor(t * s.start.fps));
    const shown = Math.min(frame, s.weights.length - 1);
    if (frame < s.weights.length || !s.ended) showFrame(s.weights[shown], s.turns[shown]);
    else showFrame(null, null);
    lightSyllable(s.start.syllables, t * 1000);
  }
  renderer.render(scene, camera);
  if (!testMode) requestAnimationFrame(draw);
}
draw();
status('ready: type a sentence (Han characters or pinyin) and press Speak');

// The test hook: the last sentence asked for (a promise of its start and end messages); the face
// set to a time of it and drawn; the picture read back.
window.kouxing = {
  lastSentence: null,
  seek(ms) {
    const frame = Math.floor((ms * sentence.start.fps) / 1000);
    const shown = Math.min(frame, sentence.weights.length - 1);
    showFrame(sentence.weights[shown], sentence.turns[shown]);
    renderer.render(scene, camera);
    return frame;
  },
  turns: () => sentence.turns,  // the head's rotations, a frame each (Live Link's nine)
  pixels: () => readPixels(renderer),
  png: () => renderer.domElement.toDataURL('image/png'),
  ready: true,
};
