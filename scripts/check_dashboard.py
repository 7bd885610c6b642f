#!/usr/bin/env python3
"""Opens a page (the workflow's report/index.html) in headless Chromium and fails on any console
error: an uncaught exception, console.error, a resource that failed to load (a picture the page
names but that is not there), or a picture that did not decode. Writes a screenshot of the whole
page.

  scripts/check_dashboard.py out/workflow/report/index.html --screenshot index.png

Talks to the browser over the DevTools protocol on a pipe (--remote-debugging-pipe: JSON
messages ending in NUL on file descriptors 3 and 4), so it needs nothing beyond Debian's
chromium and Python. Exit codes: 0 no error (the screenshot written), 1 errors (each printed),
2 the browser could not be run.
"""
import argparse
import base64
import json
import os
import select
import shutil
import subprocess
import sys
import tempfile
import time


class Browser:
    def __init__(self, binary, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        # The browser reads commands on its fd 3 and answers on its fd 4.
        def fds():
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        self.proc = subprocess.Popen(
            [binary, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--disable-extensions", "--remote-debugging-pipe", f"--user-data-dir={profile}",
             "--hide-scrollbars", "about:blank"],
            preexec_fn=fds, pass_fds=(3, 4),  # kept open: the closing of fds follows preexec_fn
            stdout=subprocess.DEVNULL, stderr=None if os.environ.get("CHECK_DASHBOARD_DEBUG") else subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buf, self.next_id, self.events = b"", 0, []

    def send(self, method, params=None, session=None, timeout=30):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.to_browser, json.dumps(msg).encode() + b"\0")
        while True:
            m = self.read(timeout)
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error'].get('message')}")
                return m.get("result", {})
            self.events.append(m)

    def read(self, timeout):
        deadline = time.monotonic() + timeout
        while b"\0" not in self.buf:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.from_browser], [], [], left)[0]:
                raise TimeoutError("the browser did not answer")
            chunk = os.read(self.from_browser, 1 << 16)
            if not chunk:
                raise RuntimeError("the browser closed its pipe")
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def wait_event(self, method, timeout):
        deadline = time.monotonic() + timeout
        while True:
            for e in self.events:
                if e.get("method") == method:
                    return e
            self.events.append(self.read(max(deadline - time.monotonic(), 0.01)))

    def drain(self, seconds):
        """Collects the events of the next `seconds` (messages logged after the load)."""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            try:
                self.events.append(self.read(max(deadline - time.monotonic(), 0.01)))
            except TimeoutError:
                break

    def close(self):
        try:
            self.send("Browser.close", timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def errors_of(events):
    out = []
    for e in events:
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            out.append("uncaught: " + d.get("exception", {}).get("description", d.get("text", "")))
        elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            out.append("console." + p["type"] + ": " +
                       " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
        elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            entry = p["entry"]
            out.append(f"{entry.get('source', 'log')}: {entry.get('text', '')} {entry.get('url', '')}".strip())
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("page", help="the HTML file to open")
    ap.add_argument("--screenshot", help="PNG of the whole page to write (default: beside the page)")
    ap.add_argument("--browser", default=os.environ.get("CHROMIUM", "chromium"))
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--max-height", type=int, default=16000, help="screenshot height cap, px")
    ap.add_argument("--timeout", type=float, default=60)
    a = ap.parse_args()
    if not os.path.isfile(a.page):
        print(f"check_dashboard: no page {a.page}", file=sys.stderr)
        return 2
    binary = shutil.which(a.browser)
    if not binary:
        print(f"check_dashboard: no {a.browser} on PATH (apt install chromium)", file=sys.stderr)
        return 2
    shot = a.screenshot or os.path.splitext(a.page)[0] + ".png"
    url = "file://" + os.path.abspath(a.page)
    with tempfile.TemporaryDirectory(prefix="hsm-chromium-") as profile:
        b = Browser(binary, profile)
        try:
            target = b.send("Target.createTarget", {"url": "about:blank"})["targetId"]
            s = b.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
            for domain in ("Runtime", "Log", "Page"):
                b.send(domain + ".enable", session=s)
            b.send("Emulation.setDeviceMetricsOverride",
                   {"width": a.width, "height": 900, "deviceScaleFactor": 1, "mobile": False},
                   session=s)
            nav = b.send("Page.navigate", {"url": url}, session=s)
            if nav.get("errorText"):
                print(f"check_dashboard: {url}: {nav['errorText']}", file=sys.stderr)
                return 1
            b.wait_event("Page.loadEventFired", a.timeout)
            b.drain(0.5)
            broken = b.send("Runtime.evaluate", {
                "expression": "Array.from(document.images).filter(i => !i.complete || "
                              "i.naturalWidth === 0).map(i => i.getAttribute('src'))",
                "returnByValue": True}, session=s)["result"].get("value", [])
            metrics = b.send("Page.getLayoutMetrics", session=s)
            size = metrics.get("cssContentSize") or metrics["contentSize"]
            png = b.send("Page.captureScreenshot", {
                "format": "png", "captureBeyondViewport": True,
                "clip": {"x": 0, "y": 0, "width": a.width, "height": min(size["height"], a.max_height),
                         "scale": 1}}, session=s, timeout=a.timeout)
        except (RuntimeError, TimeoutError, KeyError) as e:
            print(f"check_dashboard: {a.browser}: {e}", file=sys.stderr)
            return 2
        finally:
            b.close()
    errors = errors_of(b.events) + [f"picture not shown: {src}" for src in broken]
    with open(shot + ".tmp", "wb") as f:
        f.write(base64.b64decode(png["data"]))
    os.replace(shot + ".tmp", shot)
    for e in errors:
        print(f"check_dashboard: {a.page}: {e}")
    print(f"check_dashboard: {a.page}: {len(errors)} console errors, {int(size['height'])} px "
          f"tall; screenshot {shot}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
