// A page of kouxing serve in headless Chromium, with the service running: a sentence typed into
// its box and Speak pressed, the stream received, then the face set (the page's test hook, instead
// of playing in real time) to the middle of an /a/ and of a /p/; the lip gap of each picture
// (lip_gap.js) must be open at the /a/ and closed at the /p/, and, given `say -o FRAMES/` of the
// same text with the same options, size and framing, within 20 % or 2 px of kouxing's own frame's.
// Given also STILL_FRAMES (say --still's), the page is the alive one and the head's turn is checked
// instead: at the frame the stream turns the head most, the mouth (the centre of its between-the-
// lips pixels) is where kouxing's own frame has it, not where the still head has it. PAGE is /
// (three.js, kouxing's own player; /?still: speech alone) or /talkinghead.html (TalkingHead's
// streaming on the avatar). The pictures go to OUT_DIR.
//   node serve_page.mjs PORT OUT_DIR [PAGE [TEXT [FRAMES [STILL_FRAMES]]]]
import fs from 'node:fs';
import path from 'node:path';
import { launch } from './browser.mjs';
import { lipGap, mouthCentre } from './lip_gap.js';

const [port, outDir, pagePath = '/', text = 'ba1 ba4 ma1', framesDir, stillFramesDir] = process.argv.slice(2);
const [pageFile, query = ''] = pagePath.split('?');
const label = (pageFile === '/' ? 'page' : path.basename(pageFile, '.html')) + (query ? `_${query}` : '');
const browser = await launch();
let page;
// kouxing's own frame, read through the page's canvas (a data URL is not cross-origin)
async function kouxingFrame(dir, frame) {
  const file = path.join(dir, `frame_${String(frame).padStart(5, '0')}.png`);
  const url = `data:image/png;base64,${fs.readFileSync(file).toString('base64')}`;
  return page.evaluate(async (src) => {
    const image = new Image();
    image.src = src;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width;
    canvas.height = image.height;
    const context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    return { width: image.width, height: image.height, rgba: Array.from(context.getImageData(0, 0, image.width, image.height).data) };
  }, url);
}
let failed = false;
try {
  page = await browser.newPage();
  page.on('console', (m) => console.log(`  [page] ${m.text()}`));
  page.on('pageerror', (e) => console.log(`  [page error] ${e.message}`));
  await page.goto(`http://127.0.0.1:${port}${pageFile}?test&width=320&height=240${query ? `&${query}` : ''}`,
    { waitUntil: 'load' });
  await page.waitForFunction(() => window.kouxing?.ready, { timeout: 120000 });
  // typed, as a person would
  await page.click('#text', { clickCount: 3 });
  await page.keyboard.type(text);
  await page.click('#speak');
  const result = await page.evaluate(async () => window.kouxing.lastSentence);
  if (!result.end) throw new Error(`the sentence did not end: ${JSON.stringify(result)}`);
  const phones = result.start.phones;
  console.log(`serve_page ${pagePath}: "${text}": ${phones.map((p) => p.ipa || 'sil').join(' ')}, ${result.end.chunks} chunks`);
  const middleOf = (ipa, nth = 0) => {
    const found = phones.filter((p) => p.ipa === ipa)[nth];
    if (!found) throw new Error(`no /${ipa}/ in ${text}`);
    return Math.round((found.startMs + found.endMs) / 2);
  };
  const shots = { a: middleOf('a'), p: middleOf('p', 1) };  // the second /p/: between two vowels
  const gaps = {};
  for (const [name, ms] of Object.entries(shots)) {
    const frame = await page.evaluate((t) => window.kouxing.seek(t), ms);
    const { width, height, rgba } = await page.evaluate(() => window.kouxing.pixels());
    gaps[name] = lipGap(rgba, width, height);
    const png = await page.evaluate(() => window.kouxing.png());
    fs.writeFileSync(path.join(outDir, `${label}_${name}.png`), Buffer.from(png.split(',')[1], 'base64'));
    let own = '';
    if (framesDir && !stillFramesDir) {
      const picture = await kouxingFrame(framesDir, frame);
      const kouxingGap = lipGap(picture.rgba, picture.width, picture.height);
      own = `, kouxing's own frame ${kouxingGap} px`;
      if (Math.abs(gaps[name] - kouxingGap) > Math.max(2, 0.2 * kouxingGap)) {
        console.log(`FAIL: /${name}/: the page's lip gap ${gaps[name]} px is not within 20 % or 2 px of kouxing's ${kouxingGap} px`);
        failed = true;
      }
    }
    console.log(`serve_page: /${name}/ at ${ms} ms (frame ${frame}): lip gap ${gaps[name]} px${own}`);
  }
  if (stillFramesDir) {
    // the frame the head is turned most (yaw, pitch, roll: the first three of Live Link's nine)
    const turns = await page.evaluate(() => window.kouxing.turns());
    const size = (t) => Math.hypot(t[0], t[1], t[2]);
    const most = turns.reduce((best, t, f) => (size(t) > size(turns[best]) ? f : best), 0);
    await page.evaluate((t) => window.kouxing.seek(t), ((most + 0.5) * 1000) / result.start.fps);
    const shown = await page.evaluate(() => window.kouxing.pixels());
    const png = await page.evaluate(() => window.kouxing.png());
    fs.writeFileSync(path.join(outDir, `${label}_turned.png`), Buffer.from(png.split(',')[1], 'base64'));
    const centre = (p) => mouthCentre(p.rgba, p.width, p.height);
    const [atPage, atKouxing, atStill] = [centre(shown), centre(await kouxingFrame(framesDir, most)),
      centre(await kouxingFrame(stillFramesDir, most))];
    const apart = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);
    const deg = (r) => ((r * 180) / Math.PI).toFixed(1);
    console.log(`serve_page: the head turned most at frame ${most} (yaw ${deg(turns[most][0])}°, pitch ` +
      `${deg(turns[most][1])}°, roll ${deg(turns[most][2])}°): the mouth at (${atPage.x.toFixed(1)}, ${atPage.y.toFixed(1)}) px ` +
      `on the page, (${atKouxing.x.toFixed(1)}, ${atKouxing.y.toFixed(1)}) in kouxing's frame, ` +
      `(${atStill.x.toFixed(1)}, ${atStill.y.toFixed(1)}) in the still one`);
    if (!(apart(atKouxing, atStill) >= 3 && apart(atPage, atKouxing) <= Math.max(2, 0.25 * apart(atKouxing, atStill)))) {
      console.log('FAIL: the page does not turn the head as kouxing does');
      failed = true;
    }
  }
  if (!(gaps.a >= 2 * Math.max(gaps.p, 1) && gaps.a >= 6)) {
    console.log(`FAIL: the mouth is not open at /a/ (${gaps.a} px) and closed at /p/ (${gaps.p} px)`);
    failed = true;
  }
} catch (e) {
  console.log(`FAIL: ${e.message}`);
  failed = true;
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
