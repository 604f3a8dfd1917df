"""Hostile inputs: the corpus of malformed missions, tables and command lines
(tests/corpus/hostile_corpus.py) against the installed mslv-run, and the same classes reached from
Python (values that overflow, internal trigger kinds, a steering function's bad command, empty
tables)."""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import pytest

import mslv
from conftest import DEFAULT_MISSION, REPO

_spec = importlib.util.spec_from_file_location("hostile_corpus", REPO / "tests" / "corpus" / "hostile_corpus.py")
corpus = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = corpus
_spec.loader.exec_module(corpus)
CASES = corpus.cases()


def test_the_corpus_is_large():
    assert len(CASES) >= 100
    assert len({c.name for c in CASES}) == len(CASES)


# The CMake build's mslv-run runs the corpus in CTest (release and sanitizer builds); here the
# one pip installed with the package.
@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_installed_mslv_run_rejects(case, mslv_run_cmd, tmp_path):
    failure = corpus.run_case(str(mslv_run_cmd), case, tmp_path)
    assert failure is None, failure


@pytest.mark.parametrize("path, value, key", [
    ("vehicle.stages[0].isp_vac_s", math.nan, "vehicle.stage[1].isp_vac_s"),
    ("vehicle.stages[0].inert_mass_kg", 1e308, "vehicle.stage[1].inert_mass_kg"),
    ("vehicle.stages[1].reference_area_m2", math.inf, "vehicle.stage[2].reference_area_m2"),
    ("earth.radius_m", 1e308, "earth.radius_m"),
    ("launch.azimuth_rad", 1e308, "launch.azimuth_deg"),
    ("integrator.atol_scale", 1e308, "integrator.atol_scale"),
    ("integrator.max_order", 100, "integrator.max_order"),
    ("integrator.max_order", -3, "integrator.max_order"),
])
def test_values_set_in_code_are_checked(path, value, key):
    m = mslv.load_mission(DEFAULT_MISSION)
    obj = m
    *parents, last = path.split(".")
    for part in parents:
        name, _, index = part.partition("[")
        obj = getattr(obj, name)
        if index:
            obj = obj[int(index[:-1])]
    setattr(obj, last, value)
    with pytest.raises(mslv.ConfigError) as e:
        m.validate()
    assert e.value.key == key
    with pytest.raises(mslv.ConfigError):
        mslv.simulate(m)


def test_thrust_that_overflows_the_acceleration_is_refused():
    m = mslv.load_mission(DEFAULT_MISSION)
    m.vehicle.stages[2].thrust_vac_N = 1e9
    with pytest.raises(mslv.ConfigError, match="g; the limit is 1000 g") as e:
        m.validate()
    assert e.value.key == "vehicle.stage[3].thrust_vac_N"


def test_internal_trigger_kinds_are_refused():
    m = mslv.load_mission(DEFAULT_MISSION)
    m.phases[0].end = [mslv.Trigger(mslv.Trigger.Kind(13), 0.5)]
    with pytest.raises(mslv.ConfigError, match="internal to the simulation") as e:
        m.validate()
    assert e.value.key == "flight.phase[1].end"


@pytest.mark.parametrize("command, what", [
    ((0.0, 0.0, -5.0), "throttle"), ((0.0, 0.0, 1e300), "throttle"), ((math.nan, 0.0, 1.0), "alpha_rad"),
    ((0.0, math.inf, 1.0), "beta_rad"),
])
def test_a_steering_function_cannot_fly_a_bad_command(command, what):
    m = mslv.load_mission(DEFAULT_MISSION)
    m.phases[1].steering = mslv.ExternalSteeringConfig()
    with pytest.raises(mslv.ConfigError, match=f"the steering callback returned {what}") as e:
        mslv.simulate(m, steering=lambda inp: command)
    assert e.value.key == "steering"


def test_empty_tables_raise_instead_of_reading_memory():
    with pytest.raises(mslv.ConfigError):
        mslv.Table1D()(1.0)
    with pytest.raises(mslv.ConfigError):
        mslv.Table2D()(1.0, 2.0)
    assert math.isnan(mslv.Table1D([0.0, 1.0], [1.0, 2.0])(math.nan))


def test_a_byte_order_mark_is_not_an_error(tmp_path):
    """Some Windows editors start UTF-8 files with a byte-order mark: the mission still loads."""
    text = DEFAULT_MISSION.read_text().replace('"../aero/mv_cd.csv"', f'"{REPO / "data" / "aero" / "mv_cd.csv"}"')
    p = tmp_path / "bom.toml"
    p.write_bytes(b"\xef\xbb\xbf" + text.encode())
    assert mslv.load_mission(p).name == "mslv_default"


def test_untrusted_text_cannot_name_tables_elsewhere(tmp_path):
    text = DEFAULT_MISSION.read_text().replace('"../aero/mv_cd.csv"', '"/etc/passwd"')
    with pytest.raises(mslv.ConfigError, match="outside the mission's folder"):
        mslv.load_mission_string(text, base_dir=tmp_path)
    inside = DEFAULT_MISSION.read_text().replace('"../aero/mv_cd.csv"', '"aero/mv_cd.csv"')
    (tmp_path / "aero").mkdir()
    (tmp_path / "aero" / "mv_cd.csv").write_bytes((REPO / "data" / "aero" / "mv_cd.csv").read_bytes())
    assert mslv.load_mission_string(inside, base_dir=tmp_path).vehicle.stages[0].aerodynamics.drag.source.endswith("mv_cd.csv")
    escape = DEFAULT_MISSION.read_text().replace('"../aero/mv_cd.csv"', '"aero/../../x.csv"')
    with pytest.raises(mslv.ConfigError, match="outside the mission's folder"):
        mslv.load_mission_string(escape, base_dir=tmp_path)
    (tmp_path / "link.csv").symlink_to(REPO / "data" / "aero" / "mv_cd.csv")
    linked = DEFAULT_MISSION.read_text().replace('"../aero/mv_cd.csv"', '"link.csv"')
    with pytest.raises(mslv.ConfigError, match="outside the mission's folder"):
        mslv.load_mission_string(linked, base_dir=tmp_path)
    assert mslv.load_mission_string(linked, base_dir=tmp_path, confine_tables=False).vehicle.stages


def _mutations(rng, value, depth=0):
    """A hostile replacement for one value of a mission dict."""
    choices = [None, math.nan, math.inf, -math.inf, 1e308, -1e308, 1e-300, 0, -1, 2**70, "", "x" * 300, "\u041d",
               True, [], [1.0, "a"], {}, {"law": "magic"}, {"unknown": 1}]
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        choices += [value * rng.choice([-1.0, 1e6, 1e-6, 0.0]), value + rng.uniform(-1e3, 1e3)]
    return rng.choice(choices)


def _paths(node, prefix=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield prefix + (k,)
            yield from _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield prefix + (i,)
            yield from _paths(v, prefix + (i,))


def test_random_hostile_dicts_never_crash(tmp_path):
    """The dict-to-mission path (mission_from_dict: TOML text, then the loader) under 400 random
    hostile edits of the default mission: each gives a Mission or a clean Python error, and what
    loads flies (capped) to a Result or a clean mslv error."""
    import copy
    import random
    import tomllib

    base = tomllib.loads(DEFAULT_MISSION.read_text())
    base["vehicle"]["stage"] = [dict(s, aero=dict(s["aero"], file=str(REPO / "data" / "aero" / "mv_cd.csv")))
                                for s in base["vehicle"]["stage"]]
    paths = list(_paths(base))
    rng = random.Random(20261217)
    outcomes = {"loaded": 0, "refused": 0, "flown": 0}
    for _ in range(400):
        d = copy.deepcopy(base)
        for _ in range(rng.randint(1, 3)):
            path = rng.choice(paths)
            node = d
            try:
                for p in path[:-1]:
                    node = node[p]
                node[path[-1]] = _mutations(rng, node[path[-1]])
            except (KeyError, IndexError, TypeError):
                continue
        try:
            m = mslv.mission_from_dict(d, confine_tables=False)
        except (mslv.ConfigError, TypeError, ValueError):
            outcomes["refused"] += 1
            continue
        outcomes["loaded"] += 1
        m.integrator.max_steps = min(m.integrator.max_steps, 3000)
        try:
            mslv.simulate(m)
            outcomes["flown"] += 1
        except mslv.Error:
            pass
    assert outcomes["refused"] > 100 and outcomes["loaded"] >= 10 and outcomes["flown"] >= 5, outcomes
