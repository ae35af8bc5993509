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

import re
from pathlib import PurePosixPath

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


def lammps_path(path: object) -> str:
    """``path`` as a word of a LAMMPS command, or :class:`UnsafeTextError`."""
    text = str(path)
    why = path_problem(text)
    if why:
        raise UnsafeTextError(f"path {text!r} cannot go into a LAMMPS command: it {why}")
    return text


def check_command(command: str) -> str:
    """One LAMMPS command: refuse control characters (a newline would start a second one)."""
    if any(ord(ch) < 32 or ord(ch) == 127 for ch in command):
        raise UnsafeTextError(f"LAMMPS command {command!r} holds a control character: one "
                              "command per line, never two")
    return command
