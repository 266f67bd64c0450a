"""The methods that solve Eq. (21), behind one contract (:mod:`.base`) and one registry.

:data:`REGISTRY` maps a name to its class; :func:`get` returns an instance. Adding a method is
one module and one line here (``docs/developing.md``).

Examples
--------
>>> sorted(REGISTRY)
['float64', 'heun', 'hypergeometric', 'ode']
>>> get("float64").guarantee, get("heun").float64_method
('estimated', 'float64')
>>> get("heun").guarantee
'proven'

:data:`MethodName` is the same names as a ``typing.Literal``, so that a type checker refuses a
misspelt one (``solve(..., method="heunn")``):

>>> from typing import get_args
>>> get_args(MethodName) == tuple(REGISTRY)
True
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Literal, get_args

from ..errors import MethodContractError, ParameterError
from .base import GUARANTEES, BasisValues, Domain, Method, Start, StateValues
from .float64 import Float64Method
from .heun import HeunMethod
from .hypergeometric import HypergeometricMethod
from .ode import OdeMethod

__all__ = [
    "BALL_METHODS",
    "GUARANTEES",
    "REGISTRY",
    "BasisValues",
    "Domain",
    "Method",
    "MethodName",
    "Start",
    "StateValues",
    "get",
]

MethodName = Literal["heun", "hypergeometric", "ode", "float64"]
"""The name of a registered method, for type checkers: the keys of :data:`REGISTRY`, in order."""

REGISTRY: dict[MethodName, type[Method]] = {
    "heun": HeunMethod,
    "hypergeometric": HypergeometricMethod,
    "ode": OdeMethod,
    "float64": Float64Method,
}


def _check_names(names: tuple[str, ...], registry: Mapping[MethodName, type[Method]]) -> None:
    """Refuse a :data:`MethodName` that does not list the registry's names, in its order.

    One list of names: checked on import, so that a method cannot be registered without its
    name reaching the type checker, nor the reverse.
    """
    if names != tuple(registry) or any(c.name != n for n, c in registry.items()):
        raise MethodContractError(
            f"MethodName {names} and REGISTRY {tuple(registry)} (and each class's name) must "
            "name the same methods in the same order"
        )


_check_names(get_args(MethodName), REGISTRY)

#: The methods that compute in balls at any ``dps`` (all but the float64 one, ``dps=None``'s).
BALL_METHODS: tuple[MethodName, ...] = tuple(
    name for name, cls in REGISTRY.items() if cls.precision == "balls"
)


def get(name: str) -> Method:
    """The method registered as `name`.

    Raises
    ------
    ParameterError
        For a name not in :data:`REGISTRY`.
    """
    if name not in REGISTRY:
        raise ParameterError("method", repr(name), "one of " + ", ".join(REGISTRY))
    return REGISTRY[name]()
