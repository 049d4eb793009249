"""nsos: the Nagel-Schreckenberg model with the overtaking strategy of Su et al., EPJ B 89 (2016)."""

from .vector_width import prefer_512_bit_vectors

prefer_512_bit_vectors()  # before anything imports numba

from ._version import __version__  # noqa: E402
from .params import MODEL_VERSION, ParameterError, Params, n_vehicles  # noqa: E402
from .simulate import CSV_COLUMNS, Record, Result, record, simulate, simulate_batch, simulate_readings  # noqa: E402
from .openroad import simulate_open  # noqa: E402
from .detect import detect  # noqa: E402


__all__ = ["MODEL_VERSION", "ParameterError", "Params", "n_vehicles", "CSV_COLUMNS", "Record", "Result",
           "record", "simulate", "simulate_batch", "simulate_readings", "simulate_open", "detect", "__version__"]
