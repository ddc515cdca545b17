"""The command line's argument parser: bad input is one line and exit 2, as everywhere else.

argparse prints its whole usage block before the error; with a dozen options that buries the one
line that says what was wrong. Every sub-command's parser is of this class (``add_subparsers``
makes its parsers of the parent's class), so all of them answer the same way.
"""

from __future__ import annotations

import argparse
import sys
from typing import NoReturn


class OneLineParser(argparse.ArgumentParser):
    """:class:`argparse.ArgumentParser` whose errors are one line on stderr and exit 2."""

    def error(self, message: str) -> NoReturn:
        """``error: MESSAGE (see PROG --help)`` on stderr, the form of every other refusal of
        bad input, then exit 2."""
        sys.stderr.write(f"error: {message} (see {self.prog} --help)\n")
        sys.exit(2)
