#!/usr/bin/env python3
"""Serves a directory (default build-web/site) on 127.0.0.1 only: make web-serve.

    web/serve.py [DIR] [--port N]      (default port 8000; 0 picks a free one)

Browsers will not fetch .wasm from file: URLs, so the page needs a server; any static server
does (the site is plain files). This one sends .wasm as application/wasm (so that the browser
compiles it while it downloads), the levels and replays as text, and asks for no caching, so a
rebuilt page is always the one shown. web/test/web_test.py starts it the same way.
"""
import argparse
import functools
import http.server
import os
import sys

TYPES = {
    ".wasm": "application/wasm",
    ".js": "text/javascript",
    ".json": "application/json",
    ".tmj": "application/json",
    ".txt": "text/plain; charset=utf-8",
    ".replay": "text/plain; charset=utf-8",
}


class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, **TYPES}

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        super().end_headers()

    def log_message(self, fmt, *args):  # quiet unless asked
        if os.environ.get("UMIROPE_SERVE_LOG"):
            super().log_message(fmt, *args)


def make_server(directory, port=0):
    """An HTTP server for directory on 127.0.0.1:port (0: a free port); not yet serving."""
    handler = functools.partial(Handler, directory=directory)
    return http.server.ThreadingHTTPServer(("127.0.0.1", port), handler)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", nargs="?", default=os.path.join(here, "..", "build-web", "site"))
    parser.add_argument("--port", type=int, default=8000)
    args = parser.parse_args()
    if not os.path.isfile(os.path.join(args.dir, "index.html")):
        sys.exit(f"web/serve.py: {args.dir} has no index.html (run make web first)")
    server = make_server(os.path.abspath(args.dir), args.port)
    print(f"serving {os.path.abspath(args.dir)} on http://127.0.0.1:{server.server_address[1]}/ (Ctrl-C stops)",
          flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()
