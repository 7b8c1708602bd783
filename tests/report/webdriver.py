"""A minimal W3C WebDriver client over ChromeDriver's HTTP interface (plain ``urllib``): start
ChromeDriver, open a headless Chromium session with every host name unresolvable and the browser and
performance logs on, run the few commands the report's browser tests and benchmarks/report_render.py
need. Debian packages ``chromium`` and ``chromium-driver``."""

from __future__ import annotations

import contextlib
import json
import shutil
import socket
import subprocess
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")
DRIVER = shutil.which("chromedriver")
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--disable-extensions", "--window-size=1280,2000",
        "--host-resolver-rules=MAP * ~NOTFOUND"]


class WebDriver:
    """The few W3C WebDriver commands these tests need."""

    def __init__(self, port: int) -> None:
        self.base = f"http://127.0.0.1:{port}"
        caps = {"browserName": "chrome", "goog:chromeOptions": {"binary": CHROMIUM, "args": ARGS},
                "goog:loggingPrefs": {"browser": "ALL", "performance": "ALL"}}
        self.session = self.call("POST", "/session", {"capabilities": {"alwaysMatch": caps}})["sessionId"]

    def call(self, method: str, path: str, body: dict | None = None):
        data = json.dumps(body).encode() if body is not None else None
        request = urllib.request.Request(self.base + path, data=data, method=method,
                                         headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(request, timeout=120) as response:
            return json.loads(response.read())["value"]

    def s(self, method: str, path: str, body: dict | None = None):
        return self.call(method, f"/session/{self.session}{path}", body)

    def run(self, script: str, *args):
        return self.s("POST", "/execute/sync", {"script": script, "args": list(args)})

    def element(self, css: str) -> dict:
        return self.s("POST", "/element", {"using": "css selector", "value": css})

    def hover(self, element: dict) -> None:
        self.s("POST", "/actions", {"actions": [{"type": "pointer", "id": "mouse", "actions": [
            {"type": "pointerMove", "duration": 0, "origin": element, "x": 0, "y": 0}]}]})

    def log(self, kind: str) -> list[dict]:
        return self.s("POST", "/se/log", {"type": kind})

    def quit(self) -> None:
        self.s("DELETE", "")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def chromedriver_session(log_dir: Path) -> Iterator[WebDriver]:
    """ChromeDriver started on a free port (log in ``log_dir``) with one browser session; both are
    ended on exit. Requires :data:`CHROMIUM` and :data:`DRIVER`."""
    port = _free_port()
    proc = subprocess.Popen([DRIVER, f"--port={port}", f"--log-path={Path(log_dir) / 'chromedriver.log'}"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 30
        while True:
            try:
                urllib.request.urlopen(f"http://127.0.0.1:{port}/status", timeout=2).read()
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.2)
        driver = WebDriver(port)
        try:
            yield driver
        finally:
            driver.quit()
    finally:
        proc.terminate()
        proc.wait(timeout=10)
