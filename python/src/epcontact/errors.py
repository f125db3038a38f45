"""Exceptions raised when the C library rejects a call.

Every failing epc_* call returns a negative status code and leaves a message naming the offending parameter and
value; the binding raises the class below that matches the code, with that message as str(exc). A rejected call
has modified nothing (no output array, no per-contact state), as the C ABI guarantees.

The classes also derive from the matching built-in exception (an invalid argument is a ValueError, an unknown law
a LookupError, ...), so generic Python code can catch them without knowing epcontact.
"""
from __future__ import annotations

from typing import Dict, Type

from . import _core

__all__ = [
    "EpcError", "NullPointer", "StructSize", "InvalidArgument", "UnknownLaw", "OverlapRange", "InvalidState",
    "AbiVersion", "Unsupported", "Capacity", "OutOfMemory", "NoConvergence", "InternalError", "from_status",
]


class EpcError(Exception):
    """A status code other than EPC_OK from the C library.

    Attributes: ``status`` (the EPC_ERR_* code), ``message`` (epc_last_error() of the failing call) and
    ``status_name`` (epc_status_string(status), e.g. "EPC_ERR_INVALID_ARGUMENT: ...").
    """

    status: int = 0

    def __init__(self, message: str, status: int | None = None) -> None:
        super().__init__(message)
        self.message = message
        if status is not None:
            self.status = status

    @property
    def status_name(self) -> str:
        return _core.status_string(self.status)

    def __str__(self) -> str:
        return self.message

    def __reduce__(self):
        return (type(self), (self.message, self.status))


class NullPointer(EpcError):
    """EPC_ERR_NULL_POINTER: a required pointer was NULL (the binding never passes one; kept for completeness)."""
    status = _core.ERR_NULL_POINTER


class StructSize(EpcError):
    """EPC_ERR_STRUCT_SIZE: a struct_size the library does not know."""
    status = _core.ERR_STRUCT_SIZE


class InvalidArgument(EpcError, ValueError):
    """EPC_ERR_INVALID_ARGUMENT: NaN, Inf, or a value outside its documented range."""
    status = _core.ERR_INVALID_ARGUMENT


class UnknownLaw(EpcError, LookupError):
    """EPC_ERR_UNKNOWN_LAW: no law of that name or id in this library."""
    status = _core.ERR_UNKNOWN_LAW


class OverlapRange(EpcError, ValueError):
    """EPC_ERR_OVERLAP_RANGE: overlap beyond the range the law accepts (Law.scales(R).max_overlap)."""
    status = _core.ERR_OVERLAP_RANGE


class InvalidState(EpcError, ValueError):
    """EPC_ERR_INVALID_STATE: a per-contact state value that no update could have produced."""
    status = _core.ERR_INVALID_STATE


class AbiVersion(EpcError):
    """EPC_ERR_ABI_VERSION: the requested ABI version cannot be served."""
    status = _core.ERR_ABI_VERSION


class Unsupported(EpcError):
    """EPC_ERR_UNSUPPORTED: a combination (law, effects, second body) the library rejects."""
    status = _core.ERR_UNSUPPORTED


class Capacity(EpcError, ValueError):
    """EPC_ERR_CAPACITY: a buffer of the wrong size (e.g. a state of the wrong length)."""
    status = _core.ERR_CAPACITY


class OutOfMemory(EpcError, MemoryError):
    """EPC_ERR_OUT_OF_MEMORY: allocation failed."""
    status = _core.ERR_OUT_OF_MEMORY


class NoConvergence(EpcError, RuntimeError):
    """EPC_ERR_NO_CONVERGENCE: an iterative routine (the impact integration) did not finish."""
    status = _core.ERR_NO_CONVERGENCE


class InternalError(EpcError, RuntimeError):
    """EPC_ERR_INTERNAL: a bug in the library, caught at its boundary. Please report it."""
    status = _core.ERR_INTERNAL


_BY_STATUS: Dict[int, Type[EpcError]] = {
    cls.status: cls
    for cls in (NullPointer, StructSize, InvalidArgument, UnknownLaw, OverlapRange, InvalidState, AbiVersion,
                Unsupported, Capacity, OutOfMemory, NoConvergence, InternalError)
}


def from_status(status: int, message: str) -> EpcError:
    """The exception for a status code (called by the extension); unknown codes give a plain EpcError."""
    cls = _BY_STATUS.get(status)
    return cls(message) if cls is not None else EpcError(message, status)
