"""The ``uncertainty`` step: how robust chosen designs are to the model's uncertain parameters.

The study's ``uncertain:`` section (:mod:`workflows.sensitivity.uncertain`) names data-file parameters
with a distribution each; this step draws one Latin-hypercube sample of them and simulates every chosen
design at every sample row, through the campaign store (cached, resumable, parallel; the parameter
values are part of each evaluation's inputs and key). It reports each output's distribution per design
and each design's change against the reference design **under the same parameter values** (paired;
:mod:`workflows.sensitivity.paired`), e.g. "the fuel optimum saves 20.6 % (5th-95th percentile
18.9-22.0 %)", with the unpaired spread for comparison.

Options: ``designs`` (default: ``baseline`` and every earlier ``optimise`` and ``select`` step; an entry
is ``baseline``, an earlier step whose summary entry has a ``design``, or ``{label: {variable: value}}``
with the variables left out at their baseline), ``reference`` (default
``baseline``), ``samples`` (default 20), ``seed`` (default 1), ``outputs`` (default: the study's
outputs), ``percentiles`` (default [5, 95]).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from simulators.atomic_file import write_text_atomically
from simulators.errors import InputError
from workflows.sensitivity.paired import UncertaintyResult
from workflows.sensitivity.uncertain import latin_hypercube
from workflows.sensitivity.uncertainty_options import UncertaintyOptions
from workflows.steps.base import Step, StepContext
from workflows.steps.results.codec import from_entry
from workflows.steps.results.uncertainty import UncertaintySummary


def chosen_designs(ctx: StepContext, names: tuple[str, ...], key: str,
                   literal: Mapping[str, Mapping[str, float]]) -> dict[str, dict[str, float]]:
    """label -> complete design of each chosen name (the baseline, a given design, or an earlier
    step's design)."""
    out = {}
    for name in names:
        if name in literal:
            out[name] = ctx.space.complete(literal[name])
            continue
        if name == "baseline":
            out[name] = ctx.space.as_dict(ctx.space.baseline)
            continue
        design = getattr(ctx.result(name), "design", None)
        if not isinstance(design, Mapping):
            raise InputError(ctx.study.file, key, f"a step that has run and found a design ({name})",
                             got=name)
        out[name] = ctx.space.as_dict(ctx.space.as_vector(design))
    return out


class UncertaintyStep(Step):
    """Chosen designs over a Latin-hypercube sample of the study's uncertain parameters."""

    kind = "uncertainty"
    #: the artifact's key includes it: bump when the result computed from the same inputs changes
    version = "1"
    #: the earlier steps whose designs are simulated (``baseline`` and given designs are not steps)
    upstream = ("designs",)
    options_model = UncertaintyOptions

    def upstream_steps(self) -> tuple[str, ...]:
        o: UncertaintyOptions = self.options
        return tuple(n for n in o.designs if n != "baseline" and n not in o.literal)

    def run(self, ctx: StepContext) -> UncertaintySummary:
        o: UncertaintyOptions = self.options
        params = tuple(getattr(ctx.study, "uncertain", ()) or ())
        if not params:
            raise InputError(ctx.study.file, "uncertain", f"the uncertain parameters that step {self.name} "
                             "samples (the study has no uncertain: section)")
        designs = chosen_designs(ctx, o.designs, f"pipeline.{self.name}.designs", o.literal)
        sample = latin_hypercube(params, o.samples, seed=o.seed)
        overrides = [{p.parameter: float(row[k]) for k, p in enumerate(params)} for row in sample]
        labels = tuple(designs)
        # sample-major: the designs of one parameter row run together (an adapter may rebuild its model
        # per parameter set)
        asked = [designs[label] for _ in range(o.samples) for label in labels]
        records = ctx.evaluate(asked, step=self.name, overrides=[o_ for o_ in overrides for _ in labels])
        outputs = o.outputs or tuple(n for n in ctx.study.output_senses if n != "feasible")
        values = np.array([[float(r.outputs.get(out, np.nan)) if r.status == "ok" else np.nan
                            for out in outputs] for r in records])
        values = values.reshape(o.samples, len(labels), len(outputs)).transpose(1, 0, 2)

        def compute() -> UncertaintyResult:
            return UncertaintyResult(labels, outputs, tuple(p.name for p in params), sample, values,
                                     o.reference, o.percentiles)

        extra = {"records": [r.key for r in records], "status": [r.status for r in records],
                 "designs": designs, "parameters": [p.as_dict() for p in params], "outputs": list(outputs),
                 "values": values}
        result, digest = ctx.cached(self, compute, extra=extra,
                                    reused="uncertainty results unchanged, reused")
        self._write_csv(ctx, result)
        counts = {"requested": len(records), "cached": sum(bool(r.extra.get("cached")) for r in records),
                  **{s: sum(r.status == s for r in records) for s in ("ok", "infeasible", "failed")}}
        entry = {"artifact_hash": digest, "parameters": [p.as_dict() for p in params],
                 "design_values": designs, "evaluations": counts, **result.as_dict()}
        return from_entry(UncertaintySummary, entry, path=f"steps.{self.name}")

    def _write_csv(self, ctx: StepContext, result: UncertaintyResult) -> None:
        import pandas as pd

        rows = [[label, i, *result.sample[i], *result.values[d, i]]
                for d, label in enumerate(result.labels) for i in range(result.sample.shape[0])]
        frame = pd.DataFrame(rows, columns=["design", "sample", *result.parameters, *result.outputs])
        write_text_atomically(ctx.artifact_dir(self.name) / "uncertainty.csv", frame.to_csv(index=False))
