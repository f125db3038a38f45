"""``python -m epcontact laws | curve ... | restitution ...``: the epcontact command-line tool.

The wheel bundles the project's own CLI, compiled from capi/cli/*.cpp against the same static C library as the
extension, so this is the same program as the C++ ``epcontact`` binary: same flags, same CSV, same exit codes.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Optional, Sequence


def executable() -> Path:
    """Path of the bundled epcontact binary."""
    return Path(__file__).resolve().parent / "_bin" / ("epcontact.exe" if os.name == "nt" else "epcontact")


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Runs the CLI with argv (default: sys.argv[1:]) on this process's stdin/stdout/stderr; returns its exit code."""
    args = list(sys.argv[1:] if argv is None else argv)
    path = executable()
    if not path.is_file():
        print(f"epcontact: the bundled command-line tool is missing ({path}); reinstall the wheel", file=sys.stderr)
        return 2
    sys.stdout.flush()
    sys.stderr.flush()
    # argv[0] "epcontact" so the tool's usage and --help read exactly as the C++ binary's.
    return subprocess.call(["epcontact", *args], executable=str(path))


if __name__ == "__main__":
    sys.exit(main())
