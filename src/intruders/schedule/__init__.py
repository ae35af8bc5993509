"""What a job asks of a machine (``cluster``: threads, MPI ranks, runtime, memory per rule) and
what a study still costs (``plan``)."""
