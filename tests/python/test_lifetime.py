"""Python references into a Mission never dangle (bindings/lifetime.hpp).

Each sequence keeps a reference to a nested object, changes the mission's shape under it (a list
grows and reallocates, an element is deleted or replaced, a model variant switches, a whole member
is assigned) and then uses the old reference. Before lifetime.hpp these wrote into freed memory
or into the wrong model. The rules checked: an object that leaves the mission is detached (it
keeps its old value and no longer edits the mission, as a Python object removed from a list); an
object that stays but moves still edits the mission.

The sequences run in a child interpreter under PYTHONMALLOC=debug (freed memory is poisoned, so a
stale read returns garbage and fails an assertion) and again under valgrind, which must report no
error in the extension module.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import textwrap

import pytest

from conftest import DEFAULT_MISSION

SEQUENCES = textwrap.dedent(f"""
    import gc, mslv
    PATH = {str(DEFAULT_MISSION)!r}

    # A stage kept while the list reallocates still edits stage 1; kept through a delete it is detached.
    m = mslv.load_mission(PATH)
    s = m.stages[0]
    for i in range(40):
        m.stages.append(mslv.StageConfig(name=f"extra {{i}}"))
    s.isp_vac_s = 111.0
    assert m.stages[0].isp_vac_s == 111.0
    aero = m.stages[1].aerodynamics
    drag = m.stages[1].aerodynamics.drag
    name1 = m.stages[1].name
    del m.stages[0]
    s.isp_vac_s = 5.0
    assert s.isp_vac_s == 5.0 and m.stages[0].isp_vac_s != 5.0 and m.stages[0].name == name1
    aero.lift_slope_per_rad = mslv.Table1D.constant(2.5)          # moved with stage 2, now stage 1
    assert m.stages[0].aerodynamics.lift_slope_per_rad(1.0) == 2.5
    assert drag.source == m.stages[0].aerodynamics.drag.source
    m.stages[0] = mslv.StageConfig(name="replaced")                # aero and drag leave: detached
    aero.lift_slope_per_rad = mslv.Table1D.constant(7.0)
    assert m.stages[0].aerodynamics.lift_slope_per_rad.empty()

    # A table atmosphere kept after switching to US76 keeps its rows.
    m.atmosphere = mslv.TableAtmosphereConfig(alt_m=[0.0, 1e5], density_kgpm3=[1.2, 1e-6],
                                              pressure_Pa=[1e5, 1.0], temperature_K=[288.0, 200.0])
    t = m.atmosphere
    m.atmosphere = mslv.Us76AtmosphereConfig()
    gc.collect()
    [mslv.TableAtmosphereConfig(alt_m=[9.0] * 50) for _ in range(50)]  # reuse freed memory
    assert list(t.alt_m) == [0.0, 1e5] and list(t.temperature_K) == [288.0, 200.0]
    assert isinstance(m.atmosphere, mslv.Us76AtmosphereConfig)

    # A J2 model kept after switching to inverse-square does not write the new model's g0.
    m.gravity = mslv.J2GravityConfig()
    g = m.gravity
    m.gravity = mslv.InverseSquareGravityConfig()
    g0 = m.gravity.g0_mps2
    g.j2 = 123.0
    assert m.gravity.g0_mps2 == g0 and g.j2 == 123.0

    # A phase's steering replaced, then the old one written and read.
    k = next(i for i, p in enumerate(m.phases) if isinstance(p.steering, mslv.GammaProgramConfig))
    st = m.phases[k].steering
    end_deg = st.gamma_end_deg
    m.phases[k].steering = mslv.GravityTurnConfig()
    st.gamma_end_deg = 12.0
    st.mu1 = 0.5
    assert isinstance(m.phases[k].steering, mslv.GravityTurnConfig) and st.gamma_end_deg == 12.0

    # Triggers and phases kept while the whole phase list is replaced and the mission deleted.
    k = next(i for i, p in enumerate(m.phases) if len(p.end))
    trig, phase = m.phases[k].end[0], m.phases[k]
    m.phases = []
    trig.value = 3.0
    phase.name = "gone"
    del m
    gc.collect()
    [mslv.load_mission(PATH) for _ in range(3)]
    assert trig.value == 3.0 and phase.name == "gone" and s.isp_vac_s == 5.0 and g.j2 == 123.0

    # A whole member assigned: the old vehicle, its list and elements are detached together.
    m = mslv.load_mission(PATH)
    n = len(m.vehicle.stages)
    v, lst = m.vehicle, m.vehicle.stages
    e0 = lst[0]
    m.vehicle = mslv.VehicleConfig()
    lst.append(mslv.StageConfig())
    e0.name = "old"
    assert len(m.vehicle.stages) == 0 and len(v.stages) == n + 1 and v.stages[0].name == "old"

    # insert / pop / setitem / extend / clear keep each reference on its element.
    m = mslv.load_mission(PATH)
    refs = list(m.phases)
    names = [p.name for p in refs]
    m.phases.insert(0, mslv.PhaseConfig(name="new"))
    assert [p.name for p in m.phases][1:] == names
    refs[0].name = "renamed"
    assert m.phases[1].name == "renamed"
    popped = m.phases.pop(1)
    assert popped.name == "renamed" and refs[0].name == "renamed"
    m.phases[0] = refs[-1]                   # a copy of an element assigned over another
    assert m.phases[0].name == names[-1]
    m.phases.extend(refs[1:3])
    m.phases.clear()
    assert [p.name for p in refs] == ["renamed"] + names[1:]
    assert len(m.phases) == 0

    # Jettison events and exponential layers, the other lists.
    m = mslv.load_mission(PATH)
    m.atmosphere = mslv.ExponentialAtmosphereConfig()
    lay = m.atmosphere.layers[0]
    h = lay.scale_height_m
    for _ in range(30):
        m.atmosphere.layers.append(mslv.ExponentialLayer(base_alt_m=1e6, density_kgpm3=0.0, scale_height_m=1.0))
    assert lay.scale_height_m == h and m.atmosphere.layers[0].scale_height_m == h
    m.flight.jettison_events = [mslv.JettisonEventConfig(item="fairing", when=mslv.Trigger("altitude_m", 1e5))]
    when = m.flight.jettison_events[0].when
    for _ in range(30):
        m.flight.jettison_events.append(mslv.JettisonEventConfig(item="x"))
    when.value = 2e5
    assert m.flight.jettison_events[0].when.value == 2e5
    m.flight.jettison_events[0].when = mslv.Trigger("time_s", 1.0)
    assert when.value == 2e5 and m.flight.jettison_events[0].when.value == 1.0
    # Enum members are values: a kept kind survives its list's reallocation.
    m = mslv.load_mission(PATH)
    k = next(i for i, p in enumerate(m.phases) if len(p.end))
    kind = m.phases[k].end[0].kind
    for _ in range(30):
        m.phases[k].end.append(mslv.Trigger("time_s", 1.0))
    gc.collect()
    assert kind == m.phases[k].end[0].kind
    method = m.integrator.method
    m.integrator = mslv.IntegratorSettings(method=mslv.IntegratorSettings.Method.bdf)
    assert method == mslv.IntegratorSettings.Method.adams
    print("sequences ok")
""")


def _run(cmd, env=None, timeout=600):
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=timeout)


def test_stale_references_under_the_debug_allocator():
    env = dict(os.environ, PYTHONMALLOC="debug")
    p = _run([sys.executable, "-X", "dev", "-c", SEQUENCES], env=env)
    assert p.returncode == 0 and "sequences ok" in p.stdout, p.stderr[-3000:]


def test_stale_references_under_valgrind():
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        pytest.fail("valgrind is not installed (scripts/setup.sh installs it for the tests)")
    env = dict(os.environ, PYTHONMALLOC="malloc")
    p = _run([valgrind, "--error-limit=no", "--num-callers=40", sys.executable, "-c", SEQUENCES], env=env, timeout=900)
    assert p.returncode == 0 and "sequences ok" in p.stdout, p.stderr[-3000:]
    # Errors whose stack passes through the extension (the interpreter and the dynamic loader have
    # their own, known reports, outside this test's concern).
    blocks = re.split(r"\n==\d+== \n", p.stderr)
    ours = [b for b in blocks if re.search(r"^==\d+== \S", b, re.M) and ("_core." in b or "mslv" in b)
            and re.search(r"Invalid|uninitialised|Mismatched|free\(\)", b)]
    assert not ours, "\n\n".join(ours[:3])
