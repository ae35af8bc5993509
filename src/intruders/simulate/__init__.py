"""The stages: a bed prepared and relaxed (``bed``), intruders released on it (``release``), and
what they record: the bed's state, the trajectory, the rest rule, the status of a run, progress."""
