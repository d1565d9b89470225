"""The cos^n methods on numpy arrays: cosn(x, n) = x^n for x > 0, else 0.

    from specula import cosn
    cosn.methods()                        # name, formula, source, bound_kind, nominal_ns
    y = cosn.eval("exp2-poly-mid", x, 64.0)
    err = abs(y - cosn.reference(x, 64.0)).max()   # <= cosn.bound("exp2-poly-mid", 64.0)
"""
from ._core.cosn import bound, bound_kind, eval, methods, reference  # noqa: A004 (eval)

__all__ = ["bound", "bound_kind", "eval", "methods", "reference"]
