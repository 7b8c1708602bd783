"""Response surfaces: RBF closed-form leave-one-out against brute-force refits; interpolation and
accuracy on analytic functions; Kriging through SMT; per-output sets; save/load."""

import numpy as np
import pytest

from surrogates.codec import CodecError
from surrogates.kriging import KrigingSurface
from surrogates.persistence import load, save
from surrogates.rbf import RBFSurface
from surrogates.surface_set import SurfaceSet
from surrogates.validation import leave_one_out, loo_by_refit, relative_error_pct


def branin_like(X):
    """A smooth 3-D test function (shifted so that it stays positive)."""
    return 10.0 + np.sin(X[:, 0]) * np.cos(0.5 * X[:, 1]) + 0.1 * X[:, 2] ** 2 + 0.2 * X[:, 0]


@pytest.fixture(scope="module")
def data():
    rng = np.random.default_rng(3)
    lower, upper = np.array([0.0, -3.0, 100.0]), np.array([4.0, 3.0, 104.0])
    X = lower + rng.random((50, 3)) * (upper - lower)
    Xs = X.copy()
    Xs[:, 2] -= 102.0  # the function lives around 0 in the third input; bounds test the scaling
    return X, branin_like(Xs), lower, upper


@pytest.mark.parametrize(
    "kernel, epsilon, degree",
    [
        ("cubic", None, 1),
        ("thin_plate_spline", None, 1),
        ("quintic", None, 2),
        ("gaussian", 3.0, 0),
        ("multiquadric", 1.5, 1),
        ("linear", None, 0),
    ],
)
def test_rbf_closed_form_loo_equals_brute_force(data, kernel, epsilon, degree):
    X, y, lower, upper = data
    surface = RBFSurface(kernel=kernel, epsilon=epsilon, degree=degree, lower=lower, upper=upper).fit(X, y)
    np.testing.assert_allclose(surface.loo_predictions(), loo_by_refit(surface, X, y), rtol=0, atol=1e-7)


def test_rbf_multi_output_loo_and_interpolation(data):
    X, y, lower, upper = data
    Y = np.column_stack([y, y**2])
    surface = RBFSurface(lower=lower, upper=upper).fit(X, Y)
    np.testing.assert_allclose(surface.predict(X), Y, rtol=1e-8)
    loo = surface.loo_predictions()
    np.testing.assert_allclose(
        loo[:, 1], loo_by_refit(RBFSurface(lower=lower, upper=upper), X, Y[:, 1]), atol=1e-6
    )


def test_rbf_smoothing_uses_refit(data):
    X, y, lower, upper = data
    surface = RBFSurface(smoothing=1e-3, lower=lower, upper=upper).fit(X, y)
    np.testing.assert_allclose(surface.loo_predictions(), loo_by_refit(surface, X, y), atol=1e-10)


def test_loo_estimate_tracks_true_error(data):
    """LOO RMS should be of the same order as the error on fresh points (Forrester et al. 2008, 2.3)."""
    X, y, lower, upper = data
    rng = np.random.default_rng(9)
    Xt = lower + rng.random((400, 3)) * (upper - lower)
    Xts = Xt.copy()
    Xts[:, 2] -= 102.0
    yt = branin_like(Xts)
    for surface in (RBFSurface(lower=lower, upper=upper), KrigingSurface(lower=lower, upper=upper)):
        surface.fit(X, y)
        true_rms = float(np.sqrt(np.mean((surface.predict(Xt) - yt) ** 2)))
        report = leave_one_out(surface)
        assert report.n_points == len(X)
        assert true_rms / 3 < report.rms_error < 3 * true_rms
        assert true_rms < 0.06 * np.ptp(yt)  # both surfaces are accurate on this smooth function


def test_kriging_interpolates_and_kpls_runs(data):
    X, y, lower, upper = data
    krg = KrigingSurface(lower=lower, upper=upper).fit(X, y)
    np.testing.assert_allclose(krg.predict(X), y, atol=1e-5)
    kpls = KrigingSurface(kind="KPLS", n_comp=2, lower=lower, upper=upper).fit(X, y)
    assert np.abs(kpls.predict(X) - y).max() < 0.05 * np.ptp(y)
    every = krg.loo_predictions(max_points=5)  # closed form: every point (no refits to bound)
    assert np.isfinite(every).sum() == len(X)


def test_surface_set_per_output_and_persistence(data, tmp_path):
    X, y, lower, upper = data
    Y = {"a": y, "b": 2.0 * y + 1.0}
    sset = SurfaceSet(
        methods={"a": "rbf", "b": "kriging"},
        options={"rbf": {"kernel": "thin_plate_spline"}},
        lower=lower,
        upper=upper,
    ).fit(X, Y)
    assert isinstance(sset.surfaces_["b"], KrigingSurface)
    assert sset.surfaces_["a"].kernel == "thin_plate_spline"
    pred = sset.predict(X[:5])
    np.testing.assert_allclose(pred["a"], y[:5], rtol=1e-8)
    reports = sset.validate(kriging_max_points=10)
    assert reports["b"].n_points == len(X) and reports["a"].n_points == len(X)  # both closed forms
    save(sset, tmp_path / "s")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.json", "s.npz"]
    again = load(tmp_path / "s")
    names = ["a", "b"]
    np.testing.assert_array_equal(again.predict_matrix(X[:7], names), sset.predict_matrix(X[:7], names))
    (tmp_path / "bad.json").write_text('{"x": 1}')
    with pytest.raises(CodecError, match="not a rotorstudy-data-1 file"):
        load(tmp_path / "bad")


def test_relative_error_is_eq_7_3():
    # thesis Eq. 7.3: 100 (rsm - sim) / sim
    assert relative_error_pct(np.array([101.0]), np.array([100.0]))[0] == pytest.approx(1.0)
    assert np.isnan(relative_error_pct(np.array([1.0]), np.array([0.0]))[0])


def test_refit_keeps_kriging_hyper_parameters(data):
    X, y, lower, upper = data
    sset = SurfaceSet(methods={"a": "rbf", "b": "kriging"}, lower=lower, upper=upper).fit(
        X[:40], {"a": y[:40], "b": y[:40]}
    )
    again = sset.refit(X, {"a": y, "b": y})
    np.testing.assert_allclose(again.surfaces_["b"].theta_[0], sset.surfaces_["b"].theta_[0])
    assert again.surfaces_["b"].hyper_opt == "NoOp"
    np.testing.assert_allclose(again.predict(X)["a"], y, rtol=1e-8)  # refitted on all 50 points
    np.testing.assert_allclose(again.predict(X)["b"], y, atol=1e-5)


def test_refit_nugget_floor_for_full_kriging_only(data):
    """``min_nugget`` regularises the named Kriging surfaces (the correlation matrix gets the nugget on
    its diagonal, so the refit no longer interpolates exactly); the front refinement asks it only for
    full Kriging (KRG) outputs, KPLS ones keep their own."""
    from workflows.steps.pareto import krg_nuggets

    X, y, lower, upper = data
    sset = SurfaceSet(methods={"a": "rbf", "b": "kriging", "c": "kpls"}, lower=lower, upper=upper).fit(
        X[:40], {"a": y[:40], "b": y[:40], "c": y[:40]}
    )
    floors = krg_nuggets(sset, 1e-2)
    assert floors == {"b": 1e-2} and krg_nuggets(sset, 0.0) == {}
    exact = sset.refit(X, {"a": y, "b": y, "c": y})
    smooth = sset.refit(X, {"a": y, "b": y, "c": y}, min_nugget=floors)
    assert smooth.surfaces_["b"].nugget == 1e-2 and smooth.surfaces_["c"].nugget is None
    np.testing.assert_allclose(exact.predict(X)["b"], y, atol=1e-5)
    assert np.abs(smooth.predict(X)["b"] - y).max() > 1e-4  # regularised: no longer through the data
    np.testing.assert_array_equal(smooth.predict(X)["c"], exact.predict(X)["c"])


def test_kriging_raises_the_nugget_when_smt_cannot_train(data, monkeypatch):
    """SMT's failure on a numerically singular correlation matrix ("infinite likelihood", seen once on
    the police data in a leave-one-out refit) is met by a thousandfold larger nugget, reported as
    ``nugget_``, and used again in the leave-one-out refits; past ``max_nugget`` the error says so."""
    from smt.surrogate_models import KRG

    X, y, lower, upper = data
    original = KRG.train
    seen = []

    def fragile(self):
        seen.append(self.options["nugget"])
        if self.options["nugget"] < 1e-12:
            raise RuntimeError("Cannot train the model: infinite likelihood found")
        return original(self)

    monkeypatch.setattr(KRG, "train", fragile)
    s = KrigingSurface(lower=lower, upper=upper).fit(X, y)
    assert seen[:2] == pytest.approx([100 * np.finfo(float).eps, 1e5 * np.finfo(float).eps])
    assert s.nugget_ == pytest.approx([1e5 * np.finfo(float).eps])
    np.testing.assert_allclose(s.predict(X), y, atol=1e-5 * np.ptp(y))  # still interpolates
    seen.clear()
    loo = s.loo_predictions(max_points=3)
    assert np.isfinite(loo).all() and seen == []  # closed form on the trained factors: no refit
    with pytest.raises(RuntimeError, match="max_nugget"):
        KrigingSurface(lower=lower, upper=upper, max_nugget=1e-13).fit(X, y)


def test_kriging_warns_when_the_correlation_parameters_sit_at_a_bound(data):
    """Correlation parameters fixed at SMT's lower bound (1e-6) make a near-constant correlation that
    no longer interpolates: the surface says so; trained ones on smooth data do not warn."""
    X, y, lower, upper = data
    fitted = KrigingSurface(lower=lower, upper=upper).fit(X, y)
    assert fitted.warnings_ == [None]
    flat = KrigingSurface(lower=lower, upper=upper, hyper_opt="NoOp", theta0=[1e-6] * 3).fit(X, y)
    assert "lower bound" in flat.warnings_[0]
    assert np.abs(flat.predict(X) - y).max() > 1e3 * np.abs(fitted.predict(X) - y).max()  # it smooths


# -- one interface, stored as data ---------------------------------------------------------------------
SURFACES = {
    "rbf-cubic": lambda lo, hi: RBFSurface(lower=lo, upper=hi),
    "rbf-tps": lambda lo, hi: RBFSurface(kernel="thin_plate_spline", lower=lo, upper=hi),
    "rbf-gaussian": lambda lo, hi: RBFSurface(kernel="gaussian", epsilon=2.0, lower=lo, upper=hi),
    "rbf-smoothed": lambda lo, hi: RBFSurface(kernel="multiquadric", epsilon=1.5, smoothing=1e-3),
    "kriging": lambda lo, hi: KrigingSurface(lower=lo, upper=hi),
    "kriging-linear-matern": lambda lo, hi: KrigingSurface(poly="linear", corr="matern52", nugget=1e-9),
    "kpls": lambda lo, hi: KrigingSurface(kind="KPLS", n_comp=2, lower=lo, upper=hi),
}


def _assert_same(a, b, rtol=1e-12):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape
    assert np.array_equal(np.isnan(a), np.isnan(b)) and np.isfinite(a).any()
    np.testing.assert_allclose(a, b, rtol=rtol, atol=rtol * np.nanmax(np.abs(a)))


@pytest.mark.parametrize("name", sorted(SURFACES))
def test_a_reloaded_surface_predicts_as_before(name, data, tmp_path):
    """Saved as training data plus options and learned hyper-parameters (JSON + npz, no pickle) and
    rebuilt on load: predictions, leave-one-out predictions and refits equal those before (1e-12)."""
    X, y, lower, upper = data
    surface = SURFACES[name](lower, upper).fit(X[:40], y[:40])
    save(surface, tmp_path / "s")
    again = load(tmp_path / "s")
    assert type(again) is type(surface) and again.get_params().keys() == surface.get_params().keys()
    rng = np.random.default_rng(11)
    probe = lower + rng.random((200, 3)) * (upper - lower)
    _assert_same(again.predict(probe), surface.predict(probe))
    assert again.hyperparameters() == surface.hyperparameters()
    assert again.warnings_ == surface.warnings_
    _assert_same(again.loo_predictions(max_points=4, seed=1), surface.loo_predictions(max_points=4, seed=1))
    _assert_same(again.refit(X, y).predict(probe), surface.refit(X, y).predict(probe))


def test_a_reloaded_multi_output_kriging_keeps_each_columns_hyper_parameters(data, tmp_path):
    X, y, lower, upper = data
    Y = np.column_stack([y, np.cos(X[:, 0]) * X[:, 1]])
    surface = KrigingSurface(lower=lower, upper=upper).fit(X[:30], Y[:30])
    assert surface.theta_[0] != surface.theta_[1]
    save(surface, tmp_path / "s")
    again = load(tmp_path / "s")
    _assert_same(again.predict(X[30:]), surface.predict(X[30:]))
    assert again.predict(X[30:]).shape == (20, 2)


def test_kriging_refit_with_fixed_hyper_parameters_is_smts_noop_model(data):
    """``refit`` keeps the trained correlation parameters: the same as SMT's KRG trained with those
    parameters and ``hyper_opt='NoOp'`` on the new (scaled) data (an independent construction)."""
    from smt.surrogate_models import KRG

    X, y, lower, upper = data
    surface = KrigingSurface(lower=lower, upper=upper).fit(X[:35], y[:35])
    refitted = surface.refit(X, y)
    assert refitted.theta_ == surface.theta_ and refitted.hyper_opt == "NoOp"
    m = KRG(theta0=surface.theta_[0], hyper_opt="NoOp", print_global=False, n_start=5, seed=41)
    m.set_training_values((X - lower) / (upper - lower), y)
    m.train()
    probe = lower + np.random.default_rng(5).random((50, 3)) * (upper - lower)
    _assert_same(refitted.predict(probe), m.predict_values((probe - lower) / (upper - lower)).ravel())


def test_rbf_reload_matches_scipy_rbf_interpolator(data, tmp_path):
    """The rebuilt RBF is scipy's RBFInterpolator on the unit-cube data (independent construction)."""
    from scipy.interpolate import RBFInterpolator

    X, y, lower, upper = data
    save(RBFSurface(kernel="quintic", degree=2, lower=lower, upper=upper).fit(X, y), tmp_path / "s")
    again = load(tmp_path / "s")
    probe = lower + np.random.default_rng(6).random((60, 3)) * (upper - lower)
    reference = RBFInterpolator((X - lower) / (upper - lower), y, kernel="quintic", degree=2)
    _assert_same(again.predict(probe), reference((probe - lower) / (upper - lower)))


def test_every_surface_has_one_interface():
    """Keyword constructor arguments stored as given (no logic in ``__init__``: a bad option fails at
    ``fit``); ``fit`` returns self; learned attributes end in ``_``; one ``loo_predictions`` and
    ``refit`` signature."""
    import inspect

    from surrogates.surface import Surface

    signatures = set()
    for cls in (RBFSurface, KrigingSurface):
        assert issubclass(cls, Surface)
        unfitted = cls()
        assert not [k for k in vars(unfitted) if k.endswith("_")]
        assert unfitted.get_params() == {k: getattr(unfitted, k) for k in unfitted.get_params()}
        signatures.add(
            (str(inspect.signature(cls.loo_predictions)), str(inspect.signature(cls.refit)).split(" ->")[0])
        )
    assert len(signatures) == 1
    bad = RBFSurface(kernel="no-such-kernel")  # accepted by the constructor ...
    X = np.random.default_rng(0).random((10, 2))
    with pytest.raises(ValueError, match="kernel"):
        bad.fit(X, X[:, 0])  # ... refused by fit
    assert RBFSurface().fit(X, X[:, 0]).hyperparameters() == {}


def test_no_type_branching_on_surrogates_outside_the_package():
    """Callers use the interface: no ``isinstance`` on a surface class and no probing for learned
    attributes (``theta_``, ``nugget_``, ``warnings_``) outside ``surrogates/``."""
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    pattern = re.compile(
        r"isinstance\([^)]*(RBFSurface|KrigingSurface|Surface\b)|"
        r"(hasattr|getattr)\([^)]*[\"'](theta_|nugget_|warnings_|models_|model_)[\"']"
    )
    hits = [
        f"{path.relative_to(root)}:{n}"
        for folder in ("workflows", "simulators")
        for path in sorted((root / folder).rglob("*.py"))
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if pattern.search(line)
    ]
    assert hits == []


def test_rbf_loo_of_outputs_on_the_same_designs_inverts_once(data, monkeypatch):
    """Outputs fitted on the same designs share the interpolation system's inverse (one inversion for
    both); a surface on other designs or with another kernel gets its own, never a stale one: every
    LOO still equals the brute-force refits."""
    import surrogates.rbf as rbf

    X, y, lower, upper = data
    inversions = []
    real_inv = np.linalg.inv
    monkeypatch.setattr(rbf.np.linalg, "inv", lambda a: inversions.append(a.shape) or real_inv(a))
    cases = [(X, y, "cubic"), (X, y**2, "cubic"), (X[:40], y[:40], "cubic"), (X[:40], y[:40], "quintic"),
             (X, 2.0 * y, "cubic")]
    for Xc, yc, kernel in cases:
        surface = RBFSurface(kernel=kernel, lower=lower, upper=upper).fit(Xc, yc)
        expected = loo_by_refit(RBFSurface(kernel=kernel, lower=lower, upper=upper), Xc, yc)
        np.testing.assert_allclose(surface.loo_predictions(), expected, rtol=0, atol=1e-6)
    assert len(inversions) == 4  # the second output on the first designs reused the first inverse
