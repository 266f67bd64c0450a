"""Break one registered method on purpose, to see the checks that compare methods fail."""

import dataclasses

import flint


def skew(monkeypatch, name, field="b1", digits=20):
    """Make method `name` return `field` (b1, db1, b2, db2) off by a factor 1 + 10^-digits."""
    from heundisk.methods import REGISTRY

    cls = REGISTRY[name]
    real = cls.basis

    def off(self, disk, thetas, dps, **kwargs):
        factor = 1 + flint.arb(10) ** -digits  # at the caller's working precision
        return [
            dataclasses.replace(v, **{field: getattr(v, field) * factor})
            if getattr(v, field) is not None
            else v
            for v in real(self, disk, thetas, dps, **kwargs)
        ]

    monkeypatch.setattr(cls, "basis", off)
    # a method that sums p b1 + q b2 itself (heun's fast path) is skewed the same way: each part
    # summed alone, the skewed one scaled
    combine = getattr(cls, "combination", None)
    if combine is None:
        return

    def off_combination(self, disk, thetas, p, q, dps):
        factor = 1 + flint.arb(10) ** -digits
        one = combine(self, disk, thetas, p, 0, dps)
        two = combine(self, disk, thetas, 0, q, dps)
        if one is None:
            return None
        s = {f: (factor if f == field else 1) for f in ("b1", "db1", "b2", "db2")}
        return [
            (b1 * s["b1"] + b2 * s["b2"], d1 * s["db1"] + d2 * s["db2"])
            for (b1, d1), (b2, d2) in zip(one, two, strict=True)
        ]

    monkeypatch.setattr(cls, "combination", off_combination)
