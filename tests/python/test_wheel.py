"""The wheel carries its libraries: installed from it (scripts/test.sh sets MSLV_WHEEL), the
package and its mslv-run need neither SUNDIALS nor toml++ from the system, shown by hiding the
system's copies from a process (a private mount namespace) and flying the default mission."""

from __future__ import annotations

import glob
import os
import shutil
import subprocess
import sys

import pytest

import mslv

WHEEL = os.environ.get("MSLV_WHEEL", "")
pytestmark = pytest.mark.skipif(not WHEEL, reason="not installed from a wheel (MSLV_WHEEL unset: scripts/test.sh sets it)")

PKG = os.path.dirname(mslv.__file__)
SITE = os.path.dirname(PKG)


def _needed(path):
    out = subprocess.run(["readelf", "-d", path], capture_output=True, text=True, check=True).stdout
    return [line.split("[", 1)[1].rstrip("]") for line in out.splitlines() if "(NEEDED)" in line]


def _mslv_run_binary():
    """The ELF mslv-run of the install (auditwheel moves it to mslv.scripts/, behind a launcher)."""
    for cand in (os.path.join(SITE, "mslv.scripts", "mslv-run"), shutil.which("mslv-run", path=os.path.dirname(sys.executable))):
        if cand and os.path.exists(cand) and open(cand, "rb").read(4) == b"\x7fELF":
            return cand
    pytest.fail("no mslv-run executable in the install")


def test_the_extension_and_mslv_run_link_only_bundled_or_base_libraries():
    core = glob.glob(os.path.join(PKG, "_core*.so"))
    assert len(core) == 1
    base = ("libstdc++.so", "libm.so", "libgcc_s.so", "libc.so", "ld-linux", "libpthread.so", "libdl.so")
    bundled = set(os.listdir(os.path.join(SITE, "mslv.libs"))) if os.path.isdir(os.path.join(SITE, "mslv.libs")) else set()
    for binary in (core[0], _mslv_run_binary()):
        for lib in _needed(binary):
            assert lib.startswith(base) or lib in bundled, (binary, lib)
            assert "tomlplusplus" not in lib  # compiled in from its headers


def _hidden_system_libraries():
    libs = [p for pat in ("libsundials_*.so*", "libtomlplusplus*.so*")
            for d in ("/lib/x86_64-linux-gnu", "/usr/lib/x86_64-linux-gnu", "/usr/lib", "/usr/local/lib")
            for p in glob.glob(os.path.join(d, pat)) if os.path.isfile(p) and not os.path.islink(p)]
    return sorted(set(os.path.realpath(p) for p in libs))


def test_it_flies_with_the_system_sundials_and_toml_hidden(tmp_path):
    if shutil.which("unshare") is None or os.geteuid() != 0:
        pytest.skip("needs root and unshare(1) for a private mount namespace")
    libs = _hidden_system_libraries()
    probe = subprocess.run(["unshare", "-m", "true"], capture_output=True)
    if probe.returncode != 0:
        pytest.skip(f"unshare -m is not permitted here: {probe.stderr.decode().strip()}")
    mission = mslv.data_path("missions", "mslv_default.toml")
    hide = " && ".join(f"mount --bind /dev/null {p}" for p in libs) or "true"
    py = (f"import mslv; r = mslv.simulate({mission!r}); "
          "print(r.status, repr(r.summary['orbit']['perigee_alt_m']))")
    script = f"{hide} && {sys.executable} -c \"{py}\" && {_mslv_run_binary()} {mission} -q -o {tmp_path / 't.csv'}"
    r = subprocess.run(["unshare", "-m", "sh", "-c", script], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    here = mslv.simulate(mission).summary["orbit"]["perigee_alt_m"]  # this process, the same libraries
    assert r.stdout.split() == ["orbit", repr(here)]
    assert (tmp_path / "t.csv").stat().st_size > 100_000
    if libs:  # and the hiding works: a library of the system's is unreadable in there
        gone = subprocess.run(["unshare", "-m", "sh", "-c", f"{hide} && head -c 4 {libs[0]} | wc -c"],
                              capture_output=True, text=True)
        assert gone.stdout.strip() == "0"
