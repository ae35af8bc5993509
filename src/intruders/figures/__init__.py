"""Drawing: the paper's figures (``paper_figures``), the studies' charts (``charts``), particle
snapshots and the bed (``particles``); the reports' Markdown tables (``tables``); which figures a
study draws, by its scenes' names (``choice``)."""
