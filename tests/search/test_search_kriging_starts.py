"""The starts of a Kriging / KPLS hyper-parameter search run as separate tasks give SMT's own serial
fit, to the bit (issue 16, :mod:`surrogates.kriging_starts`): the same correlation parameters, nugget,
likelihood, predictions and leave-one-out values, with conditioning rounds, in this process and on the
loky pool; a start that fails makes the round serial (SMT's own handling), not a different fit."""

import pickle

import numpy as np
import pytest

import surrogates.kriging_starts as ks
from surrogates.kriging import KrigingSurface, correlation_condition
from surrogates.kriging_starts import fit_searches, n_starts
from surrogates.surface_set import SurfaceSet


def _data(n=30, seed=3):
    rng = np.random.default_rng(seed)
    lower, upper = np.array([0.0, -2.0, 10.0]), np.array([1.0, 2.0, 12.0])
    X = lower + rng.random((n, 3)) * (upper - lower)
    u = (X - lower) / (upper - lower)
    Y = {"smooth": 3 + (u**2).sum(1) + 0.5 * u[:, 0] * u[:, 1], "wavy": np.sin(4 * u[:, 0]) + u[:, 2]}
    return X, Y, lower, upper


def _options(kind):
    # a low bound on the condition number: the smooth data need conditioning rounds (checked below)
    return dict(kind=kind, n_start=2, max_condition=1e6)


def _same(a: KrigingSurface, b: KrigingSurface, probe) -> None:
    assert a.hyperparameters() == b.hyperparameters()
    assert a.models_[0].optimal_rlf_value == b.models_[0].optimal_rlf_value
    np.testing.assert_array_equal(a.predict(probe), b.predict(probe))
    np.testing.assert_array_equal(a.loo_predictions(), b.loo_predictions())


@pytest.mark.parametrize("kind", ["KRG", "KPLS"])
def test_split_starts_give_the_serial_fit_to_the_bit(kind, pool):
    X, Y, lower, upper = _data()
    probe = lower + np.random.default_rng(8).random((100, 3)) * (upper - lower)
    serial = KrigingSurface(**_options(kind), lower=lower, upper=upper).fit(X, Y["smooth"])
    # the data needed conditioning (the nugget raised above SMT's default), and the bound holds
    assert serial.nugget_[0] > 1e-12
    assert correlation_condition(serial.models_[0]) <= 1e6 * (1 + 1e-6)
    for runner in (None, pool.map):
        (split, cpu), = fit_searches([KrigingSurface(**_options(kind), lower=lower, upper=upper)], X,
                                     [Y["smooth"]], runner)
        assert cpu > 0
        _same(serial, split, probe)
        _same(split, pickle.loads(pickle.dumps(split)), probe)  # a plain fitted model (no patched method)


def test_surface_set_fits_search_starts_on_the_workers(pool):
    X, Y, lower, upper = _data()
    probe = lower + np.random.default_rng(9).random((100, 3)) * (upper - lower)
    opts = {"kriging": _options("KRG")}
    methods = {"smooth": "rbf", "wavy": "kriging"}
    on_pool = SurfaceSet(methods=methods, options=opts, lower=lower, upper=upper).fit(X, Y, runner=pool.map)
    alone = KrigingSurface(**opts["kriging"], lower=lower, upper=upper).fit(X, Y["wavy"])
    _same(alone, on_pool.surfaces_["wavy"], probe)


def test_a_failed_start_makes_the_round_serial(monkeypatch):
    """A start that fails in its task (here: every second one) is not dropped from the choice: the
    round is SMT's serial search instead, so the fit is still the serial one."""
    X, Y, lower, upper = _data()
    real = ks.run_start

    def flaky(task):
        out = real(task)
        return ks.StartOutcome(None, None, out.cpu_s) if task.index % 2 else out

    monkeypatch.setattr(ks, "run_start", flaky)
    serial_rounds = []
    train_at = KrigingSurface._train_at

    def counted(self, *args):
        serial_rounds.append(args[-1])
        return train_at(self, *args)

    monkeypatch.setattr(KrigingSurface, "_train_at", counted)
    one_round = {"kind": "KRG", "n_start": 2}  # no conditioning: one round is enough here
    surface = KrigingSurface(**one_round, lower=lower, upper=upper)
    assert n_starts(surface) == 4
    (split, _), = fit_searches([surface], X, [Y["wavy"]], None)
    assert len(serial_rounds) == 1  # the round ran SMT's serial search
    serial = KrigingSurface(**one_round, lower=lower, upper=upper).fit(X, Y["wavy"])
    _same(serial, split, lower + np.random.default_rng(1).random((50, 3)) * (upper - lower))
