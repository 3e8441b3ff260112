"""Errors that bioswim reports to the user as one line: bad input (exit 2), a stop (130, 143), a full disk (1)."""

import errno

from bioswim.wording import counted

FULL_DISK_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG})  # no space, over quota, file too large


class ConfigError(ValueError):
    """Bad input: an unknown study or key, a value of the wrong type or out of range, malformed YAML."""


class Terminated(KeyboardInterrupt):
    """SIGTERM, stopping a sweep as Ctrl-C does (`bioswim.interrupts`)."""


class StudyInterrupted(Exception):
    """A study stopped by Ctrl-C or SIGTERM after its runs began: what finished was kept and aggregated."""

    def __init__(self, finished: int, planned: int, terminated: bool) -> None:
        runs = counted(planned, "run")
        super().__init__(f"interrupted: {finished} of {runs} finished; rerun the same command to resume")
        self.exit_code = 143 if terminated else 130  # 128 + SIGTERM, 128 + SIGINT


def is_full_disk(exc: BaseException) -> bool:
    """Whether an exception says the file system has no room left for what bioswim writes."""
    return isinstance(exc, OSError) and exc.errno in FULL_DISK_ERRNOS


def full_disk_text(exc: OSError) -> str:
    """What a full-disk error says, in a few words: the system's reason and the file it could not write."""
    where = f" (writing {exc.filename})" if exc.filename else ""
    return f"{(exc.strerror or 'no space left on device').lower()}{where}"


class DiskFull(Exception):
    """A study stopped by a full disk after its runs began: what finished was kept, aggregated where space allowed."""

    def __init__(self, error: OSError, finished: int, planned: int, summary_written: bool) -> None:
        summary = "their summary is written" if summary_written else "no room for all of their summary"
        super().__init__(
            f"{full_disk_text(error)}: {finished} of {counted(planned, 'run')} finished and are kept ({summary}); "
            "free some space and rerun the same command to resume"
        )
        self.exit_code = 1
