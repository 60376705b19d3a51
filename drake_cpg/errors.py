"""The one error type that public entry points raise for bad input."""


class InputError(ValueError):
    """Malformed or out-of-range input: the message names the problem in one line.

    The CLI prints it on stderr and exits 2; the Python API lets it propagate.
    """
