"""C2G2 status codes as Python exceptions."""
from . import _native

OK = 0
INVALID_ARGUMENT = 1
IO = 2
PARSE = 3
MODEL_INCOMPATIBLE = 4
OUT_OF_MEMORY = 5
CANCELLED = 6
INTERNAL = 7
NOT_READY = 8


class C2g2Error(Exception):
    """A failing C2G2 call: `status` is the C status code, the message the library's."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status


class CancelledError(C2g2Error):
    """A run stopped by Session.cancel() or by a progress callback returning True."""


class NotReadyError(C2g2Error):
    """A live stream asked for a pose it has not computed yet."""


def check(status: int) -> None:
    """Raises for a non-zero status, with the calling thread's last error message."""
    if status != OK:
        message = _native.lib().last_error_message().decode("utf-8", "replace")
        raise {CANCELLED: CancelledError, NOT_READY: NotReadyError}.get(status, C2g2Error)(status, message)
