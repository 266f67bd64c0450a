"""The time series of a thick disk that reaches theta = pi/2 (reaches_upright), up to the event.

References are independent: scipy's DOP853 time integration of (5)-(12) (integrate_motion, run
to just before the crossing, since it refuses to leave (0, pi/2)) and the tanh-sinh time to the
end of the summary (another rule on another variable).
"""

import json
from decimal import Decimal
from functools import cache

import mpmath
import numpy as np
import pytest
from _time_integration import integrate_motion

from heundisk import Disk, InitialState, PrecisionLossError
from heundisk.cli import main
from heundisk.motion import Motion
from heundisk.units import Units

# theta0, theta_dot0, b0, v0 for the toy: up to pi/2 directly, after the lower turning point,
# and (far above theta_min) on the linear map without a turning point
RATES = {"rising": "0.6", "falling": "-0.6"}


@cache
def _toy(rate):
    return Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=rate), dps=16)


@pytest.fixture(scope="module", params=list(RATES))
def toy(request):
    rate = RATES[request.param]
    return rate, _toy(rate)


def _scipy(rate, t_end, samples):
    return integrate_motion(
        Disk.euler_toy(), 1.0, 1.0, -2.0, float(rate), t_end=t_end, samples=samples, rtol=1e-13
    )


def _errors(mo, m):
    from heundisk.equations._numeric_forces import normal_force_np

    ser = mo.at([repr(float(t)) for t in m.t]).columns
    out = {}
    for key, row in (("theta", 0), ("phi", 1), ("psi", 2), ("theta_dot", 3), ("x1", 6), ("x2", 7)):
        q = np.array([float(x) for x in ser[key]])
        out[key] = float(np.max(np.abs(q - m.y[row])))
    # N from the force formula on scipy's states (not from the Chebyshev series of N)
    th, _, _, thd, phd, psd = m.y[:6]
    N = normal_force_np(th, thd, phd, psd, 7 / 27, 0.5, 1 / 3)
    out["normal_force"] = float(
        np.max(np.abs(np.array([float(x) for x in ser["normal_force"]]) - N))
    )
    return out


def test_rows_up_to_the_event_agree_with_scipy(toy):
    rate, mo = toy
    s = mo.summary()
    assert s.kind == "reaches_upright"
    # the lower turning point is named only where the way passes it (falling)
    assert (s.theta_min is not None) == (rate == RATES["falling"]), s.theta_min
    t_end = float(s.time_to_end)
    m = _scipy(rate, 0.98 * t_end, 7)  # several times before the event, t = 0 included
    err = _errors(mo, m)
    assert all(v <= 1e-9 for v in err.values()), err


def test_the_series_stops_at_the_event(toy):
    _, mo = toy
    t_end = mo.summary().time_to_end
    ser = mo.at(["0", "0.5", repr(float(t_end) * 1.01), "3", "0.25"])
    # the times beyond the event have no rows; the others keep their order
    assert [mpmath.nstr(t, 5) for t in ser.columns["t"]] == ["0.0", "0.5", "0.25"]
    assert abs(ser.event_time - t_end) < 1e-15
    c = ser.columns
    assert c["theta"][0] == 1 and all(c[k][0] == 0 for k in ("phi", "psi", "x1", "x2"))
    # at the event itself the tilt is pi/2
    last = mo.at([t_end]).columns["theta"][0]
    assert abs(last - mpmath.pi / 2) < 1e-12


def test_the_falling_start_passes_the_lower_turning_point():
    mo = _toy(RATES["falling"])
    s = mo.summary()
    path = mo.event_path()
    assert path.sigma0 < 0 and abs(path.theta_root - s.theta_min) < 1e-15
    ts = [mpmath.mpf(k) / 40 * s.time_to_end for k in range(41)]
    th = mo.at(ts).columns["theta"]
    j = min(range(len(th)), key=th.__getitem__)
    assert 0 < j < 40 and abs(th[j] - s.theta_min) < 1e-2


def test_without_a_turning_point_on_the_way():
    # theta_dot0 > 0, far above theta_min: the way is the linear map from theta0 to pi/2
    mo = Motion(Disk.euler_toy(), InitialState("1.2", "1", "-2", theta_dot0="0.8"), dps=16)
    s = mo.summary()
    assert s.kind == "reaches_upright"
    assert mo.event_path().theta_root is None
    m = integrate_motion(
        Disk.euler_toy(),
        1.2,
        1.0,
        -2.0,
        0.8,
        t_end=0.98 * float(s.time_to_end),
        samples=5,
        rtol=1e-13,
    )
    err = _errors(mo, m)
    assert all(v <= 1e-9 for v in err.values()), err


def test_a_wrong_start_on_the_way_is_seen_by_scipy(monkeypatch):
    # break the inversion once: the start sigma0 moved by 1e-6 shifts every row
    rate = RATES["falling"]
    mo = _toy(rate)
    path = mo.event_path()
    monkeypatch.setattr(path, "sigma0", path.sigma0 + mpmath.mpf("1e-6"))
    m = _scipy(rate, 0.9 * float(mo.summary().time_to_end), 4)
    err = _errors(mo, m)
    assert err["theta"] > 1e-9 and err["phi"] > 1e-9


def test_a_shifted_event_time_is_caught(monkeypatch):
    # the Chebyshev way and the summary's tanh-sinh rule must agree on the time to pi/2
    from heundisk.motion import event

    real = event.event_path

    def shifted(*a, **k):
        path = real(*a, **k)
        path.duration += mpmath.mpf("1e-9")
        return path

    monkeypatch.setattr(event, "event_path", shifted)
    mo = _toy(RATES["rising"])
    # built again (shifted), the cached one restored; raising=False: this test may run first
    monkeypatch.setattr(mo, "_path", None, raising=False)
    with pytest.raises(PrecisionLossError, match="time to the upright disagrees"):
        mo.at(["0.1"])


def test_gravity_ratio_rescales_the_event_time():
    rate = RATES["rising"]
    mo = _toy(rate)
    fast = Motion(
        Disk.euler_toy(),
        InitialState("1.0", "2", "-4", theta_dot0=str(2 * float(rate))),
        units=Units(radius=1, g=4),  # g/r = 4
        dps=16,
    )
    a, b = mo.at(["0.3"]), fast.at(["0.15"])
    assert abs(b.event_time - a.event_time / 2) < 1e-14
    assert abs(b.columns["phi"][0] - a.columns["phi"][0]) < 1e-13
    assert abs(b.columns["theta_dot"][0] - 2 * a.columns["theta_dot"][0]) < 1e-13


def test_cli_prints_the_rows_before_the_event_and_a_note(capsys):
    args = "motion --disk euler-toy --theta0 1.0 --theta-dot0 0.6 --b0 1 --v0 -2 --t 0:2:5"
    assert main(args.split()) == 0
    out, err = capsys.readouterr()
    lines = out.strip().splitlines()
    assert lines[0] == "t,theta,theta_dot,phi,psi,x1,x2,normal_force,phi_dot,psi_dot"
    assert [r.split(",")[0] for r in lines[1:]] == ["0.0", "0.5"]  # the event is at t = 0.77
    assert err.startswith("heundisk: note: the disk reaches theta = pi/2 at t = 0.7721215465")
    assert err.rstrip().endswith("; the series stops there")
    assert main([*args.split(), "--format", "json", "--dps", "10"]) == 0
    doc = json.loads(capsys.readouterr().out, parse_float=Decimal)
    assert len(doc["rows"]) == 2
    assert doc["meta"]["event_time"] == Decimal("0.7721215465")


def test_the_float_path_agrees_with_the_mpmath_path():
    # dps 16 runs the inversion in long double (float64 where it has no 64-bit mantissa),
    # dps 20 in mpmath: two evaluations of two series built at different precisions
    rate = RATES["falling"]
    fast = _toy(rate)
    slow = Motion(Disk.euler_toy(), InitialState("1.0", "1", "-2", theta_dot0=rate), dps=20)
    times = ["0", "0.1", "0.7", "1.3"]
    a, b = fast.at(times).columns, slow.at(times).columns
    for key in ("theta", "theta_dot", "phi", "psi", "x1", "x2", "normal_force", "phi_dot"):
        for f, s in zip(a[key], b[key], strict=True):
            assert abs(f - s) <= 1e-14 * max(1, abs(s)), key
