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
