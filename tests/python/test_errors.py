"""Every exception type, with its message, and where it points."""

from __future__ import annotations

import pytest

import mslv
from conftest import DEFAULT_MISSION


def test_exception_hierarchy():
    assert issubclass(mslv.ConfigError, ValueError) and issubclass(mslv.ConfigError, mslv.Error)
    assert issubclass(mslv.SimulationError, RuntimeError) and issubclass(mslv.SimulationError, mslv.Error)
    assert not issubclass(mslv.ConfigError, RuntimeError)


def _bad_file(tmp_path, old, new):
    text = DEFAULT_MISSION.read_text()
    assert old in text
    text = text.replace(old, new, 1).replace('"../aero/mv_cd.csv"', f'"{DEFAULT_MISSION.parent.parent}/aero/mv_cd.csv"')
    p = tmp_path / "bad.toml"
    p.write_text(text)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if new.splitlines()[0] in l)
    return p, line


def test_config_error_from_a_file_has_file_line_key(tmp_path):
    p, line = _bad_file(tmp_path, "isp_vac_s = 290.0", "isp_vac_s = -3")
    with pytest.raises(mslv.ConfigError) as e:
        mslv.load_mission(p)
    err = e.value
    assert str(err) == f"{p}:{line}: vehicle.stage[2].isp_vac_s: invalid value -3: must be > 0 and <= 10000 s"
    assert (err.file, err.line, err.key, err.detail) == (str(p), line, "vehicle.stage[2].isp_vac_s",
                                                        "invalid value -3: must be > 0 and <= 10000 s")


def test_config_error_unknown_key_suggests(tmp_path):
    p, line = _bad_file(tmp_path, "dt_s = 1.0", "dt = 1.0")
    with pytest.raises(mslv.ConfigError) as e:
        mslv.load_mission(p)
    assert str(e.value) == f"{p}:{line}: output.dt: unknown key 'dt'; did you mean 'dt_s'? (allowed here: columns, drop_impacts, dt_s, record_trajectory, step_maxima)"


def test_config_error_toml_syntax(tmp_path):
    p = tmp_path / "syntax.toml"
    p.write_text('name = "x"\n[vehicle\n')
    with pytest.raises(mslv.ConfigError) as e:
        mslv.load_mission(p)
    assert e.value.file == str(p) and e.value.line == 2 and e.value.key == ""
    assert str(e.value).startswith(f"{p}:2: ")


def test_config_error_missing_file(tmp_path):
    with pytest.raises(mslv.ConfigError, match="nothere.toml"):
        mslv.load_mission(tmp_path / "nothere.toml")


def test_config_error_from_a_string_is_labelled_with_its_name():
    with pytest.raises(mslv.ConfigError) as e:
        mslv.load_mission_string('name = "x"\n', name="inline.toml")
    assert e.value.file == "inline.toml"
    assert "vehicle" in str(e.value)


def test_config_error_in_code_has_key_but_no_file():
    m = mslv.load_mission(DEFAULT_MISSION)
    m.output.dt_s = 0.0
    with pytest.raises(mslv.ConfigError) as e:
        mslv.validate(m)
    assert e.value.key == "output.dt_s" and e.value.line == 0
    assert str(e.value).startswith("output.dt_s: invalid value 0")


def test_simulation_error_carries_time_and_message():
    m = mslv.load_mission(DEFAULT_MISSION)
    m.integrator.max_steps = 50
    with pytest.raises(mslv.SimulationError) as e:
        mslv.simulate(m)
    msg = str(e.value)
    assert msg.startswith("more than integrator.max_steps = 50 steps")
    assert msg.endswith(f"(at t = {e.value.time_s:.6f} s)")
    assert e.value.time_s > 0.0


def test_io_error_is_an_mslv_error(tmp_path, default_result):
    with pytest.raises(mslv.Error) as e:
        mslv.write_trajectory_csv(str(tmp_path / "no" / "such" / "dir" / "t.csv"), default_result.simulation)
    assert not isinstance(e.value, (mslv.ConfigError, mslv.SimulationError))
    assert "t.csv" in str(e.value)


def test_unknown_column_and_trigger_are_config_errors(default_result):
    with pytest.raises(mslv.ConfigError, match=r"no trajectory column 'altitude' \(columns: t_s, phase"):
        default_result.simulation.trajectory_column("altitude")
    with pytest.raises(mslv.ConfigError, match="unknown trigger 'altitude'"):
        mslv.Trigger("altitude", 3.0)
