"""``study run STUDY.yaml [--jobs N [--allow-oversubscribe]] [--backend loky|dask://HOST:PORT]
[--samples N] [--until STEP] [--results DIR]``: run the pipeline (up to and including ``STEP``); what the
campaign store already has is not simulated again. ``--jobs`` is at most the CPU count unless
``--allow-oversubscribe``; the results folder must be writable (checked before anything runs)."""

from __future__ import annotations

import argparse
import json

from simulators.errors import InputError
from workflows.cli_options import (
    add_results_argument,
    add_study_argument,
    jobs_option,
    load,
    positive_float,
    positive_int,
    writable_results_dir,
)
from workflows.model_switches import add_model_switches, apply_model_switches


def register(sub: argparse._SubParsersAction) -> None:
    parser = sub.add_parser("run", help="run the study's pipeline (resumes: stored evaluations are reused)")
    add_study_argument(parser)
    parser.add_argument(
        "--jobs", default="2", metavar="N", help="worker processes (default 2; at most the CPU count)"
    )
    parser.add_argument("--allow-oversubscribe", action="store_true", help="allow --jobs above the CPU count")
    parser.add_argument(
        "--backend",
        default=None,
        metavar="loky|dask://HOST:PORT",
        help="local process pool (default) or a dask.distributed scheduler",
    )
    parser.add_argument("--samples", default=None, metavar="N", help="override the samples of every doe step")
    parser.add_argument(
        "--timeout",
        default=None,
        metavar="SECONDS",
        help="per-evaluation timeout; an evaluation past it is stored as failed",
    )
    parser.add_argument("--retry-failed", action="store_true", help="evaluate failed designs again")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument(
        "--until", default=None, metavar="STEP", help="stop after this pipeline step (e.g. the doe)"
    )
    parser.add_argument("--json", action="store_true", help="print summary.json's content on stdout")
    add_results_argument(parser)
    add_model_switches(parser)
    parser.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from workflows.backend_address import parse_backend
    from workflows.pipeline import RunOptions, run_pipeline, with_samples

    jobs = jobs_option(args.jobs, args.allow_oversubscribe)
    backend = parse_backend(args.backend)
    samples = positive_int(args.samples, "--samples") if args.samples is not None else None
    timeout_s = positive_float(args.timeout, "--timeout")
    study = with_samples(apply_model_switches(load(args), args), samples)
    folder = writable_results_dir(args, study)
    steps = [spec.name for spec in study.pipeline]
    if args.until is not None and args.until not in steps:
        expected = f"a step of the pipeline ({', '.join(steps)})"
        raise InputError(study.file, "--until", expected, got=args.until)
    options = RunOptions(
        jobs=jobs,
        backend=backend,
        timeout_s=timeout_s,
        retry_failed=args.retry_failed,
        progress=False if args.no_progress else None,
        until=args.until,
    )
    summary = run_pipeline(study, folder, options)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        total = summary.get("campaign", {}).get("total", {})
        print(
            f"{study.name}: done; campaign {folder}: {total.get('ok', 0)} ok, {total.get('infeasible', 0)} "
            f"infeasible, {total.get('failed', 0)} failed, {total.get('pending', 0)} pending; "
            f"summary: {folder / 'summary.json'}"
        )
    return 0
