"""How fast a written HTML report opens in a browser (target for the police study: under 2 s, and the
page under 5 MB; issue 19).

Loads the page from disk in headless Chromium through ChromeDriver (no network: every host name is
unresolvable), ``--repeat`` times, and prints the page size and, per load, from the browser's own
Navigation Timing: the time to DOMContentLoaded, to the load event (every image decoded), and to the
``explorer-drawn`` mark the Pareto explorer's script sets when it has drawn; plus the wall time of the
WebDriver navigation seen from here. Prints the machine load (the figures are wall times).

    /work/venv/bin/python benchmarks/report_render.py results/police/report/report.html [--repeat 5]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.report.webdriver import CHROMIUM, DRIVER, chromedriver_session  # noqa: E402

TIMING = """
var nav = performance.getEntriesByType('navigation')[0];
var mark = performance.getEntriesByName('explorer-drawn')[0];
return {dcl: nav.domContentLoadedEventEnd, load: nav.loadEventEnd,
        explorer: mark ? mark.startTime : null, plots: document.querySelectorAll('#explorer svg').length};
"""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("html", type=Path)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    if CHROMIUM is None or DRIVER is None:
        print("needs chromium and chromedriver (Debian packages chromium, chromium-driver)", file=sys.stderr)
        return 2
    page = args.html.resolve()
    size_mb = page.stat().st_size / 1e6
    print(f"page: {page} ({size_mb:.2f} MB; target < 5 MB)")
    print(f"load average before: {' '.join(f'{v:.2f}' for v in os.getloadavg())} on {os.cpu_count()} CPUs")
    rows = []
    with tempfile.TemporaryDirectory() as tmp, chromedriver_session(Path(tmp)) as driver:
        for i in range(args.repeat):
            driver.s("POST", "/url", {"url": "about:blank"})
            t0 = time.perf_counter()
            driver.s("POST", "/url", {"url": page.as_uri()})   # returns after the load event
            wall = time.perf_counter() - t0
            t = driver.run(TIMING)
            rows.append((t["dcl"] / 1e3, t["load"] / 1e3, (t["explorer"] or float("nan")) / 1e3, wall))
            print(f"load {i + 1}: DOMContentLoaded {rows[-1][0]:.3f} s, load event {rows[-1][1]:.3f} s, "
                  f"explorer drawn {rows[-1][2]:.3f} s, navigation wall time {wall:.3f} s "
                  f"({t['plots']} explorer plots)")
    med = [statistics.median(r[k] for r in rows) for k in range(4)]
    print(f"median: DOMContentLoaded {med[0]:.3f} s, load event {med[1]:.3f} s, explorer drawn "
          f"{med[2]:.3f} s, navigation {med[3]:.3f} s (target < 2 s: {'met' if med[1] < 2 else 'MISSED'})")
    print(f"load average after: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
