import os
import sys

import pytest

sys.path.insert(0, os.environ.get("EPC_BENCH_SOURCES",
                                  os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench")))


@pytest.fixture(scope="session")
def library():
    import epc_ctypes
    return epc_ctypes.Library(os.environ["EPCONTACT_LIBRARY"])
