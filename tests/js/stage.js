// What both browser pages draw with: a renderer of the picture's size, a scene lit after kouxing's
// renderer (render/renderer.cpp: a warm key above right, a cool fill from the left, and a
// hemisphere's light from all round, which also reaches the lips' undersides, as kouxing's wrapped
// diffuse does) on kouxing's background, and the picture read back top row first.
import * as THREE from 'three';

export function makeStage(width, height) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height);
  document.body.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color().setRGB(0.16, 0.17, 0.19, THREE.SRGBColorSpace);
  scene.add(new THREE.HemisphereLight(0xffffff, 0xe0c8b8, 2.0));
  for (const [colour, intensity, x, y, z] of [[0xfff7ea, 1.5, 0.45, 0.55, 0.7], [0xb0c0e0, 0.9, -0.65, 0.1, 0.55]]) {
    const light = new THREE.DirectionalLight(colour, intensity);
    light.position.set(x, y, z);
    scene.add(light);
  }
  return { renderer, scene };
}

// The last picture drawn, RGBA, top row first (as a PNG).
export function readPicture(renderer) {
  const { width, height } = renderer.domElement;
  const gl = renderer.getContext();
  const pixels = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  const rows = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; ++y) rows.set(pixels.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  return rows;
}
