"""The BLAS thread count of every surface training (issue 16).

SMT's COBYLA search of the Kriging hyper-parameters follows BLAS rounding: the police fuel KPLS fitted
with 1 BLAS thread instead of 2 ended at other correlation parameters, its predictions 0.5 % of the
output's spread apart, and the police KPLS surfaces (weights ``|gamma|`` ~ 1e12) carry rounding
differences of the training into their predictions. So every training (a fit, a refit, the rebuild of
a stored surface by the codec) runs with the same count, :data:`FIT_BLAS_THREADS`: a surface is the
same computation, to the bit, in this process or a pool worker, on any machine. One thread: the
parallelism is over outputs (both cores busy), and several BLAS threads per worker would
oversubscribe the cores.
"""

from __future__ import annotations

from contextlib import contextmanager

FIT_BLAS_THREADS = 1


@contextmanager
def training_threads():
    """BLAS held to :data:`FIT_BLAS_THREADS` threads inside the block."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=FIT_BLAS_THREADS, user_api="blas"):
        yield


_BLAS_LIBRARIES: list | None = None
_DEPTH = 0  # prediction blocks entered and not left (this process; the searches are single-threaded)


def _blas_libraries() -> list:
    """threadpoolctl's controllers of the loaded BLAS libraries (found once, when first needed)."""
    global _BLAS_LIBRARIES
    if _BLAS_LIBRARIES is None:
        from threadpoolctl import ThreadpoolController

        _BLAS_LIBRARIES = list(ThreadpoolController().select(user_api="blas").lib_controllers)
    return _BLAS_LIBRARIES


@contextmanager
def prediction_threads():
    """BLAS held to one thread inside the block, for the surfaces' batch predictions
    (:mod:`surrogates.kriging_predictor`): the same rounding wherever a prediction runs, and no
    threads started for products of a few hundred designs (under load on two cores, two BLAS threads
    made a police SAE search 9x slower). threadpoolctl's library controllers are set directly
    (about 10 us; its ``threadpool_limits`` context costs 350 us, as much as a batch's arithmetic).
    A block inside another costs nothing (:meth:`SurfaceSet.predict_matrix` holds one around its
    surfaces' predictions)."""
    global _DEPTH
    if _DEPTH:  # inside another prediction block (a set's surfaces, one after the other): already one
        yield
        return
    libraries = _blas_libraries()
    before = [lib.get_num_threads() for lib in libraries]
    _DEPTH += 1
    try:
        for lib, n in zip(libraries, before, strict=True):
            if n != 1:
                lib.set_num_threads(1)
        yield
    finally:
        _DEPTH -= 1
        for lib, n in zip(libraries, before, strict=True):
            if n != 1:
                lib.set_num_threads(n)
