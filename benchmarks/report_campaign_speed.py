"""The report of a real campaign, figures drawn here against on two workers (issue 16).

Writes the report of ``--results`` (a campaign with its ``summary.json``, e.g. a police run) twice into
a temporary folder: figures drawn in this process one after the other, then drawn on a 2-worker loky
pool (``workflows.figure_render.deferred``, as the ``report`` step does on the study's workers); prints
wall and CPU seconds of each (this process; workers' CPU separately), whether every PNG is the same to
the byte, and the load average (2 shared cores: read the CPU seconds and the ratio).

    python benchmarks/report_campaign_speed.py studies/police.yaml --results DIR [--jobs 2]
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from workflows.evaluator import Evaluator  # noqa: E402
from workflows.report.build import make_report  # noqa: E402


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _one(study: str, results: str, out: Path, runner) -> tuple[float, float, dict[str, bytes]]:
    wall, cpu = time.perf_counter(), time.process_time()
    _data, files, _elapsed = make_report(study, results, out, runner=runner)
    pngs = {p.name: p.read_bytes() for p in sorted((out / "figures").glob("*.png"))}
    return time.perf_counter() - wall, time.process_time() - cpu, pngs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study")
    parser.add_argument("--results", required=True)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    with tempfile.TemporaryDirectory() as tmp:
        w1, c1, png1 = _one(args.study, args.results, Path(tmp) / "here", None)
        print(f"figures here:        {w1:6.1f} s wall, {c1:6.1f} s CPU, {len(png1)} figures")
        evaluator = Evaluator(None, jobs=args.jobs)
        try:
            evaluator.map(abs, [1, 2, 3])  # workers started before the clock
            before = _children_cpu()
            w2, c2, png2 = _one(args.study, args.results, Path(tmp) / "pool", evaluator.map)
        finally:
            evaluator.close()
        print(f"figures on {args.jobs} workers: {w2:6.1f} s wall, {c2:6.1f} s CPU here "
              f"(+ workers, counted when they end: {_children_cpu() - before:.1f} s)")
        print(f"wall ratio {w1 / w2:.2f}x; PNGs identical: {png1 == png2}")
    print(f"load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
