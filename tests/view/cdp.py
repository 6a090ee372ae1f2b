#!/usr/bin/env python3
"""Drives headless Chromium through its DevTools protocol (over
--remote-debugging-pipe: JSON messages ending in NUL on fds 3 and 4, so the
standard library is enough) and runs steps on one page:

  wait:EXPR      until the JavaScript EXPR is truthy (fails at the timeout)
  trywait:EXPR   the same, going on at the timeout
  shot:FILE      a PNG screenshot of the page
  canvas:FILE    the PNG data URL that atcView.snapshot() returns, into FILE
  waitfile:PATH  until PATH exists (another process says it is done)
  waitgone:PID   until process PID has ended (a zombie counts as ended)
  touch:FILE     creates FILE (tells another process the browser is up)
  goto:FILE      until FILE holds an http:// URL that accepts connections,
                 then opens it (with --query appended): the browser is up
                 before the server is, so a short run is not half over by
                 the time the page joins
  eval:EXPR      prints the JSON value of EXPR on stdout

  cdp.py --chromium chromium --url http://127.0.0.1:8080/ --timeout 30 \
      wait:'window.atcView && atcView.report().frames > 0' shot:out/page.png eval:'atcView.report()'

Exit 0 when every step passed, 1 otherwise (the failing step on stderr).
The browser and its profile directory are removed whatever happens."""
import argparse
import base64
import select
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time


class Browser:
    def __init__(self, chromium, url, width, height):
        self.profile = tempfile.mkdtemp(prefix="atc-view-chromium.")
        # Opened while 3 and 4 are taken, so that dup2 onto them in the child
        # never overwrites the other pipe's end.
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        assert min(to_browser_r, from_browser_w) > 2
        args = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
                "--disable-extensions", "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--disable-dev-shm-usage", "--mute-audio", "--hide-scrollbars",
                f"--window-size={width},{height}", f"--user-data-dir={self.profile}", "--remote-debugging-pipe", url]

        def fds():  # the pipe ends on the fds chromium reads (3) and writes (4)
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=fds,
                                     stdout=subprocess.DEVNULL, stderr=open(os.path.join(self.profile, "stderr"), "w"))
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.session = None

    def call(self, method, params=None, session=True, timeout=20.0):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        os.write(self.to_browser, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            while b"\0" in self.buffer:
                raw, self.buffer = self.buffer.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self.next_id:
                    if "error" in reply:
                        raise RuntimeError(f"{method}: {reply['error']}")
                    return reply.get("result", {})
            if time.monotonic() > deadline:
                raise RuntimeError(f"{method}: no answer in {timeout} s")
            ready, _, _ = select.select([self.from_browser], [], [], 0.5)
            if ready:
                chunk = os.read(self.from_browser, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed its DevTools pipe (see its stderr)")
                self.buffer += chunk

    def attach(self):
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:
            pages = [t for t in self.call("Target.getTargets", session=False)["targetInfos"] if t["type"] == "page"]
            if pages:
                self.session = self.call("Target.attachToTarget", {"targetId": pages[0]["targetId"], "flatten": True},
                                         session=False)["sessionId"]
                return
            time.sleep(0.2)
        raise RuntimeError("chromium opened no page")

    def evaluate(self, expr, loading_ok=False):
        try:
            r = self.call("Runtime.evaluate", {"expression": expr, "returnByValue": True})
        except RuntimeError as e:
            # While the page loads there is no context to evaluate in yet.
            if loading_ok and "execution context" in str(e):
                return None
            raise
        if "exceptionDetails" in r:
            return None
        return r["result"].get("value")

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", {"format": "png"})["data"]
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))

    def close(self):
        try:
            self.call("Browser.close", session=False, timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


def ended(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] in ("Z", "X")
    except (FileNotFoundError, ProcessLookupError):  # gone (ESRCH: it went while being read)
        return True


def url_in(path):
    """The first http://ADDR:PORT/ in the file at `path`, or None."""
    try:
        with open(path) as f:
            m = re.search(r"http://[0-9.]+:[0-9]+/", f.read())
    except FileNotFoundError:
        return None
    return m.group(0) if m else None


def listening(url):
    """Whether the http://ADDR:PORT/ `url` accepts a TCP connection."""
    host, port = url[len("http://"):].rstrip("/").rsplit(":", 1)
    try:
        socket.create_connection((host, int(port)), timeout=1).close()
        return True
    except OSError:
        return False


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--chromium", default="chromium")
    p.add_argument("--url", required=True, help="the first page (about:blank to open one later with goto:)")
    p.add_argument("--query", default="", help="appended to the URL a goto: step finds")
    p.add_argument("--timeout", type=float, default=30.0, help="seconds each wait step may take")
    p.add_argument("--size", default="1280x800")
    p.add_argument("steps", nargs="+")
    a = p.parse_args()
    # A test that gives up sends SIGTERM: close the browser and its profile then too.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    width, height = (int(x) for x in a.size.split("x"))
    b = Browser(a.chromium, a.url, width, height)
    try:
        b.attach()
        for step in a.steps:
            kind, _, arg = step.partition(":")
            if kind in ("wait", "trywait", "waitfile", "waitgone"):
                deadline = time.monotonic() + a.timeout
                while True:
                    if kind == "waitfile":
                        done = os.path.exists(arg)
                    elif kind == "waitgone":
                        done = ended(int(arg))
                    else:
                        done = bool(b.evaluate(arg, loading_ok=True))
                    if done:
                        break
                    if time.monotonic() > deadline:
                        if kind == "trywait":
                            print(f"cdp: went on after {a.timeout} s without: {arg}", file=sys.stderr)
                            break
                        raise RuntimeError(f"{kind} timed out after {a.timeout} s: {arg}")
                    time.sleep(0.05)
            elif kind == "touch":
                open(arg, "a").close()
            elif kind == "goto":
                deadline = time.monotonic() + a.timeout
                # The URL is printed when the server starts, maybe before it listens.
                while not (url := url_in(arg)) or not listening(url):
                    if time.monotonic() > deadline:
                        raise RuntimeError(f"goto: no http:// URL that answers in {arg} after {a.timeout} s")
                    time.sleep(0.05)
                b.call("Page.navigate", {"url": url + a.query})
            elif kind == "shot":
                b.screenshot(arg)
            elif kind == "canvas":
                url = b.evaluate("atcView.snapshot()")
                if not url or not url.startswith("data:image/png;base64,"):
                    raise RuntimeError("the page kept no snapshot (atcView.snapshot() is empty)")
                with open(arg, "wb") as f:
                    f.write(base64.b64decode(url.split(",", 1)[1]))
            elif kind == "eval":
                print(json.dumps(b.evaluate(arg)))
                sys.stdout.flush()
            else:
                raise RuntimeError(f"unknown step '{step}' (wait, trywait, touch, goto, shot, canvas, waitfile, waitgone, eval)")
        return 0
    except Exception as e:
        print(f"cdp: {e}", file=sys.stderr)
        return 1
    finally:
        b.close()


if __name__ == "__main__":
    sys.exit(main())
