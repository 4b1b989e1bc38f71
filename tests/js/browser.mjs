// What the browser tests share: a static server on a loopback port (Chromium blocks module
// imports from file://), and Debian's Chromium, headless, drawing WebGL with SwiftShader (no GPU),
// driven by puppeteer-core.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
  '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json', '.png': 'image/png', '.wav': 'audio/wav' };

// Serves each URL prefix from its folder: { '/three/': '/…/node_modules/three/', … }.
export function serve(roots) {
  const server = http.createServer((request, response) => {
    const url = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
    if (url === '/favicon.ico') {
      response.writeHead(204).end();
      return;
    }
    const prefix = Object.keys(roots).filter((p) => url.startsWith(p)).sort((a, b) => b.length - a.length)[0];
    const file = prefix && path.join(roots[prefix], url.slice(prefix.length));
    if (!file || !file.startsWith(roots[prefix]) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      response.writeHead(404).end();
      return;
    }
    response.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(response);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

export async function launch() {
  const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
  return puppeteer.launch({
    executablePath,
    headless: true,
    args: ['--no-sandbox', '--disable-dev-shm-usage', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
      '--autoplay-policy=no-user-gesture-required'],
  });
}

// Until the page's module says it is ready (its title), or fails: its error, thrown here.
export async function waitReady(page) {
  await page.waitForFunction(() => document.title === 'ready' || document.title.startsWith('error'), { timeout: 120000 });
  const title = await page.title();
  if (title !== 'ready') throw new Error(`the page failed: ${title}`);
}

// A page that prints its console and fails on its errors.
export async function openPage(browser, url) {
  const page = await browser.newPage();
  page.on('console', (m) => console.log(`  [page] ${m.text()}`));
  page.on('pageerror', (e) => console.log(`  [page error] ${e.message}`));
  // a module that throws at the top leaves its title unset: say so in it
  await page.evaluateOnNewDocument(() => {
    window.addEventListener('error', (e) => { document.title = `error: ${e.message}`; });
    window.addEventListener('unhandledrejection', (e) => { document.title = `error: ${e.reason}`; });
  });
  await page.goto(url, { waitUntil: 'load' });
  return page;
}
