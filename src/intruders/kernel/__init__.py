"""The simulation kernel: the engine and what drives it, independent of any study.

``engine`` loads LAMMPS, ``lammps_input`` is the one place that writes its input (with
``contact_law`` for the contact coefficients and ``clumps`` for the rigid intruders),
``simulation`` runs it in process, ``parallel`` gives ranks, ``restart`` checkpoints a run.
Stages (``intruders.simulate.bed``, ``intruders.simulate.release``) build on it; nothing here
imports a study.
"""
