"""How a simulation says that it has left the physically meaningful region."""


class Diverged(RuntimeError):
    """A simulation produced a non-finite state or left its bounds; the run ends as `diverged`."""
