"""C = 2(γ − 2 − δ²) = 32 α β (β+1)/D² > 0: b2 carries a logarithm for every physical disk."""

from fractions import Fraction

from hypothesis import given
from hypothesis import strategies as st

from heundisk import PRESETS, Disk
from heundisk.frobenius import log_coefficient, log_coefficients_exact

fracs = st.fractions(min_value=Fraction(1, 1000), max_value=10, max_denominator=1000)


@given(
    fracs,
    st.fractions(min_value=Fraction(1, 1000), max_value=1),
    st.fractions(0, 5, max_denominator=1000),
)
def test_closed_form_and_positive(alpha, ratio, e):
    disk = Disk(alpha, 2 * alpha * ratio, e)  # 0 < beta <= 2 alpha
    C = log_coefficient(disk)
    a, b = disk.alpha, disk.beta
    assert 32 * a * b * (b + 1) / disk.D**2 == C
    assert C > 0


def test_forced_by_recurrence_for_presets():
    # n = 2 of the d-recurrence: 0 = 2δ d1 + (4γ − 8) d0 − 2C c0 with d1 = −2δ
    for make in PRESETS.values():
        disk = make()
        C, d = log_coefficients_exact(disk.gamma, disk.delta, 3)
        assert 2 * disk.delta * d[1] + (4 * disk.gamma - 8) * d[0] - 2 * C == 0
        assert C == log_coefficient(disk) > 0
