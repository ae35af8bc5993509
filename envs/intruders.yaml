# Conda alternative to the README's venv: the same PyPI packages.
name: intruders
channels: [conda-forge]
dependencies:
  - python=3.11
  - pip
  - pip:
      - -e ..[test,cluster]
