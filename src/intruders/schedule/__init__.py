"""What a job asks of a machine (``cluster``: threads, MPI ranks, runtime, memory per rule),
what a study still costs (``plan``), and what remakes a damaged product (``remake``)."""
