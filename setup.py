"""Builds the compiled contact kernel (src/intruders/kernel/native) at install.

Everything else about the package is in pyproject.toml.  The kernel is a LAMMPS plugin, not a
Python extension: it is compiled by intruders.kernel.native.build against the LAMMPS wheel that
pyproject's build requirements install (the same pinned version the package runs).  Without a
C++ compiler the install goes on without it and says so; a model that asks for it then stops
with the reason (intruders.kernel.native.library_path).
"""

import importlib.util
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

NATIVE = Path(__file__).resolve().parent / "src" / "intruders" / "kernel" / "native"


def _builder():
    spec = importlib.util.spec_from_file_location("_kernel_build", NATIVE / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class BuildKernel(build_ext):
    def build_extension(self, ext):
        builder = _builder()
        target = Path(self.get_ext_fullpath(ext.name))
        try:
            record = builder.compile_kernel(target)
        except builder.KernelBuildError as error:
            print(f"intruders: the compiled contact kernel was not built: {error}")
            return
        print(f"intruders: built the contact kernel for LAMMPS {record['lammps_version']}")
        if self.inplace:
            return
        # an editable install may build elsewhere: keep a copy beside the sources as well
        local = NATIVE / target.name
        if local.resolve() != target.resolve():
            local.write_bytes(target.read_bytes())
            builder.record_path(local).write_bytes(builder.record_path(target).read_bytes())


setup(
    ext_modules=[Extension("intruders.kernel.native._contact_kernel",
                           sources=[f"src/intruders/kernel/native/{name}"
                                    for name in _builder().SOURCES])],
    cmdclass={"build_ext": BuildKernel},
)
