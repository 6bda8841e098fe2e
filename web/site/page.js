// index.html: the demo's four scenes on a <canvas>, stepped at a fixed 60 Hz from real time as
// the desktop window does (apps/demo/main.cpp), with the desktop's keys, the pointer for
// dragging, a level select for the game and on-screen buttons for touch screens.
//
// URL parameters: scene=1..4 (or compare, wrap, game, three), level=NAME (a file of levels/, or
// its base name), help=1 (the key help shown), frames=N (step N frames at once, then hold still:
// a picture that does not depend on the clock, for tests), script=NAME (with frames: play
// scripts/NAME.txt, apps/demo's scripted session, as `umirope render --input` does).
'use strict';

(() => {
  const SCENE_NAMES = { compare: 1, wrap: 2, game: 3, three: 4 };

  const params = new URLSearchParams(location.search);
  const canvas = document.getElementById('screen');
  const ctx = canvas.getContext('2d');
  const status = document.getElementById('status');
  const levelSelect = document.getElementById('level');
  const touch = document.getElementById('touch');

  // The state tests read (web/test/web_test.py).
  const page = (window.umirope = { ready: false, firstFrameMs: null, error: null });

  // A KeyboardEvent as the desktop demo names the key (SDL_GetKeyName, lower case); null for
  // keys the demo does not know.
  function keyName(e) {
    const named = { ArrowLeft: 'left', ArrowRight: 'right', ArrowUp: 'up', ArrowDown: 'down', ' ': 'space',
                    Escape: 'escape', Enter: 'return', Tab: 'tab', Backspace: 'backspace' };
    if (named[e.key]) return named[e.key];
    if (/^F\d{1,2}$/.test(e.key)) return e.key.toLowerCase();
    if (e.key.length === 1) return e.key.toLowerCase();
    return null;
  }

  function fail(message) {
    page.error = message;
    status.textContent = message;
    status.classList.add('error');
    console.error(message);
  }

  async function main() {
    const { module, api, index } = await UmiropeSite.load();
    const W = api.width(), H = api.height();
    const image = ctx.createImageData(W, H);

    // The level select: every shipped level.
    for (const file of index.levels) {
      const option = document.createElement('option');
      option.value = file;
      option.textContent = UmiropeSite.levelLabel(file);
      levelSelect.append(option);
    }
    const wanted = params.get('level');
    const level = (wanted && UmiropeSite.findLevel(index, wanted)) ||
                  UmiropeSite.findLevel(index, api.defaultLevel()) || index.levels[0];
    if (wanted && !UmiropeSite.findLevel(index, wanted)) fail(`level=${wanted}: no such level in levels/`);
    if (level) {
      levelSelect.value = level;
      api.useLevel(`/levels/${level}`);
    }
    levelSelect.addEventListener('change', () => {
      api.useLevel(`/levels/${levelSelect.value}`);
      levelSelect.blur();
      canvas.focus();
      refresh();
    });

    const sceneParam = params.get('scene');
    api.start(SCENE_NAMES[sceneParam] || Number(sceneParam) || 1);
    if (params.get('help') === '1') api.key('f1', 1);

    // Whole-pixel scaling: the largest k for which 256k × 224k device pixels fit the stage.
    function fit() {
      const stage = document.getElementById('stage');
      const dpr = window.devicePixelRatio || 1;
      const k = Math.max(1, Math.floor(Math.min((stage.clientWidth * dpr) / W, (stage.clientHeight * dpr) / H)));
      canvas.style.width = `${(W * k) / dpr}px`;
      canvas.style.height = `${(H * k) / dpr}px`;
      page.scale = k;
    }
    // The stage changes size with the window and with the rows of buttons above and below it.
    new ResizeObserver(fit).observe(document.getElementById('stage'));
    fit();

    // What shows beside the canvas follows the scene: the tabs, the level select, the buttons.
    let shownScene = 0;
    function refresh() {
      const scene = api.scene();
      document.getElementById('help').setAttribute('aria-pressed', api.helpShown() ? 'true' : 'false');
      if (scene === shownScene) return;
      shownScene = scene;
      for (const b of document.querySelectorAll('#scenes button'))
        b.setAttribute('aria-pressed', Number(b.dataset.scene) === scene ? 'true' : 'false');
      document.getElementById('level-select').hidden = scene !== 3;
      status.textContent = `${scene} ${api.title()}: F1 for the keys` +
                           (scene === 2 ? ', drag to move end B' : '');
      touch.replaceChildren(...api.buttons().map(touchButton));
    }

    // Keys held down now (a key up is sent for each when the page loses the focus, as the
    // desktop window gets one from SDL: a game left with Right held would walk on).
    const held = new Set();
    function press(name, down) {
      if (down) held.add(name);
      else held.delete(name);
      api.key(name, down ? 1 : 0);
      refresh();
    }
    window.addEventListener('blur', () => { for (const name of [...held]) press(name, false); });

    // An on-screen button (umi_buttons): its key is down while it is touched (the game reads held
    // keys); `repeat` keys are pressed again every 100 ms, as a held key repeats.
    function touchButton(spec) {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = spec.label;
      b.dataset.key = spec.key;
      let timer = null;
      let touched = false;
      const down = (e) => {
        e.preventDefault();
        if (touched) return;
        touched = true;
        b.setPointerCapture?.(e.pointerId);
        b.classList.add('held');
        press(spec.key, true);
        if (spec.repeat) timer = setInterval(() => press(spec.key, true), 100);
      };
      const up = (e) => {
        e.preventDefault();
        if (!touched) return;
        touched = false;
        b.classList.remove('held');
        clearInterval(timer);
        press(spec.key, false);
      };
      b.addEventListener('pointerdown', down);
      b.addEventListener('pointerup', up);
      b.addEventListener('pointercancel', up);
      b.addEventListener('lostpointercapture', up);
      b.addEventListener('contextmenu', (e) => e.preventDefault());
      return b;
    }

    for (const b of document.querySelectorAll('#scenes button'))
      b.addEventListener('click', () => { press(b.dataset.scene, true); press(b.dataset.scene, false); canvas.focus(); });
    document.getElementById('help').addEventListener('click', () => { press('f1', true); press('f1', false); canvas.focus(); });

    // The keyboard, as the desktop window reads it: a key's repeats are passed on only for UP and
    // DOWN (reeling). ESC, which quits the window, hides the help here (a page does not quit).
    document.addEventListener('keydown', (e) => {
      if (e.target === levelSelect || e.ctrlKey || e.metaKey || e.altKey) return;
      const name = keyName(e);
      if (!name) return;
      e.preventDefault();
      if (e.repeat && name !== 'up' && name !== 'down') return;
      if (name === 'escape') {
        if (api.helpShown()) press('f1', true);
        return;
      }
      press(name, true);
    });
    document.addEventListener('keyup', (e) => {
      if (e.target === levelSelect) return;
      const name = keyName(e);
      if (!name || name === 'escape') return;
      e.preventDefault();
      press(name, false);
    });

    // The pointer (mouse, pen, finger) in logical screen px.
    function at(e) {
      const r = canvas.getBoundingClientRect();
      return [((e.clientX - r.left) / r.width) * W, ((e.clientY - r.top) / r.height) * H];
    }
    canvas.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      e.preventDefault();
      canvas.focus();
      canvas.setPointerCapture(e.pointerId);
      api.pointer(0, ...at(e));
    });
    canvas.addEventListener('pointermove', (e) => api.pointer(2, ...at(e)));
    const release = (e) => { if (e.button === 0 || e.type === 'pointercancel') api.pointer(1, ...at(e)); };
    canvas.addEventListener('pointerup', release);
    canvas.addEventListener('pointercancel', release);

    function present() {
      const ptr = api.draw();
      image.data.set(module.HEAPU8.subarray(ptr, ptr + W * H * 4));
      ctx.putImageData(image, 0, 0);
      if (page.firstFrameMs === null) page.firstFrameMs = performance.now();
    }

    page.api = api;
    page.present = present;
    refresh();

    const fixed = params.get('frames');
    if (fixed !== null) {
      // A still picture after exactly N frames, with the script's events delivered just before
      // their frame is stepped (apps/cli/render.cpp's loop).
      const frames = Math.max(0, Number(fixed) || 0);
      const script = params.get('script') ? await UmiropeSite.fetchText(`scripts/${params.get('script')}.txt`) : '';
      const problem = api.run(script, frames);
      if (problem) fail(`script=${params.get('script')}: ${problem}`);
      present();
      refresh();
      page.ready = true;
      return;
    }

    // Real time cut into fixed 1/60 s steps; after a stall (a hidden tab) the backlog is dropped.
    const STEP = 1 / 60;
    let last = performance.now();
    let backlog = 0;
    function frame(now) {
      backlog = Math.min(backlog + (now - last) / 1000, 0.25);
      last = now;
      let n = 0;
      while (backlog >= STEP) {
        backlog -= STEP;
        ++n;
      }
      if (n) api.step(n);
      present();
      refresh();
      requestAnimationFrame(frame);
    }
    present();
    page.ready = true;
    canvas.focus();
    requestAnimationFrame(frame);
  }

  main().catch((e) => fail(`cannot start: ${e && e.message ? e.message : e}`));
})();
