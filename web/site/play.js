// play.html: runs a shipped level from a shipped replay as fast as it goes and writes what
// `umirope play LEVEL --replay REPLAY --frames N` prints, from `player` on, into <pre id="state">
// (and, with trace=T, the lines `--trace T` prints into <pre id="trace">). make web-test checks
// that the two texts are identical for every shipped level and replay.
'use strict';

(() => {
  const params = new URLSearchParams(location.search);
  const status = document.getElementById('status');
  const page = (window.umirope = { ready: false, error: null });

  function fail(message) {
    page.error = message;
    status.textContent = message;
    status.classList.add('error');
    console.error(message);
    page.ready = true;
  }

  // A whole number from the URL, or fallback when absent; null when present but not one.
  function wholeParam(name, fallback) {
    const v = params.get(name);
    if (v === null || v === '') return fallback;
    return /^\d+$/.test(v) ? Number(v) : null;
  }

  async function main() {
    const { module, api, index } = await UmiropeSite.load();
    page.api = api;
    page.FS = module.FS;

    // Links to every level with each replay of its name (level1.tmj with level1.replay and
    // level1.*.replay), so that the page lists what it can run.
    const links = document.getElementById('links');
    for (const level of index.levels) {
      const base = level.slice(0, level.indexOf('.'));
      for (const replay of index.replays.filter((r) => r.startsWith(`${base}.`))) {
        const li = document.createElement('li');
        const a = document.createElement('a');
        a.href = `play.html?level=${encodeURIComponent(level)}&replay=${encodeURIComponent(replay)}`;
        a.textContent = `${level} with ${replay}`;
        li.append(a);
        links.append(li);
      }
    }

    const levelName = params.get('level');
    if (!levelName) {
      status.textContent = 'no level= given: pick a run below';
      page.ready = true;
      return;
    }
    const level = UmiropeSite.findLevel(index, levelName);
    if (!level) return fail(`level=${levelName}: no such level in levels/ (shipped: ${index.levels.join(', ')})`);
    const replayName = params.get('replay');
    const replay = replayName ? UmiropeSite.findReplay(index, replayName) : '';
    if (replay === null) return fail(`replay=${replayName}: no such replay (shipped: ${index.replays.join(', ')})`);
    const frames = wholeParam('frames', -1);
    const trace = wholeParam('trace', 0);
    if (frames === null) return fail('frames= must be a whole number');
    if (trace === null) return fail('trace= must be a whole number');

    const t0 = performance.now();
    const out = api.play(`/levels/${level}`, replay ? `/replays/${replay}` : '', frames, trace);
    const ms = performance.now() - t0;
    if (out.startsWith('error: ')) return fail(out.slice(7));
    const cut = out.indexOf('--\n');
    document.getElementById('trace').textContent = out.slice(0, cut);
    document.getElementById('state').textContent = out.slice(cut + 3);
    page.runMs = ms;
    status.textContent = `${level}${replay ? ` with ${replay}` : ''}: ran in ${ms.toFixed(1)} ms`;
    page.ready = true;
  }

  main().catch((e) => fail(`cannot start: ${e && e.message ? e.message : e}`));
})();
