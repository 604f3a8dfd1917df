"""The committed type stubs (python/mslv/_core.pyi) describe the compiled module as built:
regenerated with pybind11-stubgen they must come out the same. After changing bindings/,
run scripts/update-stubs.sh."""

from __future__ import annotations

import subprocess
import sys

from conftest import REPO


def test_committed_stubs_match_the_bindings(tmp_path):
    subprocess.run([sys.executable, "-m", "pybind11_stubgen", "mslv._core", "-o", str(tmp_path)],
                   check=True, capture_output=True, text=True)
    generated = (tmp_path / "mslv" / "_core.pyi").read_text()
    committed = (REPO / "python" / "mslv" / "_core.pyi").read_text()
    assert "class IntegratorSettings" in generated
    assert generated == committed, "python/mslv/_core.pyi is stale: run scripts/update-stubs.sh"
