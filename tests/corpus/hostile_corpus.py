#!/usr/bin/env python3
"""Hostile inputs for mslv-run: malformed missions, tables and command lines.

Each case builds a folder with a mission (the default mission, edited) and its drag table, runs
``mslv-run MISSION -o out/t.csv --events out/e.csv --summary out/s.json`` (or the case's own
command line) and checks:
  - the exit code (2: bad input; never a crash or a signal),
  - that the message names what the user wrote: the mission file with the line and the key path,
    or the table file with its row, or the option,
  - that no output file (and no temporary) appears and no input file changed.

Run directly (``hostile_corpus.py MSLV_RUN [--list]``) on any build, e.g. the sanitizer build
(CTest does), or through tests/python/test_hostile_inputs.py. Needs only the standard library.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, List, Optional, Sequence

REPO = Path(__file__).resolve().parents[2]
DEFAULT = (REPO / "data" / "missions" / "mslv_default.toml").read_text()
TABLE = (REPO / "data" / "aero" / "mv_cd.csv").read_text()


@dataclass
class Case:
    name: str
    mission: bytes                      # content of m/mission.toml
    expect: List[str]                   # substrings of stderr ("{M}" = mission path, "{T}" = table path)
    table: Optional[bytes] = None       # content of aero/mv_cd.csv (None: the real table)
    args: Optional[Sequence[str]] = None  # command line after the binary ("{M}", "{OUT}" substituted)
    code: int = 2
    setup: Optional[Callable[[Path], None]] = None  # extra files in the case folder
    outputs: List[str] = field(default_factory=lambda: ["t.csv", "e.csv", "s.json"])


def _line_of(text: str, needle: str) -> int:
    return text[: text.index(needle)].count("\n") + 1


def edit(name: str, old: str, new: str, key: str, *extra: str, count: int = 1) -> Case:
    """The default mission with `old` replaced by `new`; the message must name the line of the
    edit and `key`."""
    assert old in DEFAULT, old
    text = DEFAULT.replace(old, new, count)
    line = _line_of(text, new) if new else _line_of(DEFAULT, old)
    return Case(name, text.encode(), [f"{{M}}:{line}: {key}", *extra])


def set_key(text: str, section: str, key: str, value: str):
    """`text` with `key = value` in [section] (replacing the key's line, or first in the section;
    the section appended when absent); returns (text, line of the key)."""
    lines = text.split("\n")
    try:
        start = lines.index(f"[{section}]")
    except ValueError:
        text = text.rstrip("\n") + f"\n\n[{section}]\n{key} = {value}\n"
        return text, _line_of(text, f"[{section}]\n{key} = ") + 1
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("[")), len(lines))
    for i in range(start + 1, end):
        if lines[i].split("=")[0].strip() == key:
            lines[i] = f"{key} = {value}"
            return "\n".join(lines), i + 1
    lines.insert(start + 1, f"{key} = {value}")
    return "\n".join(lines), start + 2


def replace_section(text: str, section: str, body: str) -> str:
    """`text` with the body of [section] replaced by `body`."""
    lines = text.split("\n")
    start = lines.index(f"[{section}]")
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("[")), len(lines))
    return "\n".join(lines[: start + 1] + body.split("\n") + [""] + lines[end:])


def raw(name: str, content: bytes, *expect: str) -> Case:
    return Case(name, content, list(expect))


def table(name: str, content: bytes, *expect: str) -> Case:
    return Case(name, DEFAULT.encode(), ["{T}", *expect], table=content)


def cases() -> List[Case]:
    out: List[Case] = []
    # -- numeric values out of range, non-finite, or of the wrong type, per key ------------------
    numeric = [
        ("inert_mass_kg = 1000.0", "vehicle.stage[1].inert_mass_kg", ["-1.0", "1e308", "nan", "inf", "-inf", '"1000"']),
        ("propellant_mass_kg = 9000.0", "vehicle.stage[1].propellant_mass_kg", ["-9000.0", "1e308", "nan", "true"]),
        ("isp_vac_s = 275.0", "vehicle.stage[1].isp_vac_s", ["0.0", "-275.0", "1e308", "nan", "[275.0]"]),
        ("thrust_vac_N = 280e3", "vehicle.stage[1].thrust_vac_N", ["1e308", "-280e3", "0.0", "nan", "{ a = 1 }"]),
        ("diameter_m = 1.4", "vehicle.stage[1].diameter_m", ["1e200", "0.0", "-1.4", "nan"]),
        ("nozzle_exit_diameter_m = 0.87", "vehicle.stage[1].nozzle_exit_diameter_m", ["1e200", "-0.87", "inf"]),
        ("payload_mass_kg = 200.0", "vehicle.payload_mass_kg", ["-200.0", "1e308", "nan"]),
        ("lift_slope_per_rad = 2.0 }", "vehicle.stage[1].aero.lift_slope_per_rad", ["1e308 }", "nan }", "-1e300 }"]),
        ("max_time_s = 3000.0", "flight.max_time_s", ["0.0", "-1.0", "1e308", "nan"]),
        ("min_perigee_altitude_m = 100e3", "flight.min_perigee_altitude_m", ["nan", "inf"]),
    ]
    for old, key, bads in numeric:
        lhs = old.split("=")[0].strip()
        for bad in bads:
            out.append(edit(f"{key} = {bad}", old, f"{lhs} = {bad}", key))
    # all masses zero (NaN rows and T/W = -nan before)
    zero = DEFAULT
    for k in ("inert_mass_kg", "propellant_mass_kg"):
        zero = re.sub(rf"{k} = [0-9.e]+", f"{k} = 0.0", zero)
    zero = zero.replace("payload_mass_kg = 200.0", "payload_mass_kg = 0.0").replace("mass_kg = 100.0", "mass_kg = 0.0")
    out.append(Case("all masses zero", zero.encode(), ["vehicle.stage[", "inert_mass_kg", "must be at least"]))
    tiny = re.sub(r"(inert|propellant)_mass_kg = [0-9.e]+", r"\1_mass_kg = 1e-300", DEFAULT)
    tiny = tiny.replace("payload_mass_kg = 200.0", "payload_mass_kg = 1e-300").replace("mass_kg = 100.0", "mass_kg = 1e-300")
    out.append(Case("masses of 1e-300", tiny.encode(), ["inert_mass_kg", "must be at least"]))
    # top-level sections: one key set to a hostile value (the section added when the mission has none)
    sections = [
        ("earth", "radius_m", "1e308"), ("earth", "radius_m", "-6.4e6"), ("earth", "mu_m3_s2", "0.0"),
        ("earth", "g0_m_s2", "1e308"), ("earth", "rotation_rad_s", "1.0"),
        ("integrator", "atol_scale", "1e308"), ("integrator", "atol_scale", "0.0"),
        ("integrator", "max_order", "100"), ("integrator", "max_order", "-3"), ("integrator", "max_order", "2.5"),
        ("integrator", "rtol", "1.0"), ("integrator", "rtol", "1e-300"), ("integrator", "max_steps", "0"),
        ("integrator", "max_steps", "-5"), ("integrator", "method", '"rk4"'), ("integrator", "max_step_s", "-1.0"),
        ("output", "dt_s", "0.0"), ("output", "dt_s", "1e-9"), ("output", "dt_s", "nan"),
        ("launch", "azimuth_deg", "1e308"), ("launch", "azimuth_deg", "nan"), ("launch", "latitude_deg", "91.0"),
        ("launch", "latitude_deg", "1e308"), ("launch", "longitude_deg", "1e308"), ("launch", "altitude_m", "1e308"),
        ("launch", "speed_m_s", "1e308"), ("launch", "speed_m_s", "-1.0"), ("launch", "flight_path_angle_deg", "45.0"),
        ("atmosphere", "model", '"none"'), ("gravity", "model", '"flat"'),
    ]
    for section, key, value in sections:
        text, line = set_key(DEFAULT, section, key, value)
        out.append(Case(f"{section}.{key} = {value}", text.encode(), [f"{{M}}:{line}: {section}.{key}"]))
    for section, body, key in [
        ("atmosphere", 'model = "exponential"\nlayers = [{ base_alt_m = 0.0, density_kg_m3 = 1e308, scale_height_m = 7000.0 }]',
         "atmosphere.layers[1].density_kg_m3"),
        ("atmosphere", 'model = "exponential"\nlayers = []', "atmosphere.layers"),
        ("atmosphere", 'model = "table"\nfile = "/dev/zero"', "atmosphere.file"),
        ("gravity", 'model = "j2"\nj2 = 1e308', "gravity.j2"),
        ("gravity", 'model = "inverse_square"\ng0_m_s2 = -9.8', "gravity.g0_m_s2"),
    ]:
        text = replace_section(DEFAULT, section, body)
        out.append(Case(f"[{section}] {body.splitlines()[-1]}", text.encode(), ["{M}:", key]))
    # flight plan
    out += [
        edit("pitch kick 1e308", "pitch_kick_deg = 0.5", "pitch_kick_deg = 1e308", "flight.phase[2].pitch_kick_deg"),
        edit("pitch kick -1", "pitch_kick_deg = 0.5", "pitch_kick_deg = -1.0", "flight.phase[2].pitch_kick_deg"),
        edit("unknown trigger", "end = { altitude_m = 200.0 }", "end = { altitude = 200.0 }", "flight.phase[1].end", "did you mean"),
        edit("negative duration", "end = { altitude_m = 200.0 }", "end = { duration_s = -5.0 }", "flight.phase[1].end.duration_s"),
        edit("trigger 1e308 s", "end = { altitude_m = 200.0 }", "end = { duration_s = 1e308 }", "flight.phase[1].end.duration_s"),
        edit("unknown steering law", 'law = "vertical"', 'law = "magic"', "flight.phase[1].steering.law"),
        edit("unknown jettison item", 'item = "fairing"', 'item = "nose"', "flight.jettison[1].item"),
        edit("gamma_end 1e308", "gamma_end_deg = 30.0", "gamma_end_deg = 1e308", "flight.phase[2].steering.gamma_end_deg"),
        edit("mu2 below mu1", "mu2 = 0.9", "mu2 = 0.01", "flight.phase[2].steering.mu2"),
        edit("alpha_max 1e308", "alpha_max_deg = 8.0", "alpha_max_deg = 1e308", "flight.phase[2].steering.alpha_max_deg"),
        edit("q trigger 1e308", "heat_flux_below_W_m2 = 1135.0", "dynamic_pressure_below_Pa = 1e308",
             "flight.jettison[1].when.dynamic_pressure_below_Pa"),
        Case("too many separations", DEFAULT.replace('steering = { law = "gravity_turn" }',
                                                     'steering = { law = "gravity_turn" }\nseparate = true', 1).encode(),
             ["{M}:%d: flight.phase[4].separate" % (_line_of(DEFAULT, 'steering = { law = "gravity_turn" }') + 1)]),
        edit("unknown key in a stage", "isp_vac_s = 275.0", "isp_vac = 275.0", "vehicle.stage[1].isp_vac", "did you mean"),
        Case("duplicate key", DEFAULT.replace("isp_vac_s = 275.0", "isp_vac_s = 275.0\nisp_vac_s = 276.0", 1).encode(),
             [f"{{M}}:{_line_of(DEFAULT, 'isp_vac_s = 275.0') + 1}:", "cannot redefine"]),
    ]
    # -- the file itself: syntax, encoding, size, kind ----------------------------------------
    out += [
        raw("empty file", b"", "{M}", "vehicle"),
        raw("only a comment", b"# nothing\n", "{M}", "vehicle"),
        raw("truncated", DEFAULT.encode()[: len(DEFAULT) // 2], "{M}:"),
        raw("unterminated string", b'name = "abc\n', "{M}:1:", "TOML syntax error"),
        raw("unterminated table header", b"[vehicle\n", "{M}:1:", "TOML syntax error"),
        raw("a bare non-ASCII key (toml++ UB)", b"\xd0\x9d", "{M}:1:", "non-ASCII"),
        raw("a non-ASCII key later", b'name = "x"\n\xd0\x9d = 1\n', "{M}:2:", "non-ASCII"),
        raw("a non-ASCII table header", b"[\xd0\x9d]\n", "{M}:1:", "non-ASCII"),
        raw("a non-ASCII value", b"x = \xd0\x9d\n", "{M}:1:", "non-ASCII"),
        raw("invalid UTF-8: lone continuation", b'name = "\x9d"\n', "{M}:1:", "UTF-8"),
        raw("invalid UTF-8: overlong", b'name = "\xc0\xaf"\n', "{M}:1:", "UTF-8"),
        raw("invalid UTF-8: surrogate", b'name = "\xed\xa0\x80"\n', "{M}:1:", "UTF-8"),
        raw("invalid UTF-8: truncated sequence", b'name = "\xe2\x82"\n', "{M}:1:", "UTF-8"),
        raw("invalid UTF-8: above U+10FFFF", b'name = "\xf4\x90\x80\x80"\n', "{M}:1:", "UTF-8"),
        raw("invalid UTF-8 in a comment", b"# \xff\xfe\n", "{M}:1:", "UTF-8"),
        raw("NUL bytes", b"name = \"x\"\x00\x00\n", "{M}:1:"),
        raw("binary garbage", bytes(range(256)) * 4, "{M}:2:", "UTF-8"),
        raw("a 100 000-part dotted key (toml++ stack overflow)", ("a" + ".b" * 100000 + " = 1\n").encode(), "{M}:1:", "dotted key"),
        raw("a 100 000-part table header", ("[a" + ".b" * 100000 + "]\n").encode(), "{M}:1:", "dotted key"),
        raw("arrays nested 100 000 deep", ("a = " + "[" * 100000 + "]" * 100000 + "\n").encode(), "{M}:1:", "nested"),
        raw("inline tables nested 10 000 deep", ("a = " + "{b=" * 10000 + "1" + "}" * 10000 + "\n").encode(), "{M}:1:"),
        raw("100 000 stages", b"[[vehicle.stage]]\n" * 100000, "{M}:", "vehicle.stage[1]"),
        raw("a huge number", b"x = 1" + b"0" * 400 + b"\n", "{M}:1:"),
        raw("a huge integer", b"[integrator]\nmax_steps = 99999999999999999999999\n", "{M}:2:"),
        raw("a 17 MiB mission", b"#" * (17 << 20), "{M}", "limit"),
    ]
    # -- tables ----------------------------------------------------------------------------------
    t = TABLE.splitlines()
    header, rows = t[0] if not t[0].startswith("#") else None, t
    first_data = next(i for i, l in enumerate(rows) if l and not l.startswith("#") and not l.startswith("mach"))
    def table_with(row_edit: str) -> bytes:
        r = list(rows)
        r[first_data] = row_edit
        return ("\n".join(r) + "\n").encode()
    out += [
        table("table: a NaN cell", table_with("0.0,nan"), "not a finite number"),
        table("table: an inf cell", table_with("0.0,inf"), "not a finite number"),
        table("table: 1e400", table_with("0.0,1e400"), "not a finite number"),
        table("table: text cell", table_with("0.0,abc"), "not a finite number"),
        table("table: empty cell", table_with("0.0,"), "not a finite number"),
        table("table: too many cells", table_with("0.0,0.3,7"), "cells"),
        table("table: too few cells", table_with("0.0"), "cells"),
        table("table: negative cd", table_with("0.0,-0.3"), "between 0 and 100"),
        table("table: cd 1e300", table_with("0.0,1e300"), f"{{T}}:{first_data + 1}:", "cd"),
        table("table: header only", b"mach,cd\n", "no data rows"),
        table("table: empty", b"", "empty table"),
        table("table: missing column", b"mach\n0.0\n1.0\n", "lacks column"),
        table("table: unknown column", b"mach,cd,foo\n0,0.3,1\n1,0.4,1\n", "unexpected column"),
        table("table: duplicate column", b"mach,mach\n0,0\n", "twice"),
        table("table: decreasing mach", b"mach,cd\n1.0,0.3\n0.5,0.4\n", "{T}:3:", "increase strictly"),
        table("table: NUL bytes", b"mach,cd\n0,0.3\x00\n", "NUL"),
        table("table: binary", bytes(range(256)) * 8, ""),
        table("table: 65 MiB", b"#" * (65 << 20), "limit"),
    ]
    # table paths that are not tables
    for what, path in (("/dev/zero", "/dev/zero"), ("a folder", "/tmp"), ("a missing file", "nope.csv"),
                       ("/etc/passwd", "/etc/passwd"), ("the mission itself", "mission.toml")):
        text = DEFAULT.replace('file = "../aero/mv_cd.csv"', f'file = "{path}"', 1)
        out.append(Case(f"table path: {what}", text.encode(), ["{M}:", "vehicle.stage[1].aero.file"]))
    atm = replace_section(DEFAULT, "atmosphere", 'model = "table"\nfile = "atm.csv"')
    out.append(Case("atmosphere table in g/m^3", atm.encode(), ["atm.csv:2: atmosphere.file", "density_kg_m3", "<= 1000 kg/m^3"],
                    setup=lambda d: (d / "m" / "atm.csv").write_text(
                        "alt_m,density_kg_m3,pressure_Pa,temperature_K\n0,1225,101325,288.15\n1e5,0.0006,0.03,195\n")))
    fifo = DEFAULT.replace('file = "../aero/mv_cd.csv"', 'file = "fifo.csv"', 1)
    out.append(Case("table path: a FIFO", fifo.encode(), ["{M}:", "vehicle.stage[1].aero.file", "FIFO"],
                    setup=lambda d: os.mkfifo(d / "m" / "fifo.csv")))
    passwd = DEFAULT.replace('file = "../aero/mv_cd.csv"', 'file = "/etc/passwd"', 1)
    out.append(Case("table path: /etc/passwd is not echoed", passwd.encode(), ["/etc/passwd", "!root:x:0:0:root"]))
    # -- command lines -------------------------------------------------------------------------
    D = DEFAULT.encode()
    out += [
        Case("cli: -o X --events X", D, ["names the same file"], args=["{M}", "-o", "{OUT}/t.csv", "--events", "{OUT}/t.csv"]),
        Case("cli: all three the same", D, ["names the same file"],
             args=["{M}", "-o", "{OUT}/t.csv", "--events", "{OUT}/./t.csv", "--summary", "{OUT}/../out/t.csv"]),
        Case("cli: -o MISSION", D, ["names an input"], args=["{M}", "-o", "{M}"]),
        Case("cli: --events TABLE", D, ["names an input"], args=["{M}", "-o", "{OUT}/t.csv", "--events", "{T}"]),
        Case("cli: a later output in a missing folder", D, ["{OUT}/no/s.json"],
             args=["{M}", "-o", "{OUT}/t.csv", "--summary", "{OUT}/no/s.json"]),
        Case("cli: output is a folder", D, ["{OUT}", "directory"], args=["{M}", "-o", "{OUT}", "--events", "{OUT}/e.csv"]),
        Case("cli: --dt 0", D, ["--dt"], args=["{M}", "--dt", "0", "-o", "{OUT}/t.csv"]),
        Case("cli: --dt nan", D, ["--dt"], args=["{M}", "--dt", "nan", "-o", "{OUT}/t.csv"]),
        Case("cli: --dt -1", D, ["--dt"], args=["{M}", "--dt", "-1", "-o", "{OUT}/t.csv"]),
        Case("cli: --dt abc", D, ["--dt"], args=["{M}", "--dt", "abc", "-o", "{OUT}/t.csv"]),
        Case("cli: --dt 1e-9", D, ["output.dt_s"], args=["{M}", "--dt", "1e-9", "-o", "{OUT}/t.csv"]),
        Case("cli: unknown option", D, ["--frobnicate"], args=["{M}", "--frobnicate", "-o", "{OUT}/t.csv"]),
        Case("cli: no mission", D, ["mission"], args=["-o", "{OUT}/t.csv"]),
        Case("cli: mission missing", D, ["nope.toml"], args=["{M}.nope.toml", "-o", "{OUT}/t.csv"]),
        Case("cli: mission is a folder", D, ["mission"], args=["{OUT}", "-o", "{OUT}/t.csv"]),
        Case("cli: mission is /dev/zero", D, ["/dev/zero", "character device"], args=["/dev/zero", "-o", "{OUT}/t.csv"]),
        Case("cli: --untrusted with a table outside the folder", D, ["{M}:", "outside the mission's folder"],
             args=["{M}", "--untrusted", "-o", "{OUT}/t.csv"]),
        Case("cli: empty output path", D, ["-o"], args=["{M}", "-o", ""]),
        Case("cli: empty --events path", D, ["--events"], args=["{M}", "-o", "{OUT}/t.csv", "--events", ""]),
    ]
    return out


def _md5(p: Path) -> Optional[str]:
    return hashlib.md5(p.read_bytes()).hexdigest() if p.is_file() else None


def run_case(binary: str, case: Case, root: Path) -> Optional[str]:
    """Runs one case in a fresh folder under `root`; returns a failure description or None."""
    d = Path(tempfile.mkdtemp(dir=root))
    (d / "m").mkdir()
    (d / "aero").mkdir()
    (d / "out").mkdir()
    mission = d / "m" / "mission.toml"
    tab = d / "aero" / "mv_cd.csv"
    mission.write_bytes(case.mission)
    tab.write_bytes(case.table if case.table is not None else TABLE.encode())
    if case.setup:
        case.setup(d)
    before = {p: _md5(p) for p in (mission, tab)}
    subst = lambda s: s.replace("{M}", str(mission)).replace("{T}", str(tab)).replace("{OUT}", str(d / "out"))
    args = [subst(a) for a in case.args] if case.args is not None else [
        str(mission), "-o", str(d / "out" / "t.csv"), "--events", str(d / "out" / "e.csv"), "--summary", str(d / "out" / "s.json")]
    try:
        p = subprocess.run([binary, *args], capture_output=True, timeout=120)
    except subprocess.TimeoutExpired:
        return "timed out (120 s)"
    err = p.stderr.decode("utf-8", "replace")
    problems = []
    if p.returncode != case.code:
        problems.append(f"exit {p.returncode} (want {case.code})")
    for e in case.expect:
        e = subst(e)
        if e.startswith("!"):
            if e[1:] in err:
                problems.append(f"message echoes {e[1:]!r}")
        elif e not in err:
            problems.append(f"message lacks {e!r}")
    if re.search(r"(AddressSanitizer|UndefinedBehaviorSanitizer|runtime error|LeakSanitizer)", err):
        problems.append("sanitizer report")
    left = sorted(p.name for p in (d / "out").iterdir())
    left += sorted(p.name for p in (d / "m").iterdir() if ".part" in p.name)
    if left:
        problems.append(f"files left in the output folder: {left}")
    for path, digest in before.items():
        if _md5(path) != digest:
            problems.append(f"input changed: {path.name}")
    shutil.rmtree(d, ignore_errors=True)
    if problems:
        return "; ".join(problems) + f"\n    stderr: {err[:600]}"
    return None


def main(argv: Sequence[str]) -> int:
    if len(argv) < 2:
        print(__doc__)
        return 2
    binary = argv[1]
    all_cases = cases()
    if "--list" in argv:
        for c in all_cases:
            print(c.name)
        return 0
    failures = []
    with tempfile.TemporaryDirectory() as root:
        for c in all_cases:
            f = run_case(binary, c, Path(root))
            if f:
                failures.append(f"{c.name}: {f}")
    print(f"{len(all_cases)} hostile cases, {len(failures)} failed")
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
