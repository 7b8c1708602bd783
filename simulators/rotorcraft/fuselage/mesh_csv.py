"""Read a user's fuselage panel mesh from a CSV file: one planar quadrilateral per row.

Format (``rotorstudy-panels-1``): optional ``#`` comment lines, then a header row
``x1_m,y1_m,z1_m,x2_m,y2_m,z2_m,x3_m,y3_m,z3_m,x4_m,y4_m,z4_m`` and one row per panel with its four
corners, counter-clockwise seen from outside the body (a triangle repeats its third corner as the
fourth). Geometry axes: x aft from the nose, y starboard, z up, metres (``# scale_to_m: F`` in the
comments multiplies every coordinate, e.g. 0.0254 for inches). The mesh must be closed (each edge shared
by exactly two panels running opposite ways), outward-oriented and free of zero-area panels; anything
else raises :class:`simulators.errors.InputError` naming the file and the key.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from simulators.errors import InputError
from simulators.regular_file import NotARegularFile, read_regular_bytes
from simulators.rotorcraft.fuselage.mesh import PanelMesh, check_mesh

COLUMNS = [f"{axis}{k}_m" for k in range(1, 5) for axis in "xyz"]
#: the largest panel file read: 6000 panels (``config.MAX_PANELS``) of 12 numbers take about 1.3 MB
MAX_CSV_BYTES = 16 * 2**20


def write_panel_csv(mesh: PanelMesh, path: str | Path, comment: str = "") -> Path:
    """Write a mesh in the format read by :func:`read_panel_csv`."""
    path = Path(path)
    lines = ["# format: rotorstudy-panels-1"] + ([f"# {comment}"] if comment else []) + [",".join(COLUMNS)]
    rows = mesh.corners_m.reshape(-1, 12)
    lines += [",".join(f"{v:.10g}" for v in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def read_panel_csv(path: str | Path, key: str = "fuselage_geometry.mesh_file") -> PanelMesh:
    """The checked panel mesh of a CSV file (``key`` names the aircraft-file key in error messages)."""
    path = Path(path)
    scale = 1.0
    rows: list[list[float]] = []
    header_seen = False
    for number, line in enumerate(_text(path, key).splitlines(), start=1):
        text = line.strip()
        if not text:
            continue
        if text.startswith("#"):
            if text[1:].strip().startswith("scale_to_m:"):
                scale = _number(text.split(":", 1)[1], path, f"line {number}: scale_to_m")
            continue
        cells = [c.strip() for c in text.split(",")]
        if not header_seen:
            if cells != COLUMNS:
                raise InputError(path, f"line {number}: header", ",".join(COLUMNS), got=text)
            header_seen = True
            continue
        if len(cells) != 12:
            raise InputError(path, f"line {number}", "12 numbers (four corners x, y, z)", got=len(cells))
        rows.append([_number(c, path, f"line {number}") for c in cells])
    if not rows:
        raise InputError(path, key, "at least 4 panel rows after the header", got=0)
    mesh = PanelMesh(np.asarray(rows, dtype=float).reshape(-1, 4, 3) * scale)
    return check_mesh(mesh, path, key)


def _text(path: Path, key: str) -> str:
    """The file's UTF-8 text, at most :data:`MAX_CSV_BYTES`; a FIFO, device or folder is never read
    (:func:`simulators.regular_file.read_regular_bytes`), a non-UTF-8 byte is one line (was a
    ``UnicodeDecodeError`` traceback; hostile10)."""
    try:
        data = read_regular_bytes(path, MAX_CSV_BYTES)
    except NotARegularFile as error:
        raise InputError(path, key, "a CSV panel file", got=str(error)) from None
    except OSError as error:
        raise InputError(path, key, "an existing CSV panel file", got=error.strerror or str(path)) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise InputError(path, key, "a CSV panel file of UTF-8 text",
                         got=f"a non-UTF-8 byte at offset {error.start}") from None


def _number(text: str, path: Path, key: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InputError(path, key, "a number", got=text.strip()) from None
    if not np.isfinite(value):
        raise InputError(path, key, "a finite number", got=text.strip())
    return value
