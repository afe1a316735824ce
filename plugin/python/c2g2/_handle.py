"""Owning wrappers of C handles, shared by the object classes."""
import ctypes
import os
from typing import Optional, TypeVar, Union

from . import _native
from .errors import check

# What the binding takes for a file path.
PathLike = Union[str, os.PathLike]
H = TypeVar("H", bound="Handle")


class Handle:
    """Owns one C handle; `close()` (or the garbage collector) destroys it once."""

    _destroy = None  # the name of the C destroy function, set by subclasses

    def __init__(self, handle: Optional[int]) -> None:
        self._handle = ctypes.c_void_p(handle)

    @property
    def _as_parameter_(self):
        if not self._handle:
            raise ValueError("%s is closed" % type(self).__name__)
        return self._handle

    def _get(self, function, ctype):
        """The value a C getter `function(handle, &out)` stores (raises on failure)."""
        value = ctype()
        check(getattr(_native.lib(), function)(self, ctypes.byref(value)))
        return value.value

    def close(self) -> None:
        if self._handle:
            getattr(_native.lib(), self._destroy)(self._handle)
            self._handle = ctypes.c_void_p()

    def __enter__(self: H) -> H:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass


def names(count_function, name_function, *owner):
    """The strings of an indexed list: count_function(*owner, &n), name_function(*owner, i, &name)."""
    lib = _native.lib()
    n = ctypes.c_int32()
    check(getattr(lib, count_function)(*owner, ctypes.byref(n)))
    result = []
    for i in range(n.value):
        name = ctypes.c_char_p()
        check(getattr(lib, name_function)(*owner, i, ctypes.byref(name)))
        result.append(name.value.decode())
    return result


def out_handle():
    """An out-parameter for a C function that creates a handle."""
    return ctypes.c_void_p()


def floats(values):
    """A ctypes float array (and its length) from a sequence of numbers."""
    array = (ctypes.c_float * len(values))(*values)
    return array, len(values)


def copy_array(function, ctype, *args):
    """A list from a C function of the "query the count, then fill" protocol:
    function(*args, dst, capacity, &written)."""
    fn = getattr(_native.lib(), function)
    n = ctypes.c_size_t()
    check(fn(*args, None, 0, ctypes.byref(n)))
    buf = (ctype * n.value)()
    check(fn(*args, buf, n.value, ctypes.byref(n)))
    return list(buf)


def copy_bytes(function, *args):
    """bytes from a C function of the same protocol with a void* buffer."""
    fn = getattr(_native.lib(), function)
    n = ctypes.c_size_t()
    check(fn(*args, None, 0, ctypes.byref(n)))
    buf = ctypes.create_string_buffer(n.value)
    check(fn(*args, buf, n.value, ctypes.byref(n)))
    return buf.raw[: n.value]


def text(value):
    """UTF-8 bytes for a str path or name (None stays None)."""
    return None if value is None else value.encode("utf-8")
