"""The result protocol (heundisk.results) on every result type: len, columns, numpy, pandas, repr.

The numbers themselves are checked elsewhere (the methods against each other, the motion against
time integration, the steady closed forms against the equations of motion); here the reference
of each conversion is another path to the same values: the printed rows (``rows()``,
``cells()``), the raw lists of a time series, the fields of a record.
"""

import copy
import pickle
import sys
import typing
from collections.abc import Sequence

import mpmath
import numpy as np
import pytest

from heundisk import Disk, InitialState, solve, steady
from heundisk.errors import MethodContractError, ParameterError
from heundisk.methods import REGISTRY, MethodName, _check_names
from heundisk.motion import Motion
from heundisk.motion.trajectory import COLUMNS as SERIES_COLUMNS
from heundisk.motion.trajectory import RATES, SUMMARY_COLUMNS
from heundisk.results import Record, Result, Rows, format_value
from heundisk.solving import front
from heundisk.solving.table import Float64Table, Table

TOY = Disk.euler_toy()
STATE = InitialState(theta0="1.0", b0="1", v0="-2", theta_dot0=0)


@pytest.fixture(scope="module")
def motion():
    return Motion(TOY, STATE, dps=10)


@pytest.fixture(scope="module")
def results(motion):
    """One of every result type, at few digits (fast)."""
    mo = motion
    return {
        "table": solve(TOY, ["pi/6", "1.2", "pi/2"], solution=STATE, dps=20),
        "float64": solve(TOY, np.linspace(0.2, 1.5, 4), dps=None),
        "series": mo.at(["0", "0.5", "1.5"]),
        "summary": mo.summary(),
        "steady": steady.from_v0(TOY, "1.2", -3, dps=12),
        "motion": steady.from_b(TOY, "1.2", "0.8", dps=12),
    }


KINDS = ["table", "float64", "series", "summary", "steady", "motion"]
ROWS = {"table": 3, "float64": 4, "series": 3, "summary": 1, "steady": 2, "motion": 1}
NCOLS = {"table": 4, "float64": 4, "series": 10, "summary": 24, "steady": 8, "motion": 8}


@pytest.mark.parametrize("kind", KINDS)
def test_len_to_numpy_and_asarray_on_every_result(results, kind):
    r = results[kind]
    assert isinstance(r, Result)
    assert len(r) == ROWS[kind]
    a = r.to_numpy()
    assert a.dtype == np.float64 and a.shape == (ROWS[kind], NCOLS[kind]), a.shape
    # np.asarray is the same array, never a 0-d object array
    b = np.asarray(r)
    assert b.shape == a.shape and b.dtype == np.float64
    assert np.array_equal(a, b, equal_nan=True)


@pytest.mark.parametrize("kind", KINDS)
def test_to_numpy_float_is_each_value_rounded_once(results, kind):
    r = results[kind]
    a = r.to_numpy()
    for j, name in enumerate(r.numeric_columns):
        if kind in ("steady", "motion"):  # stored at dps digits: the double of that decimal
            want = [
                float(v) if isinstance(v, bool) else float(mpmath.nstr(v, r.dps))
                for v in r.column(name)
            ]
        else:  # at the working precision: rounded once
            want = [np.nan if v is None else float(v) for v in r.column(name)]
        assert np.array_equal(a[:, j], want, equal_nan=True), name


@pytest.mark.parametrize("kind", KINDS)
def test_to_numpy_object_gives_mpf_at_dps(results, kind):
    r = results[kind]
    a = r.to_numpy(dtype=object)
    assert a.dtype == object and a.shape == r.to_numpy().shape
    dps = getattr(r, "dps", None)
    for j, name in enumerate(r.numeric_columns):
        for x, v in zip(a[:, j], r.column(name), strict=True):
            if v is None or isinstance(v, bool):
                assert x is v
                continue
            assert isinstance(x, mpmath.mpf)
            if dps is None:  # float64: the exact binary value
                assert x == mpmath.mpf(float(v))
            else:  # the same dps digits
                assert mpmath.nstr(x, dps) == mpmath.nstr(v, dps)


@pytest.mark.parametrize("kind", KINDS)
def test_bad_dtype_names_the_parameter(results, kind):
    with pytest.raises(ParameterError, match="dtype must satisfy float or object"):
        results[kind].to_numpy(dtype=np.float32)


@pytest.mark.parametrize("kind", KINDS)
def test_to_pandas_on_every_result_with_provenance(results, kind):
    pytest.importorskip("pandas")
    r = results[kind]
    df = r.to_pandas()
    assert list(df.columns) == list(r.column_names) and len(df) == len(r)
    attrs = df.attrs
    assert attrs["dps"] == getattr(r, "dps", None)
    assert attrs["guarantee"] in ("proven", "checked", "estimated")
    assert attrs["units"] == "dimensionless (r = g = M = 1)"
    if kind in ("table", "float64", "series", "summary", "steady"):
        assert attrs["disk"]["name"] == "euler-toy"
    if kind in ("table", "float64"):
        assert attrs["method"] == "heun"
    # float64 number columns, booleans kept, text kept
    for name in r.column_names:
        col = df[name]
        if name in r.text_columns:
            assert all(isinstance(x, str) for x in col)  # object, or pandas 3's str dtype
        elif any(isinstance(v, bool) for v in r.column(name)):  # stable, lifts_off, resonant
            assert all(isinstance(x, bool | np.bool_) or x is None for x in col)
        else:
            assert col.dtype == np.float64, name
    exact = r.to_pandas(exact=True)
    num = [c for c in r.numeric_columns if not any(isinstance(v, bool) for v in r.column(c))]
    assert all(isinstance(x, mpmath.mpf) for c in num for x in exact[c] if x is not None)


@pytest.mark.parametrize("kind", KINDS)
def test_missing_pandas_names_the_extra(results, kind, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now raises ImportError
    with pytest.raises(
        ImportError, match=r"to_pandas needs pandas.*pip install 'heundisk\[pandas\]'"
    ):
        results[kind].to_pandas()


def test_table_columns_rows_and_numpy_are_the_printed_values(results):
    t = results["table"]
    assert isinstance(t, Rows) and t.column_names == ("theta", "b", "db_dtheta", "v0")
    rows = list(t)
    assert (
        len(rows) == 3
        and rows[1].b == t.b[1]
        and rows[1] == tuple(c[1] for c in (t.theta, t.b, t.db_dtheta, t.v0))
    )
    for row, printed in zip(t.to_numpy(), t.rows(), strict=True):
        assert list(row) == [float(x) for x in printed]


def test_float64_table_of_any_shape_is_ravelled():
    grid = np.linspace(0.2, 1.5, 6).reshape(2, 3)
    t = solve(TOY, grid, dps=None)
    assert isinstance(t, Float64Table) and len(t) == 6
    a = t.to_numpy()
    assert a.shape == (6, 4) and np.array_equal(a[:, 0], grid.ravel())
    assert np.array_equal(a[:, 1], t.b.ravel())
    assert [r.theta for r in t] == list(grid.ravel())


def test_time_series_named_columns_and_rows(results):
    ts = results["series"]
    assert ts.column_names == (*SERIES_COLUMNS, *RATES)
    assert ts.theta is ts.columns["theta"] and ts.psi_dot is ts.columns["psi_dot"]
    assert [mpmath.nstr(t, 10) for t in ts.t] == ["0.0", "0.5", "1.5"]
    first = next(iter(ts))
    assert first.t == 0 and first.theta == ts.theta[0]
    with pytest.raises(AttributeError, match="no attribute 'thetaa'"):
        ts.thetaa  # noqa: B018
    # a copy and a pickle keep the columns (the named-column lookup does not recurse)
    assert pickle.loads(pickle.dumps(ts)).theta == ts.theta
    assert copy.deepcopy(ts).theta == ts.theta


@pytest.mark.parametrize("t", [1.5, "1.5", np.float64(1.5), np.array(1.5), mpmath.mpf("1.5")])
def test_a_scalar_time_gives_one_row(motion, t):
    mo = motion
    one = mo.at(t)
    ref = mo.at(["0", "1.5"])
    assert len(one) == 1
    assert [c[0] for c in one.columns.values()] == [c[1] for c in ref.columns.values()]


def test_a_negative_scalar_time_is_refused(motion):
    with pytest.raises(ParameterError, match="t must satisfy t >= 0"):
        motion.at(-1)


def test_the_issue_script_calls_len_numpy_pandas_on_every_result(motion):
    # issue 19, "Done when" (its dimensionless half, without units=): one state by keyword,
    # solved at 20 digits and in float64, followed in time (the fixture's Motion of STATE), and
    # the steady motions of its rolling rate at its tilt
    pytest.importorskip("pandas")
    state = InitialState(theta0="1.0", b0="1", v0="-2", theta_dot0=0)
    assert state == STATE and motion.state == state
    got = [
        solve(TOY, ["1.0", "1.2", "1.4"], solution=state, dps=20),
        solve(TOY, np.array([1.0, 1.2, 1.4]), solution=state, dps=None),
        motion.summary(),
        motion.at([0, 1]),
        steady.from_v0(TOY, state.theta0, state.v0, dps=12),
    ]
    for r in got:
        n = len(r)
        assert n >= 1
        assert r.to_numpy().shape[0] == n and r.to_numpy(dtype=object).shape[0] == n
        assert len(r.to_pandas()) == n and len(r.to_pandas(exact=True)) == n
    # the same tilts in both tables (the float64 one has the exact doubles)
    assert np.array_equal(got[0].to_numpy()[:, 0], got[1].to_numpy()[:, 0])


def test_summary_is_one_row_of_the_cli_columns(results):
    from heundisk.cli.motion import SUMMARY_KEYS

    s = results["summary"]
    assert isinstance(s, Record) and len(s) == 1
    assert s.column_names == SUMMARY_COLUMNS == SUMMARY_KEYS
    assert "kind" not in s.numeric_columns and len(s.numeric_columns) == 24
    a = s.to_numpy()[0]
    cols = s.numeric_columns
    D = s.contact_displacement
    assert a[cols.index("contact_displacement_x1")] == float(D.real)
    assert a[cols.index("contact_displacement_x2")] == float(D.imag)
    for field in ("rosette_centre", "drift_velocity"):  # the other complex fields, split alike
        z = getattr(s, field)
        x1, x2 = a[cols.index(f"{field}_x1")], a[cols.index(f"{field}_x2")]
        if z is None:
            assert np.isnan(x1) and np.isnan(x2)
        else:
            assert (x1, x2) == (float(z.real), float(z.imag))
    assert a[cols.index("lifts_off")] == 0.0 and s.lifts_off is False
    assert np.isnan(a[cols.index("time_to_end")]) and s.time_to_end is None
    df = s.to_pandas()
    assert df["kind"][0] == "nutation" and df.attrs["state"]["theta0"] == "1.0"
    assert set(df.attrs["errors"]) == set(s.errors)


def test_steady_motions_are_a_sequence_equal_to_a_list(results):
    ms = results["steady"]
    assert isinstance(ms, Sequence) and isinstance(ms, steady.SteadyMotions)
    assert len(ms) == 2 and isinstance(ms[0], steady.SteadyMotion)
    listed = list(ms)
    assert ms == listed and ms == tuple(listed) and listed == ms
    assert ms != listed[:1] and ms != [] and ms[:1] == listed[:1]
    assert isinstance(ms[:1], steady.SteadyMotions) and ms[-1] is listed[-1]
    assert ms[1] in ms and ms.index(ms[1]) == 1
    assert ms.b == [m.b for m in ms] and ms.stable == [m.stable for m in ms]
    assert sorted(m.b for m in ms) == ms.b  # the solvers sort by b
    # the numpy rows are the printed CLI cells
    for row, m in zip(ms.to_numpy(), ms, strict=True):
        cells = m.cells()
        assert list(row) == [
            float(c == "true") if c in ("true", "false") else float(c) for c in cells
        ]
    assert pickle.loads(pickle.dumps(ms)) == ms and hash(copy.deepcopy(ms)) == hash(ms)
    with pytest.raises(AttributeError):
        ms.nope  # noqa: B018


@pytest.mark.parametrize(
    "call",
    [
        lambda: steady.from_v0(TOY, "1.2", -3, dps=8),
        lambda: steady.from_circle(Disk.quarter(), "80*pi/180", 20, dps=8),
        lambda: steady.centre_of_mass_at_rest(Disk.thin(), "pi/6", dps=8),
    ],
)
def test_every_list_solver_returns_steady_motions(call):
    ms = call()
    assert isinstance(ms, steady.SteadyMotions) and len(ms) == 2
    assert ms.to_numpy().shape == (2, len(steady.COLUMNS))
    assert ms.provenance()["disk"]["name"] is not None


# ---------------------------------------------------------------------------------------------
# reprs at the digits the value carries


def test_steady_repr_shows_the_input_as_given():
    m = steady.from_b(TOY, "1.2", "0.8", dps=12)
    # the stored values are the 12-digit binary roundings: repr(mpf) shows 17 digits of them
    assert repr(m.theta) != "mpf('1.2')"
    text = repr(m)
    assert text.startswith("SteadyMotion(theta=1.2, b=0.8, v0=")
    assert "1.2000000000000455" not in text and "0.79999999999995453" not in text
    assert f"v0={mpmath.nstr(m.v0, 12)}," in text and "dps=12)" in text


def test_table_and_series_reprs_are_short_and_at_dps(results):
    t = results["table"]
    lines = repr(t).splitlines()
    assert lines[0].startswith("Table(disk='euler-toy', solution={'theta0': '1.0'")
    assert "dps=20" in lines[0] and "3 rows" in lines[0]
    # every row printed as rows() prints it: dps digits
    assert [line.split() for line in lines[2:]] == [list(r) for r in t.rows()]
    big = solve(TOY, [f"{k}/10" for k in range(1, 15)], dps=8)
    text = repr(big).splitlines()
    assert len(text) == 2 + 6 and text[5].split() == ["..."] * 4  # first three, ..., last two
    ts = results["series"]
    rows = repr(ts).splitlines()
    assert rows[0] == "TimeSeries(dps=10, 3 rows)"
    assert [r.split()[0] for r in rows[2:]] == ["0.0", "0.5", "1.5"]
    assert all(len(mpmath.nstr(v, 10).lstrip("-").replace(".", "")) <= 11 for v in ts.theta)
    summary = repr(results["summary"])
    assert summary.startswith("MotionSummary(kind='nutation', energy=")
    assert "time_to_end" not in summary  # None: left out
    steady_text = repr(results["steady"]).splitlines()
    assert steady_text[0] == "SteadyMotions(disk='euler-toy', dps=12, 2 rows)"
    assert steady_text[1].split() == list(steady.COLUMNS)


def test_format_value_rounds_to_dps_not_to_the_binary_digits():
    with mpmath.workdps(12):
        x = mpmath.mpf("1.2")
    assert format_value(x, 12) == "1.2" and format_value(x, 17) != "1.2"
    assert format_value(mpmath.inf, 5) == "inf" and format_value(None, 5) == "None"


# ---------------------------------------------------------------------------------------------
# types: solve's overloads and the method names


def _overload_hints():
    return [typing.get_type_hints(f, vars(front)) for f in typing.get_overloads(front.solve)]


def test_solve_with_dps_none_is_typed_float64_table():
    hints = _overload_hints()
    by_dps = {h["dps"]: h["return"] for h in hints}
    assert by_dps[type(None)] is Float64Table
    assert by_dps[int] is Table
    assert all(h["method"] == MethodName for h in hints)


def test_method_names_are_one_literal_of_the_registry():
    assert typing.get_args(MethodName) == tuple(REGISTRY)
    assert typing.get_type_hints(front.solve)["method"] == MethodName
    # the import-time check can fail: a name missing, an extra one, or the order changed
    with pytest.raises(MethodContractError, match="must name the same methods"):
        _check_names(("heun", "hypergeometric", "ode"), REGISTRY)
    with pytest.raises(MethodContractError):
        _check_names(("heun", "ode", "hypergeometric", "float64"), REGISTRY)
    with pytest.raises(MethodContractError):
        _check_names((*typing.get_args(MethodName), "heunn"), REGISTRY)


@pytest.mark.slow
def test_mypy_refuses_a_misspelt_method_and_types_dps_none(tmp_path):
    api = pytest.importorskip("mypy.api")
    script = tmp_path / "use.py"
    script.write_text(
        "from heundisk import Disk, solve\n"
        "reveal_type(solve(Disk.thin(), [1], dps=None))\n"
        "reveal_type(solve(Disk.thin(), [1], dps=20))\n"
        "solve(Disk.thin(), [1], method='heunn')\n"
    )
    out, _err, status = api.run([str(script), "--no-incremental", "--ignore-missing-imports"])
    assert status == 1, out
    assert 'Revealed type is "heundisk.solving.table.Float64Table"' in out
    assert 'Revealed type is "heundisk.solving.table.Table"' in out
    assert "use.py:4: error: No overload variant" in out and out.count("error:") == 1, out
