r"""The equations of the Euler's disk, derived with sympy from the rigid body.

Submodules (each imports sympy; this package itself does not, so that
``import heundisk.equations._numeric`` stays light):

``kinematics``
    The paper's rotation A(θ, φ, ψ), the angular velocities ω, Ω, the vectors z, u, y, x.
``lagrangian``
    Kinetic and potential energy of the rigid body, and the rolling constraint derived from the
    zero velocity of the material point of the rim at the contact.
``motion``
    Lagrange–d'Alembert equations, multipliers eliminated: explicit θ̈, φ̈, ψ̈ and ẍ (the paper's
    (5)–(12)).
``reduction``
    θ as the independent variable: the explicit (b, v0) system, Eq. (21), v0(θ, b, b'), and
    the energy integral.
``transforms``
    The changes of variable to (22), the Riemann form (23) and the Heun form (24).
``steady``
    Steady motions θ̇ ≡ 0: the steady condition, the nutation ω², the critical rolling rate of
    straight rolling, the stability polynomial (generated into ``heundisk.steady._closed_forms``).
``codegen``
    Writes ``_numeric.py``: numpy and mpmath right-hand sides, importable without sympy.
``paper``
    The paper's equations as printed, and their check against the derivation.

Examples
--------
>>> import subprocess, sys
>>> code = "import sys, heundisk.equations; print('sympy' in sys.modules)"
>>> subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout
'False\n'
"""

__all__: list[str] = []
