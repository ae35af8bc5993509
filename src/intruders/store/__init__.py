"""What outlives a results folder: kept runs, beds and datasets (``committed``), and what each
product was made from (``provenance``)."""
