"""intruders: the DEM study of cylindrical intruders released near a wall into a granular bed.

The package is in rooms by stage, each importing only from its own layer or those below it (a
test enforces it, ``tests/test_layers.py``):

0. the ground, at the top level: the vocabulary (``models`` and ``model_sections``, ``scenes``,
   ``paper``: the paper's numbers), and what everything shares (``files``: atomic writes and
   checked reads, ``safety``: what may reach LAMMPS or a path, ``statistics``: intervals and
   verdicts, ``layout``: where every product lives under the results folder, ``hashing``,
   ``world``: which MPI rank this is);
1. ``kernel``: the engine and what drives it (``lammps_input`` is the one place that writes
   LAMMPS input; ``step_bounds`` the analytic step bounds);
2. ``simulate``: the stages (``bed``, ``release``) and what they record (``bed_state``,
   ``trajectory``, ``rest``, ``status``, ``progress``);
3. ``analysis`` (aggregation, the paper's claims measured) and ``figures`` (the paper's figures,
   which of them a study draws by its scenes' names, the charts, particle snapshots);
4. ``studies``: one subpackage per study (its config section and computation), the report;
5. ``config`` (loading and checking a configuration, resolving the studies), ``store``
   (committed runs and beds, provenance) and ``schedule`` (job sizes, what a study still costs,
   what remakes a damaged file):
   what the workflow calls to put the rest together.
"""
