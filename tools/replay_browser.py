#!/usr/bin/env python3
"""Headless Chromium for `gnp replay` pages: screenshots and load-time measurements.

  replay_browser.py screenshot PAGE.html OUT.png [--step K] [--episode E]
  replay_browser.py measure PAGE.html [--repeat N]

Uses Debian's chromium and chromium-driver with python3-selenium (scripts/deps.sh test). The
browser runs headless with a fresh profile and with its own background networking off, so the
only thing it loads is the page. `measure` prints the page size and, per load, the time from the
start of navigation until the page was ready and until playback drew its first frame
(window.gnpReplay.readyAt and playingAt, milliseconds), then their medians.
"""

import argparse
import json
import os
import pathlib
import shutil
import statistics
import sys
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
# As root Chromium needs --no-sandbox; the rest keep it from reaching for the network on its own.
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    "--disable-default-apps",
    "--hide-scrollbars",
    "--force-device-scale-factor=1",
]


class Browser:
    """A headless Chromium with a fresh profile, logging the DevTools network events."""

    def __init__(self, width=1440, height=1000):
        self.profile = tempfile.mkdtemp(prefix="gnp-replay-chromium.")
        options = Options()
        options.binary_location = CHROMIUM
        for flag in FLAGS:
            options.add_argument(flag)
        options.add_argument("--user-data-dir=" + self.profile)
        options.add_argument("--window-size=%d,%d" % (width, height))
        options.set_capability("goog:loggingPrefs", {"performance": "ALL"})
        self.driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
        self.driver.set_page_load_timeout(30)
        # Any load the page attempts against its Content-Security-Policy is recorded here.
        self.driver.execute_cdp_cmd(
            "Page.addScriptToEvaluateOnNewDocument",
            {"source": "window.__gnpBlocked = [];"
                       "document.addEventListener('securitypolicyviolation',"
                       " e => window.__gnpBlocked.push(e.blockedURI || e.violatedDirective));"})

    def open(self, page, fragment="paused"):
        url = pathlib.Path(page).resolve().as_uri() + ("#" + fragment if fragment else "")
        # What the browser loaded before (its own start page) is not the page's doing.
        self.requests()
        self.driver.get(url)
        self.wait_for("window.gnpReplay !== undefined")
        return url

    def wait_for(self, condition, timeout_s=20.0):
        end = time.monotonic() + timeout_s
        while time.monotonic() < end:
            if self.driver.execute_script("return " + condition + ";"):
                return
            time.sleep(0.01)
        raise TimeoutError("page never reached: " + condition)

    def requests(self):
        """The URLs of every request the browser sent since the last call (DevTools log)."""
        urls = []
        for entry in self.driver.get_log("performance"):
            message = json.loads(entry["message"])["message"]
            if message.get("method") == "Network.requestWillBeSent":
                urls.append(message["params"]["request"]["url"])
        return urls

    def close(self):
        try:
            self.driver.quit()
        finally:
            shutil.rmtree(self.profile, ignore_errors=True)


def screenshot(args):
    b = Browser(width=args.width, height=1000)
    try:
        fragment = "paused&step=%d&episode=%d" % (args.step, args.episode)
        b.open(args.page, fragment)
        b.wait_for("document.body.dataset.step == %d" % args.step)
        height = b.driver.execute_script("return document.documentElement.scrollHeight;")
        b.driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                                 {"width": args.width, "height": height, "deviceScaleFactor": 1,
                                  "mobile": False})
        b.driver.save_screenshot(args.out)
    finally:
        b.close()
    print("screenshot of step %d written to %s" % (args.step, args.out))


def measure(args):
    size = os.path.getsize(args.page)
    print("page %s: %d bytes (%.2f MB)" % (args.page, size, size / 1e6))
    b = Browser()
    ready, playing, wall = [], [], []
    try:
        for _ in range(args.repeat):
            b.driver.get("about:blank")
            start = time.monotonic()
            b.open(args.page, fragment="")
            b.wait_for("window.gnpReplay.playingAt !== null")
            wall.append(1000 * (time.monotonic() - start))
            r, p = b.driver.execute_script(
                "return [window.gnpReplay.readyAt, window.gnpReplay.playingAt];")
            ready.append(r)
            playing.append(p)
            print("  ready %.0f ms, playing %.0f ms after navigation start (%.0f ms seen by the "
                  "driver)" % (r, p, wall[-1]))
    finally:
        b.close()
    print("median over %d loads: ready %.0f ms, playing %.0f ms (driver: %.0f ms)"
          % (args.repeat, statistics.median(ready), statistics.median(playing),
             statistics.median(wall)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    s = sub.add_parser("screenshot", help="a PNG of the page at one step")
    s.add_argument("page")
    s.add_argument("out")
    s.add_argument("--step", type=int, default=0)
    s.add_argument("--episode", type=int, default=0)
    s.add_argument("--width", type=int, default=1440)
    s.set_defaults(run=screenshot)
    m = sub.add_parser("measure", help="page size and time until playback starts")
    m.add_argument("page")
    m.add_argument("--repeat", type=int, default=5)
    m.set_defaults(run=measure)
    args = parser.parse_args()
    args.run(args)


if __name__ == "__main__":
    sys.exit(main())
