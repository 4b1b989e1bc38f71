// The exported .glb in three.js, as a page of one's own would show it: GLTFLoader, its morph
// targets named from extras.targetNames, its `weights` animation set to a time by an
// AnimationMixer, drawn through the exported camera. window.kouxing.frame(t) returns the picture.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { lipGap } from '/tests/lip_gap.js';

const params = new URLSearchParams(location.search);
const width = Number(params.get('width')), height = Number(params.get('height'));
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(width, height);
document.body.appendChild(renderer.domElement);

const gltf = await new GLTFLoader().loadAsync(params.get('glb'));
const scene = new THREE.Scene();
scene.add(gltf.scene);
scene.background = new THREE.Color().setRGB(0.16, 0.17, 0.19, THREE.SRGBColorSpace);
// Lights after kouxing's renderer's (render/renderer.cpp): a warm key above right, a cool fill
// from the left, and a hemisphere's light from all round, which also reaches the lips' undersides
// (kouxing's wrapped diffuse lights them).
scene.add(new THREE.HemisphereLight(0xffffff, 0xe0c8b8, 2.0));
const light = (colour, intensity, x, y, z) => {
  const l = new THREE.DirectionalLight(colour, intensity);
  l.position.set(x, y, z);
  scene.add(l);
};
light(0xfff7ea, 1.5, 0.45, 0.55, 0.7);
light(0xb0c0e0, 0.9, -0.65, 0.1, 0.55);
scene.updateMatrixWorld(true);
const camera = gltf.cameras[0];
camera.aspect = width / height;
camera.updateProjectionMatrix();
const mixer = new THREE.AnimationMixer(scene);
const clip = gltf.animations[0];
mixer.clipAction(clip).play();

let head = null;
scene.traverse((o) => { if (o.isMesh && o.morphTargetDictionary && !head) head = o; });

window.kouxing = {
  targetNames: Object.keys(head.morphTargetDictionary),
  clipSeconds: clip.duration,
  tracks: clip.tracks.map((t) => t.name),
  // The picture at time t (seconds), and its lip gap.
  frame(t) {
    mixer.setTime(t);
    renderer.render(scene, camera);
    const gl = renderer.getContext();
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const rows = new Uint8Array(width * height * 4);  // top row first, as a PNG
    for (let y = 0; y < height; ++y) rows.set(pixels.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
    return { gap: lipGap(rows, width, height), png: renderer.domElement.toDataURL('image/png'),
      jawOpen: head.morphTargetInfluences[head.morphTargetDictionary.jawOpen] };
  },
  // The lip gap of one of kouxing's own frames (a PNG served beside the page).
  async kouxingGap(url) {
    const image = new Image();
    image.src = url;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width, canvas.height = image.height;
    const context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    return lipGap(context.getImageData(0, 0, image.width, image.height).data, image.width, image.height);
  },
};
document.title = 'ready';
