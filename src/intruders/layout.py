"""Where every product lives under the results folder (``results_dir``): the one module that
spells the layout.  The rules, the planner, the job sizing and the committed-run code all ask it.

Each method takes the DAG's wildcards and defaults to their placeholders, so a rule's output is
``LAYOUT.run()`` (``results/{model}/runs/{scene}/seed{seed}.nc``) and a concrete file
``LAYOUT.run("tiny", "twins", 1)``; :func:`parse_run` reads a run file's path back.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

#: the results folder when the config names none
DEFAULT_RESULTS = "results"
#: where finished runs are committed in the repository when ``committed_runs`` names no other
#: folder (``<model>/<scene>/seed<N>.nc``: intruders.store.committed)
COMMITTED_RUNS_DIR = "inputs/runs"


@dataclass(frozen=True)
class Layout:
    root: str = DEFAULT_RESULTS

    @classmethod
    def of(cls, config: dict) -> Layout:
        """The layout a config's ``results_dir`` gives."""
        return cls(str(config.get("results_dir", DEFAULT_RESULTS)))

    def under(self, path: str) -> str:
        """Any path under the results folder, wildcards left as they are."""
        return f"{self.root}/{path}"

    def run(self, model: str = "{model}", scene: str = "{scene}", seed: object = "{seed}") -> str:
        """One release's trajectory file."""
        return f"{self.root}/{model}/runs/{scene}/seed{seed}.nc"

    def runs_dir(self, model: str) -> Path:
        """The folder holding a model's run files (``<scene>/seed<N>.nc``)."""
        return Path(self.root, model, "runs")

    def snapshots(self, model: str = "{model}", scene: str = "{scene}",
                  seed: object = "{seed}") -> str:
        return f"{self.root}/{model}/snapshots/{scene}/seed{seed}"

    def bed(self, model: str = "{model}", seed: object = "{seed}", name: str = "") -> str:
        """A file of a bed (``poured.data``, ``relaxed.data``, ``bed_state.json``, ...)."""
        return f"{self.root}/{model}/beds/seed{seed}/{name}"

    def beds_dir(self, model: str) -> Path:
        """The folder holding a model's beds (``seed<N>/``)."""
        return Path(self.root, model, "beds")

    def dataset(self, model: str = "{model}") -> str:
        """All runs of a model's default study, aggregated."""
        return f"{self.root}/{model}/dataset.nc"

    def ladder_dataset(self, model: str = "{model}") -> str:
        return f"{self.root}/ladder/{model}/dataset.nc"

    def figure(self, model: str = "{model}", name: str = "{name}") -> str:
        return f"{self.root}/{model}/figures/{name}"

    def benchmark(self, model: str, rule: str, *parts: str) -> str:
        """A job's Snakemake ``benchmark:`` file: ``benchmarks/<model>/<rule>/<parts>.tsv``."""
        return f"{self.root}/benchmarks/{model}/{rule}/{'/'.join(parts)}.tsv"

    def benchmarks_dir(self, model: str, rule: str) -> Path:
        return Path(self.root, "benchmarks", model, rule)

    def run_benchmark(self, model: str = "{model}", scene: str = "{scene}",
                      seed: object = "{seed}") -> str:
        return self.benchmark(model, "release", scene, f"seed{seed}")

    def log(self, name: str) -> str:
        """A job's ``log:`` file, ``logs/<name>.log`` (name: e.g. ``{model}/relax/seed{seed}``)."""
        return f"{self.root}/logs/{name}.log"


def parse_run(path: str | Path) -> tuple[str, str, int]:
    """(model, scene, seed) of a run file laid out by :meth:`Layout.run` (or committed so)."""
    path = Path(path)
    return path.parts[-4], path.parts[-2], int(path.stem.removeprefix("seed"))
