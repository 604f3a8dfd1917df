"""Every fenced code block of README.md and docs/*.md, extracted from the Markdown (not copied)
and run, so that a documented example cannot break unnoticed:

- Python blocks: each file's blocks in order, in one namespace per file, in a scratch folder that
  holds `data/` (the repository's) and a `mission.toml` (the default mission).
- TOML blocks: a complete mission is loaded and flown, and must reach orbit (every complete
  example describes a flight to orbit); a `[target]` fragment is loaded into the complete example
  mission; a `[[dispersion]]` fragment is loaded onto the default mission.
- Shell blocks: the `mslv` and `mslv-run` commands are run (`build/mslv-run` is the CMake
  build's), and must exit 0.

What is not run is in NOT_RUN with the reason; each entry must match exactly one block, so the
list cannot go stale. Blocks without a language are output listings and synopses, not code.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

import mslv
from conftest import DEFAULT_MISSION, REPO

DOCS = [REPO / "README.md"] + sorted((REPO / "docs").glob("*.md"))

# (file, a text the block contains) -> why it is not run here.
NOT_RUN = {
    ("README.md", "./scripts/run-default.sh"): "the README's two commands: CI runs them on a fresh clone",
    ("README.md", "scripts/build-sundials.sh --enable-deb-src"): "builds SUNDIALS from Debian's source package (minutes, "
                                                                 "apt sources); bench/ runs it",
    ("README.md", "bench/run.sh --quick"): "the benchmarks (minutes); docs/performance.md is their output",
    ("README.md", "find_package(mslv REQUIRED)"): "CMake fragment: tests/consumer builds it against the installed package",
    ("README.md", "#include <mslv/io/mission_loader.hpp>"): "C++ fragment: tests/consumer/main.cpp is the program",
    ("performance.md", "scripts/build-sundials.sh --enable-deb-src"): "the benchmark set-up (minutes)",
    ("python.md", '".[pandas]" for to_pandas()'): "installs the package: what the README's commands do",
    ("python.md", "pip install dist/mslv-0.1.0-*.whl"): "installs the wheel: scripts/test.sh installs it and runs "
                                                        "these tests against it",
    ("python.md", "--config-settings=cmake.define.SUNDIALS_DIR"): "installs the package against a local SUNDIALS",
    ("testbed.md", "guidance_pitch(sim.state(), sim.time_s())"): "C++ fragment (the host's guidance is the reader's): "
                                                                 "examples/testbed_loop is the complete program, run by ctest",
    ("testbed.md", "mslv::Snapshot snap = sim.save_state();"): "C++ fragment: tests/cpp/test_snapshot.cpp runs the calls",
    ("testbed.md", "mslv::RealtimePacer pacer(0.01, 1.0);"): "C++ fragment: tests/cpp/test_realtime_pacer.cpp runs the pacer",
    ("testbed.md", "--realtime 1 --frame-hz 100"): "paces the 573 s flight at real time; tests/cli runs --realtime at 2000x",
    ("testbed.md", "#include <mslv/mslv_c.h>"): "C fragment: tests/c/test_c_api.c is the complete program, run by ctest",
}


def _blocks():
    out = []
    for path in DOCS:
        lines = path.read_text(encoding="utf-8").split("\n")
        i = 0
        while i < len(lines):
            m = re.match(r"^```(\S*)\s*$", lines[i])
            if m:
                start, lang, body = i + 1, m.group(1), []
                i += 1
                while i < len(lines) and not lines[i].startswith("```"):
                    body.append(lines[i])
                    i += 1
                out.append((path.name, start, lang, "\n".join(body) + "\n"))
            i += 1
    return out


BLOCKS = _blocks()


def _skip_reason(name, text):
    hits = [why for (f, needle), why in NOT_RUN.items() if f == name and needle in text]
    return hits[0] if hits else None


def test_not_run_entries_each_match_one_block():
    for (f, needle) in NOT_RUN:
        n = sum(1 for (name, _, _, text) in BLOCKS if name == f and needle in text)
        assert n == 1, f"NOT_RUN entry ({f!r}, {needle!r}) matches {n} blocks"


def test_every_block_has_a_known_language():
    for name, line, lang, _ in BLOCKS:
        assert lang in ("", "python", "toml", "sh", "cpp", "c", "cmake"), f"{name}:{line}: ```{lang}"
        if lang in ("cpp", "c", "cmake"):
            assert _skip_reason(name, _) is not None, f"{name}:{line}: a {lang} block that nothing builds"


@pytest.fixture
def scratch(tmp_path_factory):
    d = tmp_path_factory.mktemp("docs")  # a fresh folder for each file's examples
    (d / "data").symlink_to(REPO / "data")
    text = DEFAULT_MISSION.read_text(encoding="utf-8").replace('"../aero/', '"data/aero/')
    (d / "mission.toml").write_text(text, encoding="utf-8")
    return d


def _in(directory):
    class _Cwd:
        def __enter__(self):
            self.old = os.getcwd()
            os.chdir(directory)

        def __exit__(self, *exc):
            os.chdir(self.old)
    return _Cwd()


PY_FILES = sorted({name for name, _, lang, text in BLOCKS if lang == "python"})


@pytest.mark.parametrize("name", PY_FILES)
def test_python_blocks_run(name, scratch, capsys):
    namespace = {"__name__": "__doc_example__"}
    with _in(scratch), warnings.catch_warnings():
        warnings.simplefilter("ignore", mslv.PlanWarning)
        for f, line, lang, text in BLOCKS:
            if f != name or lang != "python" or _skip_reason(f, text):
                continue
            try:
                exec(compile(text, f"{name}:{line}", "exec"), namespace)
            except Exception as e:  # noqa: BLE001 - say which block failed
                pytest.fail(f"{name}:{line}: the example raised {type(e).__name__}: {e}")


def _without_design_sections(text):
    """Mission text without its [target] / [optimise] tables (up to the next top-level table)."""
    out, skipping = [], False
    for line in text.split("\n"):
        header = re.match(r"^\[\[?([A-Za-z_.]+)\]?\]", line)
        if header:
            skipping = header.group(1).split(".")[0] in ("target", "optimise")
        if not skipping:
            out.append(line)
    return "\n".join(out)


def _complete_example():
    for name, line, lang, text in BLOCKS:
        if name == "mission-format.md" and lang == "toml" and text.startswith('name = "example"'):
            return text
    raise AssertionError("mission-format.md lost its complete example")


@pytest.mark.parametrize("where", [f"{n}:{l}" for n, l, lang, _ in BLOCKS if lang == "toml"])
def test_toml_blocks_load(where, tmp_path):
    name, line, lang, text = next(b for b in BLOCKS if f"{b[0]}:{b[1]}" == where)
    if "[[vehicle.stage]]" in text:  # a complete mission: it flies to orbit
        m = mslv.load_mission_string(text, base_dir=str(REPO / "data" / "missions"), name=where)
        with warnings.catch_warnings():
            warnings.simplefilter("error", mslv.PlanWarning)  # and nothing in its plan looks wrong
            r = mslv.simulate(m)
        assert r.summary["status"] == "orbit", f"{where}: {r.summary['message']}"
    elif "[[dispersion]]" in text:
        path = tmp_path / "dispersions.toml"
        path.write_text(text, encoding="utf-8")
        m = mslv.load_dispersions(mslv.load_mission(str(DEFAULT_MISSION)), str(path))
        assert len(mslv._core.dispersions(m)[0]) > 0
    elif "[target]" in text or "[optimise]" in text:
        # A design fragment names the key paths of one mission: it must load onto one of the
        # complete example and the shipped missions (their own design sections taken out).
        errors = []
        for base_name, base in [("the complete example", _complete_example())] + [
                (p.name, p.read_text(encoding="utf-8")) for p in sorted((REPO / "data" / "missions").glob("*.toml"))]:
            try:
                m = mslv.load_mission_string(_without_design_sections(base) + "\n" + text,
                                             base_dir=str(REPO / "data" / "missions"), name=where,
                                             confine_tables=False)
                problems = mslv._core.design_problems(m)
                assert "target" in problems or "optimise" in problems
                return
            except mslv.ConfigError as e:
                errors.append(f"{base_name}: {e}")
        pytest.fail(f"{where}: the fragment loads onto no mission: " + "; ".join(errors))
    else:
        pytest.fail(f"{where}: a TOML block that is neither a mission nor a known fragment")


def _commands(text):
    """The shell block's commands (continuation lines joined, comments dropped)."""
    joined = re.sub(r"\\\n\s*", " ", text)
    for raw in joined.split("\n"):
        words = shlex.split(raw, comments=True)
        if words:
            yield words


SH = [f"{n}:{l}" for n, l, lang, text in BLOCKS if lang == "sh" and not _skip_reason(n, text)]


@pytest.mark.parametrize("where", SH)
def test_shell_blocks_run(where, scratch, mslv_cmd, mslv_run_cmd, cpp_build_mslv_run):
    name, line, lang, text = next(b for b in BLOCKS if f"{b[0]}:{b[1]}" == where)
    tools = {"mslv": mslv_cmd, "mslv-run": mslv_run_cmd, "build/mslv-run": cpp_build_mslv_run}
    for words in _commands(text):
        assert words[0] in tools, f"{where}: a command the docs test does not know: {' '.join(words)}"
        r = subprocess.run([str(tools[words[0]])] + words[1:], cwd=scratch, capture_output=True, text=True,
                           timeout=600)
        assert r.returncode == 0, f"{where}: {' '.join(words)} exited {r.returncode}: {r.stderr[-2000:]}"
