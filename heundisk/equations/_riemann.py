"""The exponents of (22) at z = 0, 1, infinity -- GENERATED, do not edit.

Written by ``scripts/generate_riemann.py`` from the sympy derivation
(:func:`heundisk.equations.transforms.riemann_exponents`: the Lagrangian, the reduction to (21),
the change of variable z = (1 + i cot theta)/2 and the indicial equations), which takes tens of
seconds; :func:`heundisk.equations.transforms.stored_riemann_exponents` reads this file back.
Each exponent is stored as the ``sympy.srepr`` of the exact expression in the symbols ``gamma``
and ``delta`` (its ``str`` in the comment above it). A slow test checks that the file is current;
its last line, the digest of the derivation (:mod:`heundisk.equations.stamp`), a fast one.
"""

__all__ = ["EXPONENTS"]

EXPONENTS = {
    '0': (
        # 3/4 - sqrt(-4*I*delta - 4*gamma + 9)/4
        "Add(Rational(3, 4), Mul(Integer(-1), Rational(1, 4), Pow(Add(Mul(Integer(-1), Integer(4), I, Symbol('delta')), Mul(Integer(-1), Integer(4), Symbol('gamma')), Integer(9)), Rational(1, 2))))",
        # sqrt(-4*I*delta - 4*gamma + 9)/4 + 3/4
        "Add(Mul(Rational(1, 4), Pow(Add(Mul(Integer(-1), Integer(4), I, Symbol('delta')), Mul(Integer(-1), Integer(4), Symbol('gamma')), Integer(9)), Rational(1, 2))), Rational(3, 4))",
    ),
    '1': (
        # 3/4 - sqrt(4*I*delta - 4*gamma + 9)/4
        "Add(Rational(3, 4), Mul(Integer(-1), Rational(1, 4), Pow(Add(Mul(Integer(4), I, Symbol('delta')), Mul(Integer(-1), Integer(4), Symbol('gamma')), Integer(9)), Rational(1, 2))))",
        # sqrt(4*I*delta - 4*gamma + 9)/4 + 3/4
        "Add(Mul(Rational(1, 4), Pow(Add(Mul(Integer(4), I, Symbol('delta')), Mul(Integer(-1), Integer(4), Symbol('gamma')), Integer(9)), Rational(1, 2))), Rational(3, 4))",
    ),
    'infinity': (
        # -2
        'Integer(-2)',
        # 0
        'Integer(0)',
    ),
}


# derivation sources sha256: c11096a6691f34bd9e7500c648a0d6c9f15c17bdfc0c02d226093a4b67d66d72
