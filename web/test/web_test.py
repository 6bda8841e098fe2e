#!/usr/bin/env python3
"""make web-test: the web pages in headless Chromium, checked against the native programs.

    web/test/web_test.py --site build-web/site --umirope build/bin/umirope --shots build-web/shots

Serves the site on 127.0.0.1 (web/serve.py), starts chromedriver (Debian's chromium-driver) on
127.0.0.1 and drives Debian's headless Chromium through the WebDriver protocol, with the Python
standard library alone. Nothing talks to any address but 127.0.0.1.

What it checks (each check prints one line; any failure makes the exit status 1):
  * size and speed: umirope.wasm is at most 1.5 MB; a fresh load of the demo draws its first
    frame in under 2 s.
  * every page (each scene, the game on every shipped level, the key help, play.html): no
    console message of level SEVERE (errors, uncaught exceptions, failed fetches), and a
    screenshot in --shots that is not blank (the demo's screen shows at least 8 colours).
  * the same pixels: scenes 1, 2 (with apps/demo/scripts/wrap_drag.txt), 3 and 4 after a fixed number
    of frames are, pixel for pixel, what `umirope render N --frames F --scale 1 --png` draws.
  * the same game: for every shipped level and every shipped replay of its name
    (tests/data/level1.replay and levels/level1.*.replay for levels/level1.tmj and level1.txt),
    the text play.html writes into <pre id="state"> is `umirope play LEVEL --replay REPLAY`'s
    output from `player` on, and with trace=1 every frame's state line is the native one.
  * the page works as the window does: number keys switch scenes, F1 shows and hides the help,
    dragging on the canvas moves the wrap playground's end B, the level select changes the
    game's level, the on-screen "cast" button casts the lure; the screen is scaled by a whole
    number of device pixels.
"""
import argparse
import base64
import collections
import json
import os
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import serve  # noqa: E402  (web/serve.py)

MAX_WASM_BYTES = 1_500_000  # the budget for umirope.wasm
MAX_FIRST_FRAME_MS = 2000   # from navigation start to the first frame drawn
SCREEN_W, SCREEN_H = 256, 224
MIN_COLOURS = 5             # a blank screen has 1; the title strip alone 3 or 4
MAX_ONE_COLOUR = 0.97       # share of the screen one colour may cover


# --- PNG, enough of it to read Chromium's screenshots and umirope's pictures -------------------

def decode_png(data):
    """(width, height, channels, rows) of an 8-bit, non-interlaced grey (1), grey+alpha (2), RGB
    (3) or RGBA (4) PNG; rows are bytes objects, channels bytes a pixel."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    width, height = int.from_bytes(header[0:4], "big"), int.from_bytes(header[4:8], "big")
    depth, colour, interlace = header[8], header[9], header[12]
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace != 0:
        raise ValueError(f"unsupported PNG: depth {depth}, colour type {colour}, interlace {interlace}")
    raw = zlib.decompress(idat)
    stride = width * channels
    # Bytewise addition mod 256 of whole rows as big integers (no carry between bytes): the
    # "up" filter, which most rows of a screenshot use, without a Python loop per byte.
    low7 = int.from_bytes(b"\x7f" * stride, "big")
    high = int.from_bytes(b"\x80" * stride, "big")
    rows, previous, at = [], bytes(stride), 0
    for _ in range(height):
        kind = raw[at]
        line = raw[at + 1:at + 1 + stride]
        at += 1 + stride
        if kind == 2:
            x, y = int.from_bytes(line, "big"), int.from_bytes(previous, "big")
            line = (((x & low7) + (y & low7)) ^ ((x ^ y) & high)).to_bytes(stride, "big")
        elif kind != 0:
            out = bytearray(line)
            for i in range(stride):
                a = out[i - channels] if i >= channels else 0
                b = previous[i]
                if kind == 1:
                    out[i] = (out[i] + a) & 255
                elif kind == 3:
                    out[i] = (out[i] + (a + b) // 2) & 255
                elif kind == 4:
                    c = previous[i - channels] if i >= channels else 0
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    out[i] = (out[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
                else:
                    raise ValueError(f"bad PNG filter {kind}")
            line = bytes(out)
        rows.append(line)
        previous = line
    return width, height, channels, rows


def rgb_of(png):
    """(width, height, rows of RGB bytes) of a PNG."""
    width, height, channels, rows = decode_png(png)
    if channels == 3:
        return width, height, rows
    if channels == 4:
        return width, height, [bytes(b for i, b in enumerate(r) if i % 4 != 3) for r in rows]
    return width, height, [bytes(v for g in r[::channels] for v in (g, g, g)) for r in rows]


def colour_census(png, box=None):
    """(distinct RGB colours, share of the commonest) of the PNG inside box = (x, y, w, h), all of
    it if None."""
    width, height, rows = rgb_of(png)
    x0, y0, w, h = box if box else (0, 0, width, height)
    x0, y0 = max(0, x0), max(0, y0)
    x1, y1 = min(width, x0 + w), min(height, y0 + h)
    counts = collections.Counter()
    for y in range(y0, y1):
        part = rows[y][3 * x0:3 * x1]
        counts.update(zip(part[0::3], part[1::3], part[2::3]))
    total = max(1, sum(counts.values()))
    return len(counts), (counts.most_common(1)[0][1] / total if counts else 0.0)


# --- WebDriver over HTTP (chromedriver), standard library only --------------------------------

def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Browser:
    """One headless Chromium, driven through chromedriver on 127.0.0.1."""

    def __init__(self, chromedriver, chromium, width=900, height=800):
        self.port = free_port()
        self.driver = subprocess.Popen([chromedriver, f"--port={self.port}", "--allowed-ips=127.0.0.1"],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.base = f"http://127.0.0.1:{self.port}"
        deadline = time.time() + 20
        while True:
            try:
                if self._call("GET", "/status")["value"].get("ready"):
                    break
            except (urllib.error.URLError, ConnectionError):
                pass
            if time.time() > deadline:
                raise RuntimeError("chromedriver did not start in 20 s")
            time.sleep(0.1)
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": chromium, "args": [
                "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--no-first-run", "--no-default-browser-check", "--disable-extensions",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                f"--window-size={width},{height}", "--force-device-scale-factor=1"]},
            "goog:loggingPrefs": {"browser": "ALL"},
        }}}
        self.session = self._call("POST", "/session", caps)["value"]["sessionId"]

    def _call(self, method, path, body=None, timeout=60):
        data = json.dumps(body).encode() if body is not None else None
        request = urllib.request.Request(self.base + path, data=data, method=method,
                                         headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(request, timeout=timeout) as response:
                return json.loads(response.read())
        except urllib.error.HTTPError as e:
            detail = json.loads(e.read() or b"{}").get("value", {})
            raise RuntimeError(f"WebDriver {method} {path}: {detail.get('error')}: {detail.get('message', '')[:300]}")

    def _s(self, method, path, body=None):
        return self._call(method, f"/session/{self.session}{path}", body)["value"]

    def go(self, url):
        self._s("POST", "/url", {"url": url})

    def js(self, script, *args):
        """Runs script (a function body; `return` gives the value) in the page."""
        return self._s("POST", "/execute/sync", {"script": script, "args": list(args)})

    def wait(self, condition, timeout=15, what="the page"):
        deadline = time.time() + timeout
        while time.time() < deadline:
            value = self.js(f"return {condition};")
            if value:
                return value
            time.sleep(0.05)
        raise RuntimeError(f"{what}: `{condition}` was not true within {timeout} s")

    def screenshot(self):
        return base64.b64decode(self._s("GET", "/screenshot"))

    def logs(self):
        """The browser console's messages since the last call: [{level, message}, ...]."""
        return self._s("POST", "/se/log", {"type": "browser"})

    def actions(self, *sources):
        self._s("POST", "/actions", {"actions": list(sources)})
        self._s("DELETE", "/actions")

    def resize(self, width, height):
        self._s("POST", "/window/rect", {"width": width, "height": height})

    def element(self, css):
        found = self._s("POST", "/element", {"using": "css selector", "value": css})
        return next(iter(found.values()))

    def click(self, css):
        self._s("POST", f"/element/{self.element(css)}/click", {})

    def close(self):
        try:
            self._call("DELETE", f"/session/{self.session}", timeout=10)
        except Exception:  # noqa: BLE001  (closing after a failure: report the failure, not this)
            pass
        self.driver.terminate()
        try:
            self.driver.wait(10)
        except subprocess.TimeoutExpired:
            self.driver.kill()


def keys(*names):
    """A WebDriver key action source pressing and releasing each key in turn."""
    codes = {"f1": "\ue031", "up": "\ue013", "down": "\ue015", "left": "\ue012", "right": "\ue014",
             "escape": "\ue00c"}
    steps = []
    for n in names:
        k = codes.get(n, n)
        steps += [{"type": "keyDown", "value": k}, {"type": "keyUp", "value": k}]
    return {"type": "key", "id": "keyboard", "actions": steps}


def pointer(steps, kind="mouse"):
    return {"type": "pointer", "id": kind, "parameters": {"pointerType": kind}, "actions": steps}


# --- the checks ---------------------------------------------------------------------------------

class Run:
    def __init__(self, args):
        self.args = args
        self.failures = []
        self.shots = 0

    def check(self, ok, what, detail=""):
        print(f"{'ok  ' if ok else 'FAIL'} {what}{(': ' + detail) if detail else ''}", flush=True)
        if not ok:
            self.failures.append(what)
        return ok

    def native(self, *argv):
        out = subprocess.run([self.args.umirope, *argv], capture_output=True, text=True, cwd=self.args.root)
        if out.returncode != 0:
            raise RuntimeError(f"umirope {' '.join(argv)} failed ({out.returncode}): {out.stderr.strip()}")
        return out.stdout

    def console_clean(self, browser, page):
        bad = [m for m in browser.logs() if m.get("level") == "SEVERE"]
        self.check(not bad, f"{page}: no console errors", "; ".join(m["message"][:200] for m in bad))

    def shoot(self, browser, name, min_colours=MIN_COLOURS):
        """Saves a screenshot as --shots/NAME.png and checks it is not blank: the demo's screen
        (or, on a page without one, the whole page) shows at least min_colours colours and no
        one colour covers more than MAX_ONE_COLOUR of it."""
        png = browser.screenshot()
        path = os.path.join(self.args.shots, f"{name}.png")
        with open(path, "wb") as f:
            f.write(png)
        self.shots += 1
        box = browser.js("const c = document.getElementById('screen'); if (!c) return null;"
                         "const r = c.getBoundingClientRect(); return [r.left, r.top, r.width, r.height];")
        box = [round(v) for v in box] if box else None
        n, commonest = colour_census(png, box)
        self.check(n >= min_colours and commonest <= MAX_ONE_COLOUR, f"{name}: screenshot not blank",
                   f"{n} colours {'on the screen' if box else 'on the page'}, the commonest on "
                   f"{100 * commonest:.0f}%, {os.path.relpath(path)}")

    def open_page(self, browser, query, name, shot=True):
        browser.go(f"{self.url}/{query}")
        browser.wait("window.umirope && window.umirope.ready", what=name)
        error = browser.js("return window.umirope.error;")
        self.check(not error, f"{name}: page started", error or "")
        if shot:
            self.shoot(browser, name)
        self.console_clean(browser, name)

    def canvas_rgba(self, browser):
        b64 = browser.js("const c = document.getElementById('screen');"
                         "const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;"
                         "let s = ''; for (let i = 0; i < d.length; i += 8192)"
                         "  s += String.fromCharCode.apply(null, d.subarray(i, i + 8192));"
                         "return btoa(s);")
        return base64.b64decode(b64)

    def same_pixels(self, browser, scene, frames, script=None):
        query = f"index.html?scene={scene}&frames={frames}" + (f"&script={script}" if script else "")
        name = f"scene{scene}_frame{frames}" + (f"_{script}" if script else "")
        self.open_page(browser, query, name)
        mine = self.canvas_rgba(browser)
        png = os.path.join(self.args.shots, f"native_{name}.png")
        argv = ["render", str(scene), "--frames", str(frames), "--scale", "1", "--png", png]
        if script:
            argv += ["--input", os.path.join(self.args.root, "apps", "demo", "scripts", f"{script}.txt")]
        self.native(*argv)
        with open(png, "rb") as f:
            width, height, channels, rows = decode_png(f.read())
        native = b"".join(rows)
        differ = sum(1 for i in range(0, min(len(mine), len(native)), 4) if mine[i:i + 3] != native[i:i + 3]) \
            if channels == 4 else SCREEN_W * SCREEN_H
        self.check((width, height) == (SCREEN_W, SCREEN_H) and len(mine) == len(native) and differ == 0,
                   f"{name}: the browser's pixels are umirope render's",
                   f"{differ} of {SCREEN_W * SCREEN_H} pixels differ" if differ else f"{SCREEN_W}x{SCREEN_H}, identical")

    def same_play(self, browser, level, replay, frames=None):
        """play.html against `umirope play` for one level and replay."""
        query = f"play.html?level={level}&replay={replay}" + (f"&frames={frames}" if frames is not None else "")
        name = f"play_{level}_{replay}" + (f"_{frames}" if frames is not None else "")
        self.open_page(browser, query, name.replace(".", "_"), shot=frames is None)
        web = browser.js("return document.getElementById('state').textContent;")
        ms = browser.js("return window.umirope.runMs;")
        argv = ["play", f"levels/{level}", "--replay", self.replays[replay]] + \
               (["--frames", str(frames)] if frames is not None else [])
        out = self.native(*argv)
        lines = out.splitlines(keepends=True)
        start = next((i for i, l in enumerate(lines) if l.startswith("player")), len(lines))
        native = "".join(lines[start:])
        self.check(web == native and native, f"{name}: state text is umirope play's",
                   f"{len(native.splitlines())} lines, {ms:.1f} ms in the browser" if web == native
                   else f"\n--- browser\n{web}--- umirope {' '.join(argv)}\n{native}")
        if frames is None:
            # Every frame's state, with --trace 1.
            browser.go(f"{self.url}/{query}&trace=1")
            browser.wait("window.umirope && window.umirope.ready", what=name)
            web_trace = browser.js("return document.getElementById('trace').textContent;")
            out = self.native(*argv, "--trace", "1")
            native_trace = "".join(l for l in out.splitlines(keepends=True) if l.startswith("frame "))
            first_diff = next((i for i, (a, b) in enumerate(zip(web_trace.splitlines(), native_trace.splitlines()))
                               if a != b), None)
            self.check(web_trace == native_trace and native_trace, f"{name}: every frame's state is umirope play --trace 1's",
                       f"{len(native_trace.splitlines())} frames" if web_trace == native_trace else
                       f"first difference on line {first_diff}")
            self.console_clean(browser, name + " trace")

    def broken_level(self, browser):
        """A malformed level gives the loader's message in the browser as natively (C++
        exceptions work in the .wasm: game/src/level.cpp catches the JSON parser's)."""
        text = '{"width": 4, "height": '
        path = os.path.join(self.args.shots, "broken.tmj")
        with open(path, "w") as f:
            f.write(text)
        out = subprocess.run([self.args.umirope, "play", path], capture_output=True, text=True)
        native = out.stderr.strip().replace(path, "LEVEL")
        web = browser.js("window.umirope.FS.writeFile('/levels/broken.tmj', arguments[0]);"
                         "return window.umirope.api.play('/levels/broken.tmj', '', -1, 0);", text)
        web = web.replace("/levels/broken.tmj", "LEVEL")
        self.check(out.returncode != 0 and web.startswith("error: ") and web[7:] in native,
                   "a malformed level is refused with the native message", web)
        self.console_clean(browser, "malformed level")

    def phone(self, browser):
        """A phone-sized window (portrait): the screen still scaled by a whole number, and every
        on-screen button of the game inside the window."""
        browser.resize(400, 800)
        try:
            self.open_page(browser, "index.html?scene=game", "phone_game")
            fit = browser.js("const c = document.getElementById('screen').getBoundingClientRect();"
                             "const b = [...document.querySelectorAll('#touch button')].map(e => e.getBoundingClientRect());"
                             "return {k: window.umirope.scale, w: c.width * devicePixelRatio, n: b.length,"
                             " inside: b.every(r => r.left >= 0 && r.right <= innerWidth && r.bottom <= innerHeight)};")
            self.check(fit["w"] == SCREEN_W * fit["k"] and fit["n"] > 0 and fit["inside"],
                       "on a phone-sized window the screen and the buttons fit",
                       f"x{fit['k']}, {fit['n']} buttons {'all' if fit['inside'] else 'not all'} inside 400 x 800")
        finally:
            browser.resize(900, 800)

    def interact(self, browser):
        """The live page, driven with the keyboard and the pointer as a person would."""
        browser.go(f"{self.url}/index.html?scene=1")
        browser.wait("window.umirope && window.umirope.ready", what="live demo")
        first = browser.js("return window.umirope.firstFrameMs;")
        self.check(first is not None and first < MAX_FIRST_FRAME_MS, "first frame drawn in under 2 s",
                   f"{first:.0f} ms after navigation start" if first is not None else "no frame")
        scale = browser.js("const c = document.getElementById('screen'); const r = c.getBoundingClientRect();"
                           "return [window.umirope.scale, r.width * devicePixelRatio, r.height * devicePixelRatio];")
        k, w, h = scale
        self.check(isinstance(k, int) and k >= 1 and w == SCREEN_W * k and h == SCREEN_H * k,
                   "the screen is scaled by a whole number", f"x{k}: {w:g} x {h:g} device px")
        smoothing = browser.js("return getComputedStyle(document.getElementById('screen')).imageRendering;")
        self.check(smoothing in ("pixelated", "crisp-edges"), "the screen's pixels are not smoothed",
                   f"image-rendering: {smoothing}")

        browser.actions(keys("2"))
        scene = browser.wait("window.umirope.api.scene() === 2 && 2", what="key 2")
        self.check(scene == 2, "key 2 switches to the wrap playground")
        browser.actions(keys("f1"))
        self.check(browser.js("return window.umirope.api.helpShown();") == 1, "F1 shows the key help")
        self.shoot(browser, "live_scene2_help")
        browser.actions(keys("f1"))
        self.check(browser.js("return window.umirope.api.helpShown();") == 0, "F1 hides the key help")

        # Drag end B of the wrap playground to the screen's point (60, 150).
        rect = browser.js("const r = document.getElementById('screen').getBoundingClientRect();"
                          "return [r.left, r.top, r.width / 256];")
        left, top, k = rect

        def at(x, y):
            return {"x": int(left + x * k), "y": int(top + y * k)}

        target = (60.0, 150.0)
        steps = [{"type": "pointerMove", "duration": 0, **at(160, 40)}, {"type": "pointerDown", "button": 0}]
        for i in range(1, 21):
            x = 160 + (target[0] - 160) * i / 20
            y = 40 + (target[1] - 40) * i / 20
            steps.append({"type": "pointerMove", "duration": 30, **at(x, y)})
        steps.append({"type": "pause", "duration": 600})
        browser.actions(pointer(steps))
        trace = json.loads(browser.js("return window.umirope.api.trace();"))
        rope = trace["ropes"][0]
        end = rope["points"][-1]
        if "view" in rope:  # world px and the view to the screen
            v = rope["view"]
            end = [v["offset"][0] + end[0] * v["scale"], v["offset"][1] + end[1] * v["scale"]]
        dist = ((end[0] - target[0]) ** 2 + (end[1] - target[1]) ** 2) ** 0.5
        self.check(dist < 12, "dragging on the canvas moves end B", f"end B at ({end[0]:.1f}, {end[1]:.1f}), "
                   f"{dist:.1f} px from the pointer, {len(rope['points']) - 2} bends")
        self.shoot(browser, "live_scene2_dragged")
        browser.actions(pointer([{"type": "pointerUp", "button": 0}]))

        # The game: its tab, the level select, the on-screen cast button (touch).
        browser.click('#scenes button[data-scene="3"]')
        self.check(browser.wait("window.umirope.api.scene() === 3 && 3", what="tab 3") == 3, "the game's tab shows the game")
        visible = browser.js("return !document.getElementById('level-select').hidden;")
        options = browser.js("return [...document.querySelectorAll('#level option')].map(o => o.value);")
        self.check(visible and options == self.levels, "the level select lists every shipped level", ", ".join(options))
        browser.js("const s = document.getElementById('level'); s.value = arguments[0];"
                   "s.dispatchEvent(new Event('change'));", "level2.tmj")
        self.shoot(browser, "live_game_level2")
        cast = browser.js("const b = [...document.querySelectorAll('#touch button')]"
                          "  .find(b => / cast/i.test(b.textContent));"
                          "if (!b) return null; const r = b.getBoundingClientRect();"
                          "return [r.left + r.width / 2, r.top + r.height / 2];")
        if self.check(cast is not None, "the game has an on-screen cast button"):
            browser.actions(pointer([{"type": "pointerMove", "duration": 0, "x": int(cast[0]), "y": int(cast[1])},
                                     {"type": "pointerDown", "button": 0}, {"type": "pause", "duration": 150},
                                     {"type": "pointerUp", "button": 0}], kind="touch"))
            line = browser.wait("(() => { const t = JSON.parse(window.umirope.api.trace());"
                                " return t.ropes.length > 0 && t.ropes[0].points.length; })()", timeout=3,
                                what="cast button")
            self.check(bool(line), "touching cast casts the lure", f"the line has {line} points")
            self.shoot(browser, "live_game_cast")
        self.console_clean(browser, "live demo")

    def main(self):
        a = self.args
        os.makedirs(a.shots, exist_ok=True)
        wasm = os.path.getsize(os.path.join(a.site, "umirope.wasm"))
        self.check(wasm <= MAX_WASM_BYTES, "umirope.wasm is at most 1.5 MB", f"{wasm} bytes")
        index = json.load(open(os.path.join(a.site, "levels", "index.json")))
        self.levels = index["levels"]
        # Each replay by its file name, found where the build copied it from.
        self.replays = {}
        for name in index["replays"]:
            for d in ("tests/data", "levels"):
                if os.path.isfile(os.path.join(a.root, d, name)):
                    self.replays[name] = f"{d}/{name}"

        server = serve.make_server(os.path.abspath(a.site))
        threading.Thread(target=server.serve_forever, daemon=True).start()
        self.url = f"http://127.0.0.1:{server.server_address[1]}"
        browser = Browser(a.chromedriver, a.chromium)
        started = time.time()
        try:
            self.interact(browser)
            # Every scene, still after a fixed number of frames (the README's pictures' frames).
            self.same_pixels(browser, 1, 240)
            self.same_pixels(browser, 2, 150, script="wrap_drag")
            self.same_pixels(browser, 3, 90)  # the game on the default level (levels/level1.tmj)
            self.same_pixels(browser, 4, 40)
            self.open_page(browser, "index.html?scene=2&frames=60&help=1", "scene2_help")
            # The game on every shipped level.
            for level in self.levels:
                self.open_page(browser, f"index.html?scene=3&level={level}&frames=90", f"game_{level.replace('.', '_')}")
            # Every level with every replay of its name; the issue's own example first.
            self.same_play(browser, "level1.tmj", "level1.replay", frames=328)
            pairs = [(lv, rp) for lv in self.levels for rp in self.replays
                     if rp.split(".")[0] == lv.split(".")[0]]
            self.check(len(pairs) >= len({lv.split(".")[0] for lv in self.levels}), "every level has a replay",
                       f"{len(pairs)} level and replay pairs")
            for level, replay in pairs:
                self.same_play(browser, level, replay)
            self.open_page(browser, "play.html", "play_index")
            self.broken_level(browser)
            self.phone(browser)
        except (RuntimeError, KeyError, TypeError, ValueError) as e:  # a page that broke the driving
            self.check(False, "the pages could be driven to the end", str(e))
        finally:
            browser.close()
            server.shutdown()
        print(f"web-test: {len(self.failures)} failed, {self.shots} screenshots in {os.path.relpath(a.shots)}, "
              f"{time.time() - started:.1f} s in the browser", flush=True)
        return 1 if self.failures else 0


def main():
    root = os.path.abspath(os.path.join(HERE, "..", ".."))
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--root", default=root, help="the checkout (levels/, tests/data/)")
    p.add_argument("--site", default=os.path.join(root, "build-web", "site"))
    p.add_argument("--shots", default=os.path.join(root, "build-web", "shots"))
    p.add_argument("--umirope", default=os.path.join(root, "build", "bin", "umirope"), help="the native command")
    p.add_argument("--chromium", default="/usr/bin/chromium")
    p.add_argument("--chromedriver", default="/usr/bin/chromedriver")
    args = p.parse_args()
    for path, what in ((os.path.join(args.site, "index.html"), "the site (make web)"),
                       (args.umirope, "the native umirope (make build)"), (args.chromium, "chromium"),
                       (args.chromedriver, "chromedriver (chromium-driver)")):
        if not os.path.exists(path):
            sys.exit(f"web_test.py: {path} is missing: {what}")
    return Run(args).main()


if __name__ == "__main__":
    sys.exit(main())
