# The light jobs (aggregate, bed_history, figures, report, ladder, stability map, publishing) under
# `--sdm conda`: conda-forge only, no pip, no engine.  The `intruders` package itself comes from
# the repository's src/ (the workflow puts it on PYTHONPATH).
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - numpy>=1.26
  - scipy>=1.15
  - markdown>=3.5
  - tabulate>=0.9
  - xarray>=2024.1
  - netcdf4>=1.6
  - matplotlib-base>=3.8
  - pyyaml>=6
  - jsonschema>=4
