"""What the runs say: all runs of a model as one dataset (``aggregate``), the paper's claims
measured on it with intervals and verdicts (``claims``)."""
