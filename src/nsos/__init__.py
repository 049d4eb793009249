"""nsos: the Nagel-Schreckenberg model with the overtaking strategy of Su et al., EPJ B 89 (2016)."""

from .point.vector_width import prefer_512_bit_vectors

prefer_512_bit_vectors()  # before anything imports numba

from ._version import __version__  # noqa: E402
from .point.params import MODEL_VERSION, ParameterError, Params, n_vehicles  # noqa: E402
from .runs.simulation import (CSV_COLUMNS, Record, Result, TwoLaneRecord, curve_frame, record, run_points,  # noqa: E402
                         simulate, simulate_batch, simulate_readings)
from .runs.openroad import OpenResult, open_point, simulate_open  # noqa: E402
from .runs.detectors import detect, detect_seeds  # noqa: E402


__all__ = ["MODEL_VERSION", "ParameterError", "Params", "n_vehicles", "CSV_COLUMNS", "Record", "Result", "TwoLaneRecord",
           "OpenResult", "curve_frame", "record", "run_points", "simulate", "simulate_batch", "simulate_readings",
           "open_point", "simulate_open", "detect", "detect_seeds", "__version__"]
