"""One BLAS thread for the panel solve's dense algebra (the tangency matrix's LU factors and solves).

The solve's matrices are small (N/2 ~ 1 000 with the mirror split), the machine's two cores are usually
both busy (the evaluation pool runs two workers) and OpenBLAS' threads spin while they wait for a
core: measured on the 2-core machine at a load average of 22, the LU of a 1056 x 1056 matrix took
0.15 s CPU / 0.79 s wall with OpenBLAS' default 2 threads and 0.027 s CPU / 0.15 s wall with one
(docs/fuselage.md, "Speed"). threadpoolctl (a project dependency) sets the count for the block only.
"""

from __future__ import annotations

from contextlib import contextmanager

PANEL_BLAS_THREADS = 1


@contextmanager
def panel_blas_threads():
    """BLAS held to :data:`PANEL_BLAS_THREADS` threads inside the block (restored after it)."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=PANEL_BLAS_THREADS, user_api="blas"):
        yield
