"""The host-side logger of the FMI tests: an fmi2CallbackFunctions whose
logger records every message (instance, status, category, text). fmpy's log
formatter keeps one process-wide proxy, so there is one recorder at a time
and `restore_print_logger` hands the proxy back to fmpy's printing logger."""

import ctypes

from fmpy import calloc, free
from fmpy.fmi1 import printLogMessage
from fmpy.fmi2 import (
    addLoggerProxy,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Error,
)

class LogRecorder:
    """Messages the FMU sent to the host logger: (instance, status, category, text)."""

    def __init__(self):
        self.records = []
        self.callbacks = None

    def clear(self):
        self.records.clear()

    def select(self, status=None, instance=None, category=None):
        return [
            r
            for r in self.records
            if (status is None or r[1] == status)
            and (instance is None or r[0] == instance)
            and (category is None or r[2] == category)
        ]

    def errors(self, instance=None):
        return self.select(status=fmi2Error, instance=instance)

    def dump(self):
        return "\n".join(f"  [{r[0]}|{r[1]}|{r[2]}] {r[3]}" for r in self.records)


_CURRENT = [None]


def _sink(env, instance_name, status, category, message):
    rec = _CURRENT[0]
    if rec is None:
        return
    dec = lambda b: b.decode("utf-8", "replace") if b else ""  # noqa: E731
    rec.records.append((dec(instance_name), status, dec(category), dec(message)))


_SINK = fmi2CallbackLoggerTYPE(_sink)  # kept alive for the whole session
_PRINT = fmi2CallbackLoggerTYPE(printLogMessage)


def make_callbacks(rec):
    cb = fmi2CallbackFunctions()
    cb.logger = _SINK
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    # replaces cb.logger by the native formatter and routes it to _SINK
    addLoggerProxy(ctypes.byref(cb))
    _CURRENT[0] = rec
    return cb


def restore_print_logger():
    """Hand the (process-wide) proxy back to fmpy's printing logger."""
    _CURRENT[0] = None
    restore = fmi2CallbackFunctions()
    restore.logger = _PRINT
    addLoggerProxy(ctypes.byref(restore))
