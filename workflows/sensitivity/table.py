"""Sensitivity results as rows of a flat table (one row per output and variable), for CSV export."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from simulators.atomic_file import write_text_atomically
from workflows.sensitivity.morris import MorrisResult
from workflows.sensitivity.sobol import SobolResult


def indices_frame(result: SobolResult | MorrisResult) -> pd.DataFrame:
    """Columns ``output, variable`` then S1, S1_conf, ST, ST_conf (Sobol') or mu, mu_star,
    mu_star_conf, sigma (Morris)."""
    fields = (("S1", "S1_conf", "ST", "ST_conf") if isinstance(result, SobolResult)
              else ("mu", "mu_star", "mu_star_conf", "sigma"))
    rows = [
        [out, name, *(float(getattr(result, f)[i, j]) for f in fields)]
        for i, out in enumerate(result.outputs)
        for j, name in enumerate(result.names)
    ]
    return pd.DataFrame(rows, columns=["output", "variable", *fields])


def write_indices_csv(result: SobolResult | MorrisResult, path: Path) -> Path:
    """Write :func:`indices_frame` to ``path`` (CSV, full precision)."""
    return write_text_atomically(path, indices_frame(result).to_csv(index=False))
