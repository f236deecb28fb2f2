"""The one error a plan or a command line can raise: printed as one line, exit code 2."""

BAD_INPUT_EXIT = 2


class PlanError(Exception):
    """A bad plan, QoS variant or option. str() is the whole one-line message."""

    def __init__(self, where, key, value, problem):
        super().__init__(f"{where}: {key}: {value!r}: {problem}" if key else f"{where}: {problem}")
