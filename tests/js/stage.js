// What both browser pages draw with: a renderer of the picture's size, and the scene kouxing serve's
// own pages draw in (serve/web/stream.mjs: lit after kouxing's renderer, render/renderer.cpp, a warm
// key above right, a cool fill from the left, and a hemisphere's light from all round, which also
// reaches the lips' undersides, as kouxing's wrapped diffuse does, on kouxing's background); the
// picture read back top row first.
import * as THREE from 'three';
import { litScene, readRows } from '/serve/stream.mjs';

export function makeStage(width, height) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height);
  document.body.appendChild(renderer.domElement);
  return { renderer, scene: litScene(THREE) };
}

// The last picture drawn, RGBA, top row first (as a PNG).
export const readPicture = readRows;
