// What both pages share: loading the WebAssembly module (umirope.js, built from web/src), its C
// API as JS functions, and the shipped levels and replays written into the module's file system
// (/levels, /replays), as listed by levels/index.json (made by the build, web/cmake/site.cmake).
'use strict';

const UmiropeSite = (() => {
  async function fetchText(url) {
    const response = await fetch(url);
    if (!response.ok) throw new Error(`cannot fetch ${url}: HTTP ${response.status}`);
    return response.text();
  }

  // Resolves to {module, api, index} once the module runs and every level and replay is in its
  // file system.
  async function load() {
    const module = await createUmiropeModule();
    const f = (name, ret, args) => module.cwrap(name, ret, args);
    const api = {
      start: f('umi_start', 'number', ['number']),
      key: f('umi_key', null, ['string', 'number']),
      pointer: f('umi_pointer', null, ['number', 'number', 'number']),
      step: f('umi_step', null, ['number']),
      run: f('umi_run', 'string', ['string', 'number']),
      draw: f('umi_draw', 'number', []),
      width: f('umi_width', 'number', []),
      height: f('umi_height', 'number', []),
      scene: f('umi_scene', 'number', []),
      helpShown: f('umi_help_shown', 'number', []),
      frame: f('umi_frame', 'number', []),
      title: f('umi_title', 'string', []),
      keyHelp: f('umi_key_help', 'string', []),
      trace: f('umi_trace', 'string', []),
      buttons: () => JSON.parse(module.ccall('umi_buttons', 'string', [], [])),
      defaultLevel: f('umi_default_level', 'string', []),
      useLevel: f('umi_use_level', null, ['string']),
      play: f('umi_play', 'string', ['string', 'string', 'number', 'number']),
    };
    const index = JSON.parse(await fetchText('levels/index.json'));
    module.FS.mkdir('/levels');
    module.FS.mkdir('/replays');
    await Promise.all([
      ...index.levels.map(async (name) => module.FS.writeFile(`/levels/${name}`, await fetchText(`levels/${name}`))),
      ...index.replays.map(async (name) => module.FS.writeFile(`/replays/${name}`, await fetchText(`replays/${name}`))),
    ]);
    return { module, api, index };
  }

  // A level by file name ("level1.tmj") or base name ("level1": the Tiled file if there is
  // one, else the first with that name); null if none is shipped.
  function findLevel(index, name) {
    if (index.levels.includes(name)) return name;
    return index.levels.find((f) => f === `${name}.tmj`) || index.levels.find((f) => f.startsWith(`${name}.`)) || null;
  }

  // A replay by file name ("level1.replay") or name ("level1"); null if none is shipped.
  function findReplay(index, name) {
    if (index.replays.includes(name)) return name;
    return index.replays.find((f) => f === `${name}.replay`) || null;
  }

  // "level1.tmj" -> "level1 (Tiled)", "level1.txt" -> "level1 (ASCII)".
  function levelLabel(file) {
    const dot = file.lastIndexOf('.');
    const kind = { tmj: 'Tiled', json: 'Tiled', txt: 'ASCII' }[file.slice(dot + 1)] || file.slice(dot + 1);
    return `${file.slice(0, dot)} (${kind})`;
  }

  return { load, findLevel, findReplay, levelLabel, fetchText };
})();
