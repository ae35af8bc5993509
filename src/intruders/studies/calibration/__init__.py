"""The calibration study: its config section (``section``) and its computation (``analysis``)."""
