"""Where every product lives under the results folder (``results_dir``), and where a study's
published copy lives under ``studies/``: the one module that spells the layout.  The rules, the
studies' sections (what they publish), the planner, the job sizing and the committed-run code all
ask it.

Each method takes the DAG's wildcards and defaults to their placeholders, so a rule's output is
``LAYOUT.run()`` (``results/{model}/runs/{scene}/seed{seed}.nc``) and a concrete file
``LAYOUT.run("tiny", "twins", 1)``; :func:`parse_run` reads a run file's path back.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

#: the results folder when the config names none
DEFAULT_RESULTS = "results"
#: where finished runs are committed in the repository when ``committed_runs`` names no other
#: folder (``<model>/<scene>/seed<N>.nc``: intruders.store.committed)
COMMITTED_RUNS_DIR = "inputs/runs"
#: where ``snakemake publish`` copies each study's products, in the repository (committed)
PUBLISHED_DIR = "studies"


@dataclass(frozen=True)
class StudyTable:
    """A study's table in one folder: its data (netCDF), its chart (PNG and PDF) and its summary
    (Markdown), the names its products writer takes (``out.data``, ``out.png``, ...).  Its rule's
    outputs and its section's publication both read them here, so each path is spelled once."""

    root: str
    #: the folder under the results
    folder: str
    stem: str
    #: the chart's name where it is not the stem (the stability map)
    chart: str = ""

    def beside(self, name: str) -> str:
        """A file of the table's folder."""
        return f"{self.root}/{self.folder}/{name}"

    @property
    def data(self) -> str:
        return self.beside(f"{self.stem}.nc")

    @property
    def png(self) -> str:
        return self.beside(f"{self.chart or self.stem}.png")

    @property
    def pdf(self) -> str:
        return self.beside(f"{self.chart or self.stem}.pdf")

    @property
    def summary(self) -> str:
        return self.beside(f"{self.stem}.md")

    @property
    def shown(self) -> tuple[str, str, str]:
        """What a publication copies beside the data: the chart (PNG, PDF) and the summary."""
        return self.png, self.pdf, self.summary

    def published(self) -> str:
        """The data's committed copy once published into ``studies/<folder>/``: the table the
        claims report and ``model: auto`` read in a fresh checkout."""
        return f"{PUBLISHED_DIR}/{self.folder}/{self.stem}.nc"


@dataclass(frozen=True)
class Layout:
    root: str = DEFAULT_RESULTS

    @classmethod
    def of(cls, config: dict) -> Layout:
        """The layout a config's ``results_dir`` gives."""
        return cls(str(config.get("results_dir", DEFAULT_RESULTS)))

    def run(self, model: str = "{model}", scene: str = "{scene}", seed: object = "{seed}") -> str:
        """One release's trajectory file."""
        return f"{self.root}/{model}/runs/{scene}/seed{seed}.nc"

    def runs(self, model: str, pairs: Iterable[tuple[str, int]]) -> list[str]:
        """The trajectory files of a model's (scene, seed) runs."""
        return [self.run(model, scene, seed) for scene, seed in pairs]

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

    def bed_history(self, model: str = "{model}") -> str:
        """Every bed of a model, their preparation and relaxation, in one dataset."""
        return f"{self.root}/{model}/bed_history.nc"

    def report(self, model: str = "{model}") -> str:
        """The claims report of a model's default study (Markdown)."""
        return f"{self.root}/{model}/report.md"

    def claims_html(self, model: str = "{model}") -> str:
        """The same claims as HTML, for Snakemake's report."""
        return f"{self.root}/{model}/claims.html"

    def model_choice(self) -> str:
        """Which model runs each scene of the default study, and why."""
        return f"{self.root}/model_choice.md"

    def published_marker(self, part: str = "{part}") -> str:
        """What ``publish_<part>`` wrote into ``studies/``: its commit, each file's SHA-256."""
        return f"{self.root}/published/{part}.txt"

    # --- the studies' products: their rules make them, their sections publish them

    def ladder_dataset(self, model: str = "{model}") -> str:
        return f"{self.root}/ladder/{model}/dataset.nc"

    def ladder_table(self) -> StudyTable:
        """The ladder's error against cost of every rung."""
        return StudyTable(self.root, "ladder", "speed_accuracy")

    def ladder_comparison(self, model: str = "{model}", ext: str = "png") -> str:
        """A rung's curves against its baseline's."""
        return f"{self.root}/ladder/compare_{model}.{ext}"

    def calibration_table(self, label: str | None = None) -> StudyTable:
        """The calibration's table; a screen of its own (``calibration.label``) in
        ``calibration/<label>/``."""
        return StudyTable(self.root, f"calibration/{label}" if label else "calibration",
                          "calibration")

    def sensitivity_table(self, base: str = "{base}") -> StudyTable:
        return StudyTable(self.root, f"sensitivity/{base}", "sensitivity")

    def slab_table(self) -> StudyTable:
        return StudyTable(self.root, "slab", "slab")

    def slab_claims(self) -> str:
        """Beside the slab study's table: the paper's claims on the 3D reference, at rest."""
        return self.slab_table().beside("claims.md")

    def stability_map(self, base: str = "{base}") -> StudyTable:
        """One swept model's stability map."""
        return StudyTable(self.root, f"stability/{base}", "stability", chart="stability_map")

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
