"""``python -m intruders.kernel.native build``: compile the kernel for this environment."""

from __future__ import annotations

import argparse

from intruders.kernel.native import environment_library
from intruders.kernel.native.build import compile_kernel


def main() -> None:
    parser = argparse.ArgumentParser(
        prog="python -m intruders.kernel.native",
        description="Compile the contact kernel against this environment's LAMMPS headers "
                    f"into {environment_library()} (pip install builds it into the package).")
    parser.add_argument("action", choices=["build"], help="build the kernel")
    parser.add_argument("--compiler", default=None, help="C++ compiler (default: $CXX or g++)")
    args = parser.parse_args()
    record = compile_kernel(environment_library(), args.compiler)
    print(f"built {environment_library()} for LAMMPS {record['lammps_version']}")


if __name__ == "__main__":
    main()
