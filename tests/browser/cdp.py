"""A small driver for Debian's headless Chromium over the DevTools protocol.

No npm, no websocket library: Chromium is started with --remote-debugging-pipe,
which speaks the protocol as NUL-terminated JSON messages on file descriptors 3
(commands to the browser) and 4 (replies and events). Used by the browser tests
of the report and the episode viewer; a test that cannot find Chromium exits 77
(CTest's SKIP_RETURN_CODE) through `skip_without_chromium()`.

    with Browser() as b:
        page = b.new_page()
        page.goto("file:///tmp/x.html")
        assert page.eval("document.title") == "x"
        page.screenshot("/tmp/x.png")
        assert not page.errors, page.errors
"""
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-default-apps", "--mute-audio", "--hide-scrollbars",
    "--remote-debugging-pipe",
]


def find_chromium():
    if os.access("/usr/lib/chromium/chromium", os.X_OK):  # the binary itself, not the launcher script
        return "/usr/lib/chromium/chromium"
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def skip_without_chromium():
    if find_chromium() is None:
        print("SKIP: no chromium on PATH (Debian package 'chromium')")
        sys.exit(77)


class CdpError(RuntimeError):
    pass


class Browser:
    def __init__(self, width=1280, height=800, timeout_s=30.0):
        exe = find_chromium()
        if exe is None:
            raise CdpError("chromium not found (install the Debian package 'chromium')")
        self.timeout_s = timeout_s
        self.profile = tempfile.mkdtemp(prefix="efsim-chromium-")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()
        # The child must see the pipe ends as fds 3 and 4 exactly.
        def child_fds():
            # Pipes are close-on-exec; dup2 onto another number clears that, but
            # dup2(3, 3) would not, so go through a spare descriptor first.
            r, w = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(r, 3)
            os.dup2(w, 4)
        args = [exe, *FLAGS, f"--user-data-dir={self.profile}", f"--window-size={width},{height}",
                "about:blank"]
        self.proc = subprocess.Popen(args, preexec_fn=child_fds, close_fds=False,
                                     stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                     stderr=None if os.environ.get("EFSIM_CDP_DEBUG") else subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buf = b""
        self._next_id = 0
        self._events = []

    # --- protocol ---------------------------------------------------------
    def _send(self, method, params=None, session=None):
        self._next_id += 1
        msg = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self._to_browser, json.dumps(msg).encode() + b"\0")
        return self._next_id

    def _read_message(self, deadline):
        while b"\0" not in self._buf:
            if time.monotonic() > deadline:
                raise CdpError("timed out waiting for Chromium")
            chunk = os.read(self._from_browser, 1 << 16)
            if not chunk:
                raise CdpError("Chromium closed the DevTools pipe")
            self._buf += chunk
        raw, self._buf = self._buf.split(b"\0", 1)
        return json.loads(raw)

    def call(self, method, params=None, session=None):
        want = self._send(method, params, session)
        deadline = time.monotonic() + self.timeout_s
        while True:
            msg = self._read_message(deadline)
            if msg.get("id") == want:
                if "error" in msg:
                    raise CdpError(f"{method}: {msg['error'].get('message')}")
                return msg.get("result", {})
            self._events.append(msg)

    def wait_event(self, method, session=None, timeout_s=None):
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        for i, ev in enumerate(self._events):
            if ev.get("method") == method and (session is None or ev.get("sessionId") == session):
                return self._events.pop(i)
        while True:
            msg = self._read_message(deadline)
            if msg.get("method") == method and (session is None or msg.get("sessionId") == session):
                return msg
            self._events.append(msg)

    def drain(self, session):
        """Events received so far for one page session (removed from the queue)."""
        mine = [e for e in self._events if e.get("sessionId") == session]
        self._events = [e for e in self._events if e.get("sessionId") != session]
        return mine

    def new_page(self):
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        return Page(self, session)

    def close(self):
        try:
            self._send("Browser.close")
            self.proc.wait(timeout=10)
        except Exception:
            self.proc.kill()
            self.proc.wait()
        for fd in (self._to_browser, self._from_browser):
            try:
                os.close(fd)
            except OSError:
                pass
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class Page:
    """One tab. `errors` collects console errors, uncaught exceptions and failed
    requests (collected by `goto`, `eval` and `settle`)."""

    def __init__(self, browser, session):
        self.b = browser
        self.session = session
        self.errors = []
        self.requests = 0
        for domain in ("Page", "Runtime", "Network", "Log"):
            self.call(f"{domain}.enable")

    def call(self, method, params=None):
        return self.b.call(method, params, self.session)

    def _collect(self):
        for ev in self.b.drain(self.session):
            m, p = ev.get("method"), ev.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                self.errors.append("console: " + " ".join(str(a.get("value", a.get("description", "")))
                                                           for a in p.get("args", [])))
            elif m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                self.errors.append("exception: " + str(d.get("exception", {}).get("description", d.get("text"))))
            elif m == "Network.loadingFailed":
                self.errors.append(f"request failed: {p.get('errorText')} ({p.get('type')})")
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                self.errors.append("log: " + p["entry"].get("text", ""))
            elif m == "Network.requestWillBeSent":
                self.requests += 1

    def goto(self, url):
        self.call("Page.navigate", {"url": url})
        self.b.wait_event("Page.loadEventFired", self.session)
        self.settle()

    def settle(self, seconds=0.2):
        """Let timers and media run briefly, then collect what was logged."""
        self.eval(f"new Promise(r => setTimeout(r, {int(seconds * 1000)}))", await_promise=True)

    def eval(self, expression, await_promise=False):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                           "awaitPromise": await_promise})
        self._collect()
        if "exceptionDetails" in r:
            d = r["exceptionDetails"]
            raise CdpError("evaluate: " + str(d.get("exception", {}).get("description", d.get("text"))))
        return r.get("result", {}).get("value")

    def click(self, selector):
        """A real mouse click at the centre of the first element matching selector."""
        box = self.eval(f"(() => {{ const e = document.querySelector({json.dumps(selector)});"
                        " if (!e) return null; e.scrollIntoView({block: 'center'});"
                        " const r = e.getBoundingClientRect();"
                        " return [r.left + r.width / 2, r.top + r.height / 2]; })()")
        if box is None:
            raise CdpError(f"click: no element matches {selector}")
        self.click_at(*box)

    def click_at(self, x, y):
        for kind in ("mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left",
                                                   "clickCount": 1})
        self._collect()

    def key(self, key, code=None):
        for kind in ("keyDown", "keyUp"):
            self.call("Input.dispatchKeyEvent", {"type": kind, "key": key, "code": code or key})
        self._collect()

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", {"format": "png"})["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))
        return path
