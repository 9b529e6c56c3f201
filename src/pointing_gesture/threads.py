"""The numeric libraries' own thread pools, kept to one thread in the nodes.

The nodes' matrix work is tiny (8x8 Kalman filters, 192x192 warps), too small to gain
from threads, but OpenBLAS's idle workers spin and yield. Measured on the detector
pipeline (2 cores): 47 ms of CPU per frame with OpenBLAS's default 2 threads, 13.7 of
them system time; 27 ms with one. onnxruntime keeps its own non-spinning pool."""
from __future__ import annotations

import cv2


def limit_library_threads() -> None:
    """One thread for BLAS (through threadpoolctl, where installed; else set
    OPENBLAS_NUM_THREADS=1 in the environment, as the launch files do) and OpenCV."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        pass
    else:
        threadpool_limits(limits=1, user_api="blas")
    cv2.setNumThreads(1)
