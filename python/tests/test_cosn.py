"""specula.cosn on arrays: every method within its stated bound of the reference, the contract
at special values, and errors as specula.Error."""
import numpy as np
import pytest

import specula
from specula import cosn

METHODS = [m["name"] for m in cosn.methods()]
GRID = np.linspace(0.0, 1.0, 20001, dtype=np.float32)


def test_methods_are_listed_once_with_their_kind():
    listed = cosn.methods()
    assert len(set(METHODS)) == len(METHODS) and "exact" in METHODS and "schlick" in METHODS
    for m in listed:
        assert m["bound_kind"] in ("certified", "estimated") and m["nominal_ns"] > 0
        assert cosn.bound_kind(m["name"]) == m["bound_kind"]
        assert m["formula"] and m["source"]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("n", [0.5, 1.0, 8.0, 64.0, 500.0, 1000.0])
def test_eval_is_within_the_bound_of_the_reference(method, n):
    y = cosn.eval(method, GRID, n)
    assert y.dtype == np.float32 and y.shape == GRID.shape
    error = np.abs(y.astype(np.float64) - cosn.reference(GRID.astype(np.float64), n)).max()
    assert error <= cosn.bound(method, n), f"{method} n={n}: error {error}"


@pytest.mark.parametrize("method", METHODS)
def test_contract_at_special_values(method):
    x = np.array([np.nan, -np.inf, -1.0, -0.0, 0.0, 1e-40, 1.0, 2.0, np.inf], dtype=np.float32)
    y = cosn.eval(method, x, 32.0)
    assert np.isfinite(y).all() and ((0 <= y) & (y <= 1)).all()
    assert (y[:6] == 0).all() and (y[6:] == 1).all()


def test_eval_keeps_the_shape_and_converts_to_float32():
    x = np.linspace(0, 1, 24).reshape(2, 3, 4)  # float64 in
    y = cosn.eval("exact", x, 4.0)
    assert y.shape == (2, 3, 4) and y.dtype == np.float32
    assert np.allclose(y, x ** 4, atol=1e-6)


def test_reference_is_pow_with_the_cosn_rule():
    x = np.array([-0.5, 0.0, 0.25, 0.5, 1.0, 3.0, np.nan])
    assert np.array_equal(cosn.reference(x, 2.0), [0, 0, 0.0625, 0.25, 1, 1, 0])


def test_errors_carry_the_library_message():
    with pytest.raises(specula.Error, match="'nope' is unknown .*schlick"):
        cosn.eval("nope", GRID, 8.0)
    with pytest.raises(specula.Error, match="10000"):
        cosn.bound("schlick", 20000.0)
