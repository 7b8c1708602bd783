"""House rule (DEVELOPERS.md): a test never skips silently, and an expected failure expects only the
failure it names. Checked on the test tree's syntax:

- every ``pytest.mark.xfail`` is ``strict=True`` (an unexpected pass fails) and names ``raises=`` (a
  fixture's failure, e.g. the thesis tables missing, or a ``KeyError`` of a broken model is then an
  error, not the expected miss: pytest counts any exception of setup or call as the xfail otherwise);
- ``pytest.skip``, ``pytest.importorskip``, ``pytest.mark.skip`` and ``pytest.mark.skipif`` appear
  only where listed here with the reason (an explicit switch or a platform the test cannot run on).
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SKIPPING = ("skip", "importorskip", "skipif")
#: "path" -> why a skip there is not a silent one (remove the entry with the skip)
ALLOWED_SKIPS: dict[str, str] = {
    "tests/report/test_report_browser.py": "only with ROTORSTUDY_NO_BROWSER=1, set by hand (README)",
    "tests/report/test_report_explorer_browser.py": "only with ROTORSTUDY_NO_BROWSER=1, set by hand",
    "tests/workflows/orphan_processes.py": "needs /proc: the orphan checks read it (Linux, as CI)",
}


def _pytest_attribute(node: ast.AST) -> str | None:
    """``skip`` of ``pytest.skip`` / ``pytest.mark.skip`` (the call's or decorator's last name)."""
    target = node.func if isinstance(node, ast.Call) else node
    if isinstance(target, ast.Attribute):
        root = target.value
        while isinstance(root, ast.Attribute):
            root = root.value
        if isinstance(root, ast.Name) and root.id == "pytest":
            return target.attr
    return None


def findings(root: Path = ROOT) -> list[str]:
    """``path:line what`` of every xfail without ``strict=True`` and ``raises=``, and every skip of a
    file not in :data:`ALLOWED_SKIPS`."""
    found = []
    for path in sorted((root / "tests").rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=rel)
        called = {id(node.func) for node in ast.walk(tree) if isinstance(node, ast.Call)}
        for node in ast.walk(tree):
            if id(node) in called:      # the call itself is examined, with its keywords
                continue
            name = _pytest_attribute(node)
            if name == "xfail" and isinstance(node, ast.Call):
                keywords = {k.arg: k.value for k in node.keywords}
                strict = keywords.get("strict")
                is_strict = isinstance(strict, ast.Constant) and strict.value is True
                if not is_strict or "raises" not in keywords:
                    found.append(f"{rel}:{node.lineno} xfail without strict=True and raises=")
            elif name == "xfail":
                found.append(f"{rel}:{node.lineno} xfail without strict=True and raises=")
            elif name in SKIPPING and rel not in ALLOWED_SKIPS:
                found.append(f"{rel}:{node.lineno} {name}")
    return sorted(set(found))


def test_no_silent_skip_and_every_xfail_strict_with_its_exception():
    assert findings() == []


def test_the_check_finds_a_loose_xfail_and_a_skip(tmp_path):
    (tmp_path / "tests").mkdir()
    (tmp_path / "tests" / "test_loose.py").write_text(
        "import pytest\n"
        "@pytest.mark.xfail(strict=True)\n"
        "def test_a():\n    assert False\n"
        "@pytest.mark.xfail(strict=True, raises=AssertionError)\n"
        "def test_b():\n    assert False\n"
        "@pytest.mark.xfail\n"
        "def test_c():\n    assert False\n"
        "def test_d():\n    pytest.importorskip('numba')\n"
        "@pytest.mark.skipif(True, reason='x')\n"
        "def test_e():\n    pass\n", encoding="utf-8")
    assert findings(tmp_path) == [
        "tests/test_loose.py:12 importorskip",
        "tests/test_loose.py:13 skipif",
        "tests/test_loose.py:2 xfail without strict=True and raises=",
        "tests/test_loose.py:8 xfail without strict=True and raises=",
    ]
