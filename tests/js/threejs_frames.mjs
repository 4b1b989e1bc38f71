// The exported .glb played in three.js in headless Chromium, frame by frame against kouxing's
// own render of the same frames: the lip gap at the midline in both, within 20 % or 2 px.
//   node threejs_frames.mjs OUT.glb KOUXING_FRAMES_DIR/ SHOTS_DIR/ WIDTH HEIGHT FPS LABEL=FRAME …
// Writes each three.js picture as SHOTS_DIR/threejs_LABEL.png; exit 1 when a gap disagrees.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openPage, serve, waitReady } from './browser.mjs';

const [glb, framesDir, shotsDir, width, height, fps, ...wanted] = process.argv.slice(2);
const here = path.dirname(fileURLToPath(import.meta.url));
const server = await serve({ '/three/': path.join(here, 'node_modules/three') + '/',
  '/serve/': path.join(here, '../../serve/web') + '/', '/tests/': here + '/',
  '/out/': path.resolve(path.dirname(glb)) + '/', '/frames/': path.resolve(framesDir) + '/' });
const browser = await launch();
let failed = false;
try {
  const url = `http://127.0.0.1:${server.address().port}/tests/threejs_page.html?width=${width}&height=${height}&glb=/out/${path.basename(glb)}`;
  const page = await openPage(browser, url);
  await waitReady(page);
  const info = await page.evaluate(() => ({ names: window.kouxing.targetNames, seconds: window.kouxing.clipSeconds, tracks: window.kouxing.tracks }));
  console.log(`three.js: ${info.names.length} morph targets (${info.names.slice(0, 3).join(', ')}, …), a ${info.seconds.toFixed(3)} s clip, tracks ${info.tracks.join(', ')}`);
  if (!info.names.includes('jawOpen')) throw new Error('three.js did not name the targets from extras.targetNames');
  fs.mkdirSync(shotsDir, { recursive: true });
  for (const item of wanted) {
    const [label, frameText] = item.split('=');
    const frame = Number(frameText);
    const shot = await page.evaluate((t) => window.kouxing.frame(t), frame / Number(fps));
    fs.writeFileSync(path.join(shotsDir, `threejs_${label}.png`), Buffer.from(shot.png.split(',')[1], 'base64'));
    const own = await page.evaluate((u) => window.kouxing.kouxingGap(u), `/frames/frame_${String(frame).padStart(5, '0')}.png`);
    const ok = Math.abs(shot.gap - own) <= Math.max(2, 0.2 * own);
    console.log(`${label}: frame ${frame}: lip gap ${shot.gap} px in three.js, ${own} px in kouxing's render (jawOpen ${shot.jawOpen.toFixed(3)}) ${ok ? 'agree' : 'DISAGREE'}`);
    failed ||= !ok;
  }
} finally {
  await browser.close();
  server.close();
}
process.exit(failed ? 1 : 0);
