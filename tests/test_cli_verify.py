"""`heundisk verify`: methods, paper, and the summary; exit status 0 only when all hold."""

import contextlib
import io
import json

import pytest
from _skew import skew

from heundisk.cli import main


def test_verify_methods_passes_and_reports_per_point(capsys):
    code = main(
        [
            "verify",
            "methods",
            "--disk",
            "hoop",
            "--theta",
            "0.1,pi/2",
            "--dps",
            "25",
            "--format",
            "json",
        ]
    )
    doc = json.loads(capsys.readouterr().out)
    assert code == 0
    assert doc["meta"]["ok"] is True and doc["meta"]["min_digits"] == 25
    assert [r["digits"] for r in doc["rows"]] == [25, 25]
    assert set(doc["meta"]["backends"]["methods"]) == {"heun", "hypergeometric", "ode"}
    assert {"b_heun", "b_hypergeometric", "b_ode"} <= set(doc["rows"][0])


def test_verify_methods_exits_1_when_a_method_is_off(capsys, monkeypatch):
    skew(monkeypatch, "heun", "b1", 12)
    code = main(["verify", "methods", "--disk", "thin", "--theta", "1", "--dps", "20"])
    out = capsys.readouterr().out
    assert code == 1
    assert out.splitlines()[-1].endswith("| 12 |")


def test_table_method_all_exits_1_on_disagreement(capsys, monkeypatch):
    skew(monkeypatch, "hypergeometric", "db1", 8)
    code = main(["table", "--method", "all", "--theta", "1", "--dps", "16"])
    captured = capsys.readouterr()
    assert code == 1
    assert "methods disagree beyond --dps" in captured.err
    assert captured.out.splitlines()[1].endswith(",8")


@pytest.fixture(scope="module")
def verify_paper_run():
    """`heundisk verify paper --format json`, run once for the module: (exit status, printed
    document, the entries of the whole derivation that the command printed)."""
    from heundisk import paper

    real, derived = paper.check_paper, []

    def check_paper(dps):  # the real check, its entries kept for the tests below
        derived.append(real(dps))
        return derived[-1]

    out = io.StringIO()
    with pytest.MonkeyPatch.context() as mp, contextlib.redirect_stdout(out):
        mp.setattr(paper, "check_paper", check_paper)
        code = main(["verify", "paper", "--format", "json"])
    assert len(derived) == 1
    return code, json.loads(out.getvalue()), derived[0]


def _check_paper_from(entries, recheck=()):
    """A `check_paper` for the command line: `entries` (the whole derivation, already run), with
    the entries labelled in `recheck` checked again, now (after a test damaged them)."""
    from heundisk import paper

    def check_paper(dps):
        assert dps == 50, dps  # what the command asks for: --dps, and never below 50 for `verify`
        return [paper.check_entry(e.label, dps) if e.label in recheck else e for e in entries]

    return check_paper


def _verify_paper_json(capsys):
    code = main(["verify", "paper", "--format", "json"])
    return code, json.loads(capsys.readouterr().out)


def test_verify_paper_json(verify_paper_run):
    code, doc, _ = verify_paper_run
    assert code == 0
    assert doc["meta"]["statuses"] == {"verified": 45, "typo": 3, "wrong": 0}
    rows = doc["entries"]
    status = {e["label"]: e["status"] for e in rows}
    assert status["(19)"] == "typo" and status["(21)"] == "verified"
    assert status["ψ (§2.2)"] == "typo"  # the text's -y, where the matrix A implies +y
    assert doc["meta"]["kinds"]["definition"] == 3 and doc["meta"]["kinds"]["repeat"] == 1
    source = {e["label"]: e["source"] for e in rows}
    assert source["(21)"] == "§2.5, line 417" and source["Kane e=0 vs (8)-(10)"] == ""


def _misprint_eq8(monkeypatch):
    """Transcribe (8) with the sign of g flipped: the check must judge it wrong."""
    from heundisk.equations import kinematics as k
    from heundisk.paper import transcription

    monkeypatch.setattr(transcription, "P8", transcription.P8.subs(k.g, -k.g))


def _wrong_transcription_fails_verify_paper(capsys):
    code, doc = _verify_paper_json(capsys)
    assert code == 1
    assert doc["meta"]["statuses"] == {"verified": 44, "typo": 3, "wrong": 1}
    assert {e["label"] for e in doc["entries"] if e["status"] == "wrong"} == {"(8)"}


def _wrong_transcription_fails_verify(capsys):
    code = main(["verify", "--disk", "thin", "--theta", "1", "--dps", "20"])
    out = capsys.readouterr().out
    assert code == 1
    assert "39 verified, 3 typo, 1 wrong (of 43 printed items;" in out
    assert "at least 20 of 20 digits agree | yes |" in out


# A misprinted (8) only changes the verdict on (8) (its check alone reads the printed (8)): by
# default the derivation of the fixture stands for the other entries and (8) is checked again;
# the slow suite runs the whole derivation with the misprint.
def test_verify_paper_exits_1_on_a_wrong_transcription(capsys, monkeypatch, verify_paper_run):
    from heundisk import paper

    _misprint_eq8(monkeypatch)
    monkeypatch.setattr(paper, "check_paper", _check_paper_from(verify_paper_run[2], {"(8)"}))
    _wrong_transcription_fails_verify_paper(capsys)


def test_verify_summary_exits_1_on_a_wrong_transcription(capsys, monkeypatch, verify_paper_run):
    from heundisk import paper

    _misprint_eq8(monkeypatch)
    monkeypatch.setattr(paper, "check_paper", _check_paper_from(verify_paper_run[2], {"(8)"}))
    _wrong_transcription_fails_verify(capsys)


@pytest.mark.slow
def test_verify_paper_exits_1_on_a_wrong_transcription_whole_derivation(capsys, monkeypatch):
    _misprint_eq8(monkeypatch)
    _wrong_transcription_fails_verify_paper(capsys)


@pytest.mark.slow
def test_verify_summary_exits_1_on_a_wrong_transcription_whole_derivation(capsys, monkeypatch):
    _misprint_eq8(monkeypatch)
    _wrong_transcription_fails_verify(capsys)


@pytest.mark.slow
def test_verify_alone_prints_a_summary_of_both(capsys):
    code = main(["verify", "--disk", "euler-toy", "--theta", "1e-3,pi/6,pi/2", "--dps", "30"])
    out = capsys.readouterr().out
    assert code == 0
    row = "| paper: printed equations vs derivation | 40 verified, 3 typo, 0 wrong (of 43 printed"
    assert row in out
    assert "at least 30 of 30 digits agree | yes |" in out
