"""What outlives a results folder: committed runs, beds and datasets (``committed``), and what each
product was made from (``provenance``)."""
