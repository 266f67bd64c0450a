"""The disk and its constants: exact values derived by hand, and every invalid input."""

from fractions import Fraction as F

import mpmath
import pytest

from heundisk import Disk, ParameterError

# gamma, delta worked out by hand from D = beta e^2 + 4 alpha (beta+1),
# gamma = (2(2+e^2)beta + 8 alpha(beta+1))/D, delta = 2 beta e / D.
HAND = {
    # thin: D = 0 + 4(1/4)(3/2) = 3/2; gamma = (2*2*(1/2) + 8(1/4)(3/2))/D = (2+3)/(3/2) = 10/3
    "thin": (F(1, 4), F(1, 2), F(0), F(10, 3), F(0)),
    # hoop: D = 4(1/2)(2) = 4; gamma = (2*2*1 + 8(1/2)(2))/4 = 12/4 = 3
    "hoop": (F(1, 2), F(1), F(0), F(3), F(0)),
    # toy: alpha = 1/4 + (1/9)/12 = 7/27; D = 1/18 + 14/9 = 29/18;
    # gamma = (19/9 + 28/9)/(29/18) = 94/29; delta = (1/3)/(29/18) = 6/29
    "euler-toy": (F(7, 27), F(1, 2), F(1, 3), F(94, 29), F(6, 29)),
    # cylinder e = 3/10: alpha = 1/4 + 9/1200 = 103/400; D = 9/200 + (103/100)(3/2) = 159/100;
    # gamma = ((2 + 9/100) + 309/100)/(159/100) = 518/159; delta = (3/10)/(159/100) = 10/53
    "cylinder": (F(103, 400), F(1, 2), F(3, 10), F(518, 159), F(10, 53)),
}


@pytest.mark.parametrize("name", sorted(HAND))
def test_preset_constants_exact(name):
    alpha, beta, e, gamma, delta = HAND[name]
    disk = Disk.preset(name)
    assert (disk.alpha, disk.beta, disk.e) == (alpha, beta, e)
    assert disk.gamma == gamma
    assert disk.delta == delta


def test_quarter_from_mint_specifications():
    disk = Disk.quarter()
    e = F(175, 1213)  # 1.75 mm / 12.13 mm
    assert disk.e == e
    assert disk.alpha == F(1, 4) + e**2 / 12
    assert disk.beta == F(1, 2)


def test_cylinder_family_reduces_to_thin_at_zero_thickness():
    assert Disk.cylinder(0) == Disk.thin()


def test_from_physical_ratio_and_units_drop_out():
    # a 2 kg ring of radius 0.5 m: I3 = M r^2, I1 = M r^2 / 2
    ring = Disk.from_physical(M=2, r="0.5", h=0, I1="0.25", I3="0.5")
    assert ring == Disk.hoop()


def test_numeric_constants_at_precision():
    toy = Disk.euler_toy()
    with mpmath.workdps(60):
        expected = mpmath.mpf(94) / 29
    got = toy.numeric(60).gamma
    with mpmath.workdps(60):
        assert abs(got - expected) < mpmath.mpf(10) ** -59
    assert mpmath.mp.dps == 15  # no global precision leaked


def test_strings_are_exact_and_floats_keep_their_rounding():
    assert Disk("0.3", "0.5", "1e-3").alpha == F(3, 10)
    assert Disk(0.3, 0.5).alpha == F(0.3) != F(3, 10)


@pytest.mark.parametrize(
    ("kwargs", "name", "fragment"),
    [
        ({"alpha": 0, "beta": "1/2"}, "alpha", "alpha > 0"),
        ({"alpha": "-1/4", "beta": "1/2"}, "alpha", "alpha > 0"),
        ({"alpha": "1/4", "beta": 0}, "beta", "beta > 0"),
        ({"alpha": "1/4", "beta": "0.6"}, "beta", "beta <= 2*alpha = 1/2"),
        ({"alpha": "1/4", "beta": "1/2", "e": "-0.1"}, "e", "e >= 0"),
        ({"alpha": "nan", "beta": "1/2"}, "alpha", "finite real number"),
        ({"alpha": "1/4", "beta": float("inf")}, "beta", "finite real number"),
        ({"alpha": "1/4", "beta": "1/2", "e": float("nan")}, "e", "finite real number"),
        ({"alpha": "quarter", "beta": "1/2"}, "alpha", "finite real number"),
        ({"alpha": True, "beta": "1/2"}, "alpha", "finite real number"),
    ],
)
def test_invalid_disks_are_rejected_with_the_parameter_named(kwargs, name, fragment):
    with pytest.raises(ParameterError) as info:
        Disk(**kwargs)
    assert info.value.name == name
    assert str(info.value).startswith(name + " must satisfy")
    assert fragment in str(info.value)


def test_triangle_inequality_boundary_is_allowed():
    lamina = Disk("1/4", "1/2")  # beta = 2 alpha: the planar lamina itself
    assert lamina.beta == 2 * lamina.alpha


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"M": 0, "r": 1, "h": 0, "I1": 1, "I3": 1}, "M"),
        ({"M": 1, "r": -1, "h": 0, "I1": 1, "I3": 1}, "r"),
        ({"M": 1, "r": 1, "h": -1, "I1": 1, "I3": 1}, "h"),
        ({"M": 1, "r": 1, "h": 0, "I1": 0, "I3": 1}, "I1"),
        ({"M": 1, "r": 1, "h": 0, "I1": 1, "I3": "-2"}, "I3"),
        ({"M": 1, "r": 1, "h": 0, "I1": 1, "I3": 3}, "beta"),
    ],
)
def test_invalid_physical_data(kwargs, name):
    with pytest.raises(ParameterError) as info:
        Disk.from_physical(**kwargs)
    assert info.value.name == name


def test_unknown_preset_and_stray_thickness():
    with pytest.raises(ParameterError, match="disk must satisfy one of cylinder"):
        Disk.preset("penny")
    with pytest.raises(ParameterError, match="only 'cylinder'"):
        Disk.preset("thin", e="0.1")
    with pytest.raises(ParameterError, match="e >= 0"):
        Disk.cylinder("-1")


def test_disk_is_immutable_and_hashable():
    disk = Disk.thin()
    with pytest.raises(AttributeError):
        disk.alpha = F(1)  # type: ignore[misc]
    assert {disk: 1}[Disk("1/4", "1/2", 0)] == 1
