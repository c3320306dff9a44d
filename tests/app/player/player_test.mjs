// The player page (DIR/frames/index.html) in headless Chromium: a real `cohabit run` is made
// into a temporary folder, served over a tiny local HTTP server (so the test may read the
// timeline's pixels back from a canvas) and driven over the DevTools protocol on a pipe
// (--remote-debugging-pipe: no port, no npm package). It checks that play advances frames, the
// slider and the keys move them, a click on the timeline seeks to that minute and moves the
// playhead there (onto the tick the timeline drew for that minute), the scenario's title is not
// repeated, the icons are drawn SVG (no font glyphs), and nothing is logged as an error.
//
//   node player_test.mjs COHABIT_BINARY SOURCE_DIR [--screenshot FILE.png]
//
// Exit 0 pass, 1 fail, 77 skip (no Chromium).
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';

const SKIP = 77;
const [cohabit, source] = process.argv.slice(2, 4);
const shotAt = process.argv.indexOf('--screenshot');
const screenshot = shotAt > 0 ? process.argv[shotAt + 1] : null;
if (!cohabit || !source) {
  console.error('usage: node player_test.mjs COHABIT_BINARY SOURCE_DIR [--screenshot FILE.png]');
  process.exit(1);
}

function which(name) {
  for (const dir of (process.env.PATH || '').split(':')) {
    const p = path.join(dir || '.', name);
    try { fs.accessSync(p, fs.constants.X_OK); return p; } catch { /* next */ }
  }
  return null;
}
const chromium = process.env.COHABIT_CHROMIUM || which('chromium') || which('chromium-browser');
if (!chromium) {
  console.log('SKIP: Chromium is not installed (Debian package chromium; scripts/deps installs it)');
  process.exit(SKIP);
}

const failures = [];
function check(ok, what) {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) failures.push(what);
}

// A small run: the three-room afternoon, a frame a minute for 30 minutes (frames 0 .. 30).
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'cohabit-player-'));
const out = path.join(work, 'run');
const run = spawnSync(cohabit, ['run', path.join(source, 'scenarios/three-rooms/afternoon.yaml'), '--out', out,
  '--frames-every', '1m', '--until', '30'], { encoding: 'utf8' });
if (run.status !== 0) {
  console.error('cohabit run failed (exit ' + run.status + '):\n' + run.stdout + run.stderr);
  process.exit(1);
}
const summary = JSON.parse(fs.readFileSync(path.join(out, 'summary.json'), 'utf8'));
const title = summary.scenario || summary.name || '';

// Serves the run's folder; anything else is a 404 (which the page must not ask for).
const types = { '.html': 'text/html; charset=utf-8', '.png': 'image/png' };
const server = http.createServer((req, res) => {
  const rel = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  const file = path.join(out, path.normalize(rel));
  if (!file.startsWith(out + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    res.writeHead(404); res.end(); return;
  }
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const url = 'http://127.0.0.1:' + server.address().port + '/frames/index.html';

// Chromium reads commands from fd 3 and writes replies to fd 4, each a JSON text ended by NUL.
const browser = spawn(chromium, ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
  '--no-first-run', '--no-default-browser-check', '--remote-debugging-pipe', '--window-size=1280,1400',
  '--user-data-dir=' + path.join(work, 'profile'), 'about:blank'], { stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'] });
let stderr = '';
browser.stderr.on('data', (d) => { stderr += d; });
const toBrowser = browser.stdio[3], fromBrowser = browser.stdio[4];
let nextId = 1, pending = new Map(), buffered = '';
const events = [];
fromBrowser.on('data', (chunk) => {
  buffered += chunk.toString('utf8');
  for (let end = buffered.indexOf('\0'); end >= 0; end = buffered.indexOf('\0')) {
    const msg = JSON.parse(buffered.slice(0, end));
    buffered = buffered.slice(end + 1);
    if (msg.id && pending.has(msg.id)) {
      const { resolve, reject } = pending.get(msg.id);
      pending.delete(msg.id);
      msg.error ? reject(new Error(JSON.stringify(msg.error))) : resolve(msg.result);
    } else if (msg.method) {
      events.push(msg);
    }
  }
});
function send(method, params = {}, sessionId = undefined) {
  const id = nextId++;
  toBrowser.write(JSON.stringify({ id, method, params, sessionId }) + '\0');
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject });
    setTimeout(() => { if (pending.delete(id)) reject(new Error('timeout: ' + method)); }, 20000);
  });
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
async function waitFor(pred, ms = 10000) {
  for (const t0 = Date.now(); Date.now() - t0 < ms; await sleep(50)) if (await pred()) return true;
  return false;
}

let status = 1;
const watchdog = setTimeout(() => { console.error('FAIL: the test took over 90 s\n' + stderr); process.exit(1); }, 90000);
try {
  const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  const page = (method, params) => send(method, params, sessionId);
  await page('Runtime.enable');
  await page('Log.enable');
  await page('Page.enable');
  await page('Emulation.setDeviceMetricsOverride', { width: 1280, height: 1400, deviceScaleFactor: 1, mobile: false });
  await page('Page.navigate', { url });
  const js = async (expression) => {
    const r = await page('Runtime.evaluate', { expression, returnByValue: true, awaitPromise: true });
    if (r.exceptionDetails) throw new Error('page script failed: ' + expression + ': ' + JSON.stringify(r.exceptionDetails));
    return r.result.value;
  };
  const loaded = await waitFor(() => js(`document.readyState === 'complete' && !!document.getElementById('timeline')
      && document.getElementById('timeline').complete && document.getElementById('frame').complete`).catch(() => false));
  check(loaded, 'the page and its pictures load');
  const state = () => js(`({at: Number(document.getElementById('slider').value), label: document.getElementById('label').textContent,
      src: document.getElementById('frame').getAttribute('src')})`);
  const click = async (x, y) => {
    for (const type of ['mouseMoved', 'mousePressed', 'mouseReleased'])
      await page('Input.dispatchMouseEvent', { type, x, y, button: type === 'mouseMoved' ? 'none' : 'left', clickCount: 1 });
  };
  const centre = async (selector) => js(`(() => { const r = document.querySelector('${selector}').getBoundingClientRect();
      return {x: r.left + r.width / 2, y: r.top + r.height / 2}; })()`);
  const key = async (k, code, vk) => {
    await page('Input.dispatchKeyEvent', { type: 'rawKeyDown', key: k, code, windowsVirtualKeyCode: vk });
    await page('Input.dispatchKeyEvent', { type: 'keyUp', key: k, code, windowsVirtualKeyCode: vk });
  };

  const frameCount = await js('frames.length');
  check(frameCount === 31, 'the page lists the 31 frames of the 30 minutes (got ' + frameCount + ')');
  let s = await state();
  check(s.at === 0 && s.src === '000000.png' && s.label.includes('0:00:00'), 'it opens on the first frame: ' + s.label);

  // The title: in the tab, and once on the page (the frame's header strip), not again above it.
  const docTitle = await js('document.title');
  check(title !== '' && docTitle.includes(title), 'the tab is titled with the scenario ("' + docTitle + '")');
  const shown = await js(`document.body.innerText.split(${JSON.stringify(title)}).length - 1`);
  check(shown === 0 && (await js("document.querySelectorAll('h1,h2').length")) === 0,
    'the page adds no second title over the frame\'s own header (' + shown + ' in the text)');

  // The icons: drawn SVG with a size, and no characters standing in for them.
  const icons = await js(`['first','prev','play','next','last'].map((id) => {
      const b = document.getElementById(id);
      const svg = [...b.querySelectorAll('svg')].find((e) => getComputedStyle(e).display !== 'none');
      const r = svg ? svg.getBoundingClientRect() : {width: 0, height: 0};
      const shapes = svg ? svg.querySelectorAll('path,rect').length : 0;
      return {id, w: r.width, h: r.height, shapes, text: b.textContent.trim()}; })`);
  for (const i of icons)
    check(i.w >= 10 && i.h >= 10 && i.shapes > 0 && /^[a-z ]*$/.test(i.text),
      `button ${i.id}: a drawn icon of ${i.w}x${i.h} px with ${i.shapes} shapes, text "${i.text}"`);

  // Play: frames advance; pause: they stop.
  const play = await centre('#play');
  await click(play.x, play.y);
  const advanced = await waitFor(async () => (await state()).at >= 3, 5000);
  s = await state();
  check(advanced, 'play advances the frames (at frame index ' + s.at + ')');
  check(await js(`getComputedStyle(document.querySelector('#play .pause-icon')).display !== 'none'`),
    'while playing the button shows the pause icon');
  await click(play.x, play.y);
  const paused = (await state()).at;
  await sleep(400);
  s = await state();
  check(s.at === paused && s.at > 0, 'pause stops them (' + paused + ' then ' + s.at + ')');

  // The slider: a click three quarters along it goes to about three quarters of the frames.
  const slider = await js(`(() => { const r = document.getElementById('slider').getBoundingClientRect();
      return {x: r.left, y: r.top + r.height / 2, w: r.width}; })()`);
  await click(slider.x + slider.w * 0.75, slider.y);
  s = await state();
  check(Math.abs(s.at - 22) <= 2 && s.src === String(s.at).padStart(6, '0') + '.png',
    'the slider moves the frames (a click at 3/4 shows frame index ' + s.at + ', ' + s.src + ')');

  // Keys.
  await js('document.activeElement && document.activeElement.blur()');
  const before = (await state()).at;
  await key('ArrowRight', 'ArrowRight', 39);
  check((await state()).at === before + 1, 'ArrowRight steps one frame on');
  await key('ArrowLeft', 'ArrowLeft', 37);
  await key('ArrowLeft', 'ArrowLeft', 37);
  check((await state()).at === before - 1, 'ArrowLeft steps back');
  await key('End', 'End', 35);
  check((await state()).at === 30, 'End goes to the last frame');
  await key('Home', 'Home', 36);
  check((await state()).at === 0, 'Home goes to the first');

  // Seek: click the timeline where minute 12 is; the frame of 0:12:00 shows and the playhead is
  // on the axis tick the timeline drew for minute 12.
  const minute = 12;
  const target = await js(`(() => { const r = picture.getBoundingClientRect();
      return {x: r.left + x_of(${minute} * 60000) * scale(), y: r.top + (timeline.top + timeline.bottom) / 2 * scale(),
              scale: scale()}; })()`);
  await click(target.x, target.y);
  s = await state();
  check(s.at === minute && s.label.includes('0:12:00'), 'a click on the timeline at minute 12 shows that frame: ' + s.label);
  const head = await js(`(() => { const r = document.getElementById('playhead').getBoundingClientRect();
      const p = picture.getBoundingClientRect(); return {x: (r.left + r.width / 2 - p.left) / scale(), h: r.height}; })()`);
  // The playhead in the picture's own pixels, and what the picture has there: its axis ticks are
  // 1 pixel wide and 5 tall in the muted grey (#6b7480) just below the axis line.
  const tick = await js(`(() => { const c = document.createElement('canvas'); c.width = timeline.width; c.height = timeline.height;
      const g = c.getContext('2d'); g.drawImage(picture, 0, 0);
      const y = Math.round(timeline.bottom) + 3, out = [];
      for (let x = Math.round(${head.x}) - 2; x <= Math.round(${head.x}) + 2; ++x) {
        const d = g.getImageData(x, y, 1, 1).data; out.push([x, d[0], d[1], d[2]]); }
      return out; })()`);
  const grey = tick.filter(([, r, g, b]) => Math.abs(r - 0x6b) < 24 && Math.abs(g - 0x74) < 24 && Math.abs(b - 0x80) < 24);
  check(grey.length >= 1 && head.h > 20, `the playhead (x ${head.x.toFixed(1)} in the picture, ${head.h.toFixed(0)} px tall) is on the timeline's tick of minute 12 (${JSON.stringify(tick)})`);
  // A second seek moves it.
  const later = await js(`(() => { const r = picture.getBoundingClientRect();
      return {x: r.left + x_of(25 * 60000) * scale(), y: r.top + timeline.bottom * scale() - 4}; })()`);
  await click(later.x, later.y);
  const moved = await js(`Number(document.getElementById('playhead').dataset.ms)`);
  check((await state()).at === 25 && moved === 25 * 60000, 'a click at minute 25 goes there and moves the playhead');

  if (screenshot) {
    await key('Home', 'Home', 36);
    for (let i = 0; i < 18; ++i) await key('ArrowRight', 'ArrowRight', 39);
    // As tall as the page's content, not the window (measured in a short window, where the
    // content is what scrolls).
    await page('Emulation.setDeviceMetricsOverride', { width: 1280, height: 200, deviceScaleFactor: 1, mobile: false });
    const tall = await js('Math.ceil(document.documentElement.scrollHeight)');
    await page('Emulation.setDeviceMetricsOverride', { width: 1280, height: tall, deviceScaleFactor: 1, mobile: false });
    await sleep(300);
    const shot = await page('Page.captureScreenshot', { format: 'png' });
    fs.writeFileSync(screenshot, Buffer.from(shot.data, 'base64'));
    console.log('screenshot: ' + screenshot);
  }

  // Nothing logged as an error: no script error, no failed load (a 404 is logged too).
  await sleep(200);
  const errors = events.filter((e) => (e.method === 'Runtime.exceptionThrown') ||
    (e.method === 'Runtime.consoleAPICalled' && ['error', 'assert'].includes(e.params.type)) ||
    (e.method === 'Log.entryAdded' && e.params.entry.level === 'error'));
  check(errors.length === 0, 'no console errors' + (errors.length ? ': ' + JSON.stringify(errors) : ''));
  status = failures.length === 0 ? 0 : 1;
} catch (e) {
  console.error('FAIL: ' + e.message + '\n' + stderr);
  status = 1;
} finally {
  clearTimeout(watchdog);
  // Chromium writes its profile until it has exited: wait for that before removing the folder.
  const exited = new Promise((r) => { if (browser.exitCode !== null) r(); else browser.once('exit', r); });
  try { await send('Browser.close'); } catch { /* already gone */ }
  await Promise.race([exited, sleep(5000)]);
  if (browser.exitCode === null) { browser.kill('SIGKILL'); await Promise.race([exited, sleep(2000)]); }
  server.close();
  try { fs.rmSync(work, { recursive: true, force: true, maxRetries: 5, retryDelay: 200 }); } catch (e) {
    console.log('note: could not remove ' + work + ': ' + e.message);
  }
}
console.log(status === 0 ? 'PASS' : 'FAILED: ' + failures.join('; '));
process.exit(status);
