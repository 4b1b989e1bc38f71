// kouxing's speakAudio object played by TalkingHead (npm @met4citizen/talkinghead) on kouxing's
// avatar (export --armature rpm) in headless Chromium, stepped to given times of the speech (not
// in real time): the mouth open at an /a/, closed at a /p/.
//   node talkinghead_frames.mjs AVATAR.glb SPEECH.json SAMPLE_RATE SHOTS_DIR OPEN_MS CLOSED_MS
// Exit 1 unless the /a/'s lip gap is at least 4 times the /p/'s and 20 px or more.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openPage, serve, waitReady } from './browser.mjs';

const [glb, speech, rate, shotsDir, openMs, closedMs] = process.argv.slice(2);
const here = path.dirname(fileURLToPath(import.meta.url));
const server = await serve({ '/three/': path.join(here, 'node_modules/three') + '/',
  '/serve/': path.join(here, '../../serve/web') + '/',
  '/talkinghead/': path.join(here, 'node_modules/@met4citizen/talkinghead') + '/', '/tests/': here + '/',
  '/out/': path.resolve(path.dirname(glb)) + '/', '/speech/': path.resolve(path.dirname(speech)) + '/' });
const browser = await launch();
let failed = true;
try {
  const url = `http://127.0.0.1:${server.address().port}/tests/talkinghead_page.html?glb=/out/${path.basename(glb)}` +
    `&speech=/speech/${path.basename(speech)}&rate=${rate}`;
  const page = await openPage(browser, url);
  await waitReady(page);
  const started = await page.evaluate(() => window.kouxing.speak());
  console.log(`TalkingHead: the avatar loaded (${started.morphs} meshes with morph targets), the speech started at its clock ${started.start.toFixed(0)} ms`);
  fs.mkdirSync(shotsDir, { recursive: true });
  const shots = {};
  for (const [label, ms] of [['closed_p', Number(closedMs)], ['open_a', Number(openMs)]].sort((a, b) => a[1] - b[1])) {
    const shot = await page.evaluate((t) => window.kouxing.frame(t), ms);
    fs.writeFileSync(path.join(shotsDir, `talkinghead_${label}.png`), Buffer.from(shot.png.split(',')[1], 'base64'));
    console.log(`${label}: ${ms} ms into the speech: lip gap ${shot.gap} px, jawOpen ${shot.jawOpen?.toFixed(3)}`);
    shots[label] = shot;
  }
  failed = !(shots.open_a.gap >= 20 && shots.open_a.gap >= 4 * Math.max(1, shots.closed_p.gap));
  console.log(failed ? 'the mouth is not open at the /a/ and closed at the /p/' : 'open at the /a/, closed at the /p/');
} finally {
  await browser.close();
  server.close();
}
process.exit(failed ? 1 : 0);
