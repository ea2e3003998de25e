"""A small W3C WebDriver client over chromedriver's HTTP API (Python standard library only), and
the helpers the browser tests share: starting a program that prints its page's address, bounded
condition waits (never a sleep for ordering), headless Chromium on a free port.
"""

import base64
import json
import os
import re
import shutil
import subprocess
import tempfile
import threading
import time
import urllib.error
import urllib.request

CHROMIUM_CANDIDATES = ["/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"]
DRIVER_CANDIDATES = ["/usr/bin/chromedriver", "/usr/lib/chromium/chromedriver"]


def find_browser():
    """(chromium, chromedriver) paths, or None when either is missing."""
    browser = os.environ.get("RAPTEAM_CHROMIUM") or next(
        (p for p in CHROMIUM_CANDIDATES if os.path.exists(p)), None)
    driver = os.environ.get("RAPTEAM_CHROMEDRIVER") or shutil.which("chromedriver") or next(
        (p for p in DRIVER_CANDIDATES if os.path.exists(p)), None)
    if not browser or not driver:
        return None
    return browser, driver


def wait_for(condition, timeout, what):
    """Polls `condition` until it returns a true value (returned) or `timeout` seconds pass
    (AssertionError naming `what`). The pause between polls only spaces the checks."""
    deadline = time.monotonic() + timeout
    last_error = None
    while True:
        try:
            value = condition()
            if value:
                return value
        except Exception as e:  # noqa: BLE001 - a page still loading throws; keep polling
            last_error = e
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}"
                                 + (f" (last error: {last_error})" if last_error else ""))
        time.sleep(0.05)


class Program:
    """A child process whose stderr lines are collected; `address(pattern)` waits for the one
    that carries a page's URL."""

    def __init__(self, argv, cwd=None):
        self.proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     cwd=cwd, text=True)
        self.lines = []
        self.stdout = []
        self._lock = threading.Lock()
        threading.Thread(target=self._pump, args=(self.proc.stderr, self.lines), daemon=True).start()
        threading.Thread(target=self._pump, args=(self.proc.stdout, self.stdout), daemon=True).start()

    def _pump(self, stream, into):
        for line in stream:
            with self._lock:
                into.append(line)

    def address(self, pattern, timeout=30):
        regex = re.compile(pattern)

        def found():
            if self.proc.poll() is not None:
                raise AssertionError("the program exited early: " + "".join(self.lines[-20:]))
            with self._lock:
                for line in self.lines:
                    m = regex.search(line)
                    if m:
                        return m.group(0)
            return None

        return wait_for(found, timeout, f"a line matching {pattern}")

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


class Browser:
    """Headless Chromium through chromedriver, on a port chromedriver picks itself."""

    def __init__(self, browser, driver, width=1400, height=1000):
        self.profile = tempfile.mkdtemp(prefix="rapteam-chromium-")
        self.driver = subprocess.Popen([driver, "--port=0"], stdout=subprocess.PIPE,
                                       stderr=subprocess.DEVNULL, text=True)
        port = None
        deadline = time.monotonic() + 30
        while port is None:
            line = self.driver.stdout.readline()
            if not line and (self.driver.poll() is not None or time.monotonic() > deadline):
                raise AssertionError("chromedriver did not start")
            m = re.search(r"started successfully on port (\d+)", line)
            if m:
                port = int(m.group(1))
        threading.Thread(target=lambda: [None for _ in self.driver.stdout], daemon=True).start()
        self.base = f"http://127.0.0.1:{port}"
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {
                "binary": browser,
                "args": ["--headless=new", "--no-sandbox", "--disable-gpu",
                         "--disable-dev-shm-usage", f"--window-size={width},{height}",
                         f"--user-data-dir={self.profile}", "--no-first-run",
                         "--disable-background-networking", "--disable-extensions"],
            }}}}
        self.session = wait_for(lambda: self._call("POST", "/session", caps)["sessionId"], 60,
                                "a Chromium session")

    def _call(self, method, path, body=None, timeout=60):
        data = json.dumps(body).encode() if body is not None else None
        request = urllib.request.Request(self.base + path, data=data, method=method,
                                         headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(request, timeout=timeout) as response:
                return json.loads(response.read().decode())["value"]
        except urllib.error.HTTPError as e:
            raise RuntimeError(f"webdriver {method} {path}: {e.read().decode()[:500]}") from e

    def cmd(self, method, path, body=None):
        return self._call(method, f"/session/{self.session}{path}", body)

    def get(self, url):
        self.cmd("POST", "/url", {"url": url})

    def js(self, script, *args):
        return self.cmd("POST", "/execute/sync", {"script": script, "args": list(args)})

    def text(self, css):
        return self.js("const e = document.querySelector(arguments[0]); return e ? e.textContent : null;", css)

    def click(self, css):
        element = self.cmd("POST", "/element", {"using": "css selector", "value": css})
        element_id = next(iter(element.values()))
        self.cmd("POST", f"/element/{element_id}/click", {})

    def new_tab(self):
        return self.cmd("POST", "/window/new", {"type": "tab"})["handle"]

    def switch(self, handle):
        self.cmd("POST", "/window", {"handle": handle})

    def handle(self):
        return self.cmd("GET", "/window")

    def screenshot(self, path):
        png = base64.b64decode(self.cmd("GET", "/screenshot"))
        with open(path, "wb") as f:
            f.write(png)

    def quit(self):
        try:
            self.cmd("DELETE", "")
        except Exception:  # noqa: BLE001 - the browser may be gone already
            pass
        self.driver.terminate()
        try:
            self.driver.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.driver.kill()
        shutil.rmtree(self.profile, ignore_errors=True)
