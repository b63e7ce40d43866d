"""Helpers for the thin Snakemake adapters in ``workflow/scripts/``."""

from __future__ import annotations

import logging
from collections import Counter
from collections.abc import Iterator
from contextlib import contextmanager

from roughgear.errors import TALLY

__all__ = ["script_logging"]


class _Tally(logging.Handler):
    """Counts the records that carry :data:`TALLY`, by what they say happened."""

    def __init__(self) -> None:
        super().__init__(level=logging.DEBUG)
        self.counts: Counter[str] = Counter()

    def emit(self, record: logging.LogRecord) -> None:
        what = getattr(record, TALLY, None)
        if what:
            self.counts[what] += 1


@contextmanager
def script_logging(log_path: str | None) -> Iterator[logging.Logger]:
    """Send ``logging`` of the job to ``log_path``; log and re-raise any exception.

    The job's own log file gets everything from INFO up; the terminal (Snakemake's
    output) only warnings and errors, and, at the end of the job (a failed one too), one
    warning per kind of tallied event (:data:`~roughgear.errors.TALLY`) with the number of
    runs it happened in. The root logger's handlers (untouched: set aside, not closed) and
    level are those of before when the block ends.
    """
    root = logging.getLogger()
    handlers_before, level_before = root.handlers[:], root.level
    console = logging.StreamHandler()
    console.setLevel(logging.WARNING)
    tally = _Tally()
    handlers: list[logging.Handler] = [console, tally]
    if log_path:
        handlers.append(logging.FileHandler(log_path, mode="w"))
    form = logging.Formatter("%(asctime)s %(name)s %(levelname)s %(message)s")
    for handler in handlers_before:
        root.removeHandler(handler)
    for handler in handlers:
        handler.setFormatter(form)
        root.addHandler(handler)
    root.setLevel(logging.INFO)
    logger = logging.getLogger("roughgear")
    try:
        yield logger
    except Exception:
        logger.exception("job failed")
        raise
    finally:
        where = f"each run in {log_path}" if log_path else "each run at INFO"
        for what, count in sorted(tally.counts.items()):
            logger.warning("%s in %d run%s of this job (%s)", what, count, "" if count == 1 else "s", where)
        for handler in handlers:
            root.removeHandler(handler)
            handler.close()
        for handler in handlers_before:
            root.addHandler(handler)
        root.setLevel(level_before)
