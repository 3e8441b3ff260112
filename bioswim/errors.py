"""Errors that bioswim reports to the user as one line, with exit code 2."""


class ConfigError(ValueError):
    """Bad input: an unknown study or key, a value of the wrong type or out of range, malformed YAML."""


class Terminated(KeyboardInterrupt):
    """SIGTERM, stopping a sweep as Ctrl-C does (`bioswim.interrupts`)."""


class StudyInterrupted(Exception):
    """A study stopped by Ctrl-C or SIGTERM after its runs began: what finished was kept and aggregated."""

    def __init__(self, finished: int, planned: int, terminated: bool) -> None:
        super().__init__(f"interrupted: {finished} of {planned} runs finished; rerun the same command to resume")
        self.exit_code = 143 if terminated else 130  # 128 + SIGTERM, 128 + SIGINT
