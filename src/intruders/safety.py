"""What text may reach LAMMPS or the file system: explicit patterns, checked at both ends.

LAMMPS reads each command as one line of its input language: ``#`` starts a comment, ``$x`` and
``${x}`` substitute variables, quotes group words, and ``shell`` runs a program.  A config string
that carried a newline, a ``$`` or a quote into a command could therefore change or add a command.
So every name and path that comes from config is checked against a pattern here, at config load
(:mod:`intruders.config`, naming the key), and again where commands are written
(:mod:`intruders.kernel.lammps_input`) and fed (:mod:`intruders.kernel.simulation`): the
second check is a guard against a path built elsewhere, not the place users meet errors.
"""

from __future__ import annotations

import os
import re
from pathlib import Path, PurePosixPath

#: a model name: also a Snakemake wildcard and a folder under results/
MODEL_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")
#: a scene or intruder label (a dot is allowed: ``single_x0_11.25cm``); never ``.`` or ``..``
SCENE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")
#: the longest model, scene or label name: a run's path holds two names, a seed and suffixes,
#: under a file-name limit of 255 bytes per component on the usual file systems
NAME_MAX_CHARS = 64
#: a path that LAMMPS reads as one word: no whitespace, control characters, ``$ # ' " ; & |``
PATH = re.compile(r"[A-Za-z0-9_./+=:,@%~-]+")
#: accelerator suffixes LAMMPS knows (``suffix`` command); anything else is refused
ENGINE_SUFFIXES = ("omp", "opt", "intel", "gpu", "kk")


class UnsafeTextError(ValueError):
    """Text that must not reach LAMMPS or a path: the message says what and why."""


def name_problem(value: object, pattern: re.Pattern[str] = SCENE_NAME) -> str | None:
    """Why ``value`` is not a name of ``pattern`` (None when it is)."""
    if not isinstance(value, str):
        return "must be a string"
    if len(value) > NAME_MAX_CHARS:
        return (f"is {len(value)} characters long: at most {NAME_MAX_CHARS} (a name becomes "
                "folder and file names, whose length the file system bounds)")
    if not pattern.fullmatch(value):
        return (f"must match {pattern.pattern} (letters, digits, '_', '-'"
                f"{', ' + repr('.') if '.' in pattern.pattern else ''}; starting with a letter "
                "or digit)")
    return None


def path_problem(value: object) -> str | None:
    """Why ``value`` is not a safe path (None when it is): one word, no ``..`` component."""
    if not isinstance(value, str) or not value:
        return "must be a non-empty string"
    if not PATH.fullmatch(value):
        return ("must be one word of letters, digits and _ . / + = : , @ % ~ - (no whitespace, "
                "control characters, quotes, $, #, ; or |)")
    if ".." in PurePosixPath(value).parts:
        return "must not contain a '..' component"
    return None


#: folders of the operating system that a results folder may not be in or be (the jobs run as
#: root on the machines here, so a results folder there would overwrite the system's files);
#: ``/lib*`` stands for the top-level library folders (:data:`LIBRARY_FOLDER`)
SYSTEM_FOLDERS = ("/etc", "/usr", "/bin", "/sbin", "/lib*", "/boot", "/dev", "/proc", "/sys",
                  "/var")
#: the names of the top-level library folders: lib, lib32, lib64, libx32
LIBRARY_FOLDER = re.compile(r"lib(32|64|x32)?")
#: folders under a system folder that are for anyone's files (``/var/tmp``: temporary files
#: that outlive a reboot)
OPEN_FOLDERS = ("/var/tmp",)


def system_folder(path: Path) -> str | None:
    """The system folder (:data:`SYSTEM_FOLDERS`, or ``/`` itself) that the absolute ``path``
    is or lies in, None where it is none's (or lies in one of :data:`OPEN_FOLDERS`)."""
    parts = path.parts
    if len(parts) < 2:
        return "/"
    top = f"/{parts[1]}"
    if any(path == Path(open_) or Path(open_) in path.parents for open_ in OPEN_FOLDERS):
        return None
    if top in SYSTEM_FOLDERS or LIBRARY_FOLDER.fullmatch(parts[1]):
        return top
    return None


def results_dir_problem(value: str) -> str | None:
    """Why the results folder ``value`` may not hold products (None where it may): a link
    that leads nowhere, or a folder that is (or, once every link is followed, lands in) a system
    folder.  Relative paths are taken from the working directory, as the jobs take them; a
    folder outside the checkout (a cluster's scratch, /tmp) is fine."""
    path = Path(value)
    for link in (path, *path.parents):
        if link.is_symlink() and not link.exists():
            return (f"{link} is a link to {os.readlink(link)}, which does not exist: make the "
                    "folder it should lead to, or name another")
    resolved = path.resolve()
    where = system_folder(resolved)
    if where is not None:
        landing = "" if str(resolved) == str(path) else f" (it resolves to {resolved})"
        return (f"lies in the system folder {where}{landing}: products go to a folder of your "
                f"own (refused: / and {', '.join(SYSTEM_FOLDERS)}, but for "
                f"{', '.join(OPEN_FOLDERS)})")
    return None


def lammps_path(path: object) -> str:
    """``path`` as a word of a LAMMPS command, or :class:`UnsafeTextError`."""
    text = str(path)
    why = path_problem(text)
    if why:
        raise UnsafeTextError(f"path {ascii(text)} cannot go into a LAMMPS command: it {why}")
    return text


def check_command(command: str) -> str:
    """One LAMMPS command: refuse control characters (a newline would start a second one)."""
    if any(ord(ch) < 32 or ord(ch) == 127 for ch in command):
        raise UnsafeTextError(f"LAMMPS command {ascii(command)} holds a control character: one "
                              "command per line, never two")
    return command
