import os
import sys

# keep the numba cache out of the source tree (and shared by the test processes), one per version of the
# package as the Makefile's: numba's cache does not notice that a type's module moved
_ROOT = os.path.join(os.path.dirname(__file__), "..")
_VERSION = {}  # read, not imported: importing nsos imports numba, which reads NUMBA_CACHE_DIR then
exec(open(os.path.join(_ROOT, "src", "nsos", "_version.py")).read(), _VERSION)
os.environ.setdefault("NUMBA_CACHE_DIR", os.path.join(_ROOT, ".numba_cache", _VERSION["__version__"]))
sys.path.insert(0, os.path.dirname(__file__))
