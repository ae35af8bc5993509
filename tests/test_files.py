"""No half-written outputs, damaged inputs named, restart bookkeeping, progress cadence (no LAMMPS,
well under a second)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from intruders.files import (
    CorruptInputError,
    check_data_file,
    load_dataset,
    read_json,
    replacing,
    write_json,
    write_netcdf,
)
from intruders.kernel.restart import RestartStore, restart_root
from intruders.simulate.progress import GRAINS, Progress, terminal_line

DATA = """LAMMPS data file via write_data

2 atoms
1 atom types

0 1 xlo xhi

Atoms # sphere

1 1 0.002 1000 0.1 0.1 0 0 0 0
2 1 0.002 1000 0.2 0.1 0 0 0 0

Velocities

1 0 0 0 0 0 0
2 0 0 0 0 0 0
"""


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "out.json"
    write_json(path, {"a": 1})
    with pytest.raises(RuntimeError), replacing(path) as tmp:
        tmp.write_text("{half")
        raise RuntimeError("killed")
    assert read_json(path) == {"a": 1}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.json"]


def test_damaged_inputs_are_reported_with_their_name(tmp_path):
    nc = tmp_path / "run.nc"
    write_netcdf(xr.Dataset({"x": ("t", np.arange(1000.0))}, attrs={"flag": True}), nc)
    assert int(load_dataset(nc).attrs["flag"]) == 1
    nc.write_bytes(nc.read_bytes()[:200])
    with pytest.raises(CorruptInputError, match=f"corrupted or truncated input {nc}"):
        load_dataset(nc)
    js = tmp_path / "state.json"
    js.write_text('{"chunks": 3, "rec')
    with pytest.raises(CorruptInputError, match=f"{js}: not valid JSON"):
        read_json(js)
    data = tmp_path / "bed.data"
    data.write_text(DATA)
    assert check_data_file(data) == 2
    data.write_text(DATA[: DATA.index("2 1 0.002")])
    with pytest.raises(CorruptInputError, match=f"{data}: header says 2 atoms, the Atoms"):
        check_data_file(data)


class FakeSim:
    def write_restart(self, path: Path) -> None:
        Path(path).write_text("restart")

    def forces(self) -> dict[str, np.ndarray]:
        return {"id": np.array([2, 1]), "f": np.ones((2, 3)), "torque": np.zeros((2, 3))}


def test_restarts_are_kept_per_key_and_removed_when_done(tmp_path):
    product = tmp_path / "runs/twins/seed1.nc"
    assert restart_root(product) == tmp_path / "runs/twins/restart/seed1"
    stale = RestartStore(product, "old config")
    stale.save(FakeSim(), 10, {"steps": 10})
    store = RestartStore(product, "new config")
    assert store.latest() is None
    store.clear_stale()
    assert not stale.directory.exists()
    store.save(FakeSim(), 100, {"steps": 100})
    store.save(FakeSim(), 200, {"steps": 200})
    latest = store.latest()
    assert latest.state == {"steps": 200} and latest.restart_file.read_text() == "restart"
    assert np.array_equal(latest.forces()["id"], [2, 1])
    assert len(list(store.directory.glob("step*"))) == 1  # only the newest is kept
    (store.directory / ".step000000000300.tmp").mkdir()  # a restart killed while written
    assert store.latest().state == {"steps": 200}
    store.remove()
    assert not (tmp_path / "runs/twins/restart").exists()


def test_progress_reports_every_tenth_and_on_a_wall_clock():
    lines, now = [], [0.0]
    progress = Progress(lines.append, "release twins", 1.0, "s simulated",
                        every_wall_s=60.0, clock=lambda: now[0])
    for k in range(1, 101):
        now[0] += 1.0
        progress.update(k / 100, steps=k * 250)
    assert len(lines) == 10
    assert lines[0] == ("progress release twins: 0.1 of 1 s simulated (10 %), 250 steps/s, "
                        "about 0:01:30 left")
    slow = Progress(lines.append, "relax", 1.0, every_wall_s=5.0, clock=lambda: now[0])
    now[0] += 6.0
    assert slow.update(0.01, steps=10) is not None  # a slow run still speaks up


def test_the_terminal_hears_a_release_at_most_every_30_wall_seconds():
    """Updated every wall second for 100 s: the terminal gets a line at 10 s (not before: a short
    job stays quiet), then one per 30 s, each with the simulated time, rate and ETA to t_max; the
    log's lines are those it had without a terminal."""
    said, log, plain, now = [], [], [], [0.0]
    progress = Progress(log.append, "release twins", 1.0, "s simulated", clock=lambda: now[0],
                        terminal=said.append, terminal_label="release tiny twins seed 1")
    alone = Progress(plain.append, "release twins", 1.0, "s simulated", clock=lambda: now[0])
    for k in range(1, 101):
        now[0] += 1.0
        progress.update(k / 200, steps=k * 250)
        alone.update(k / 200, steps=k * 250)
    assert len(said) == 4 and log == plain  # at 10, 40, 70 and 100 s
    assert said[0] == ("release tiny twins seed 1: t = 0.05 of 1 s simulated (5 %), 0.005 "
                       "simulated s per wall s, ETA to t_max 0:03:10")
    assert said[-1].startswith("release tiny twins seed 1: t = 0.5 of 1 s simulated (50 %)")
    assert terminal_line("x", 0.0, 1.0, 0.0).endswith("ETA to t_max ?")  # no rate yet


def test_a_pour_says_grains_on_the_terminal_and_a_relaxation_its_end():
    """A bed's stages on the terminal: a pour counts grains (not seconds), a relaxation's ETA is
    to max_chunks; each at the same bounded pace as a release."""
    said, now = [], [0.0]
    pour = Progress(lambda _: None, "pour", 6486, "grains", clock=lambda: now[0],
                    terminal=said.append, terminal_label="prepare_bed slab seed 1 (pour)",
                    terminal_end="the last grain", quantity=GRAINS)
    for k in range(1, 61):
        now[0] += 1.0
        pour.update(50 * k, steps=k * 1000)
    assert said == ["prepare_bed slab seed 1 (pour): 500 of 6486 grains poured (8 %), 50 "
                    "grains per wall s, ETA to the last grain 0:02:00",
                    "prepare_bed slab seed 1 (pour): 2000 of 6486 grains poured (31 %), 50 "
                    "grains per wall s, ETA to the last grain 0:01:30"]
    assert terminal_line("relax slab seed 1", 0.5, 2.0, 0.01, "max_chunks") == (
        "relax slab seed 1: t = 0.5 of 2 s simulated (25 %), 0.01 simulated s per wall s, "
        "ETA to max_chunks 0:02:30")


def _committed_repo(path, text):
    import subprocess

    def git(*args):
        subprocess.run(["git", "-C", str(path), *args], check=True, capture_output=True)

    path.mkdir(exist_ok=True)
    git("init", "-q")
    git("config", "user.email", "t@example.org")
    git("config", "user.name", "t")
    (path / "a.txt").write_text(text)
    git("add", "a.txt")
    git("commit", "-qm", text)
    return path


def test_publishing_refuses_a_dirty_checkout(tmp_path):
    from intruders.store.provenance import DirtyTreeError, clean_revision, git_revision

    _committed_repo(tmp_path, "one\n")
    assert clean_revision(tmp_path, package_dir=tmp_path) == git_revision(str(tmp_path))
    git_revision.cache_clear()
    (tmp_path / "a.txt").write_text("two\n")
    with pytest.raises(DirtyTreeError, match="refusing to publish"):
        clean_revision(tmp_path, package_dir=tmp_path)
    git_revision.cache_clear()


def test_a_publication_in_parts_tolerates_only_what_its_earlier_parts_wrote(tmp_path):
    """`snakemake publish` writes one part's files under studies/ before the next part checks
    the tree: a change is tolerated where a marker of this commit lists the file with its
    current hash, and nowhere else (another file, the file edited since, a marker of another
    commit)."""
    from intruders.store.provenance import (
        DirtyTreeError,
        clean_revision,
        earlier_parts,
        file_sha256,
        git_revision,
    )

    repo = _committed_repo(tmp_path / "repo", "one\n")
    head = git_revision(str(repo))
    markers = tmp_path / "published"
    markers.mkdir()
    (repo / "a.txt").write_text("published\n")
    git_revision.cache_clear()
    with pytest.raises(DirtyTreeError):
        clean_revision(repo, package_dir=repo, published=earlier_parts(markers, repo))
    line = f"{file_sha256(repo / 'a.txt')}  a.txt\n"
    (markers / "other.txt").write_text(f"revision {'0' * 40}\n{line}")
    with pytest.raises(DirtyTreeError):  # a marker of another commit counts for nothing
        clean_revision(repo, package_dir=repo, published=earlier_parts(markers, repo))
    (markers / "ladder.txt").write_text(f"revision {head}\n{line}")
    assert clean_revision(repo, package_dir=repo, published=earlier_parts(markers, repo)) == head
    (repo / "a.txt").write_text("edited after publishing\n")
    git_revision.cache_clear()
    with pytest.raises(DirtyTreeError):
        clean_revision(repo, package_dir=repo, published=earlier_parts(markers, repo))
    git_revision.cache_clear()


def test_a_package_imported_from_another_checkout_is_named_and_refused(tmp_path):
    from intruders.store.provenance import (
        DirtyTreeError,
        clean_revision,
        code_revision,
        git_revision,
    )

    workflow = _committed_repo(tmp_path / "worktree", "rules\n")
    package = _committed_repo(tmp_path / "main", "package\n")
    label = code_revision(workflow, package)
    assert label == f"{git_revision(str(workflow))}+package:{git_revision(str(package))}"
    with pytest.raises(DirtyTreeError, match="PYTHONPATH"):
        clean_revision(workflow, package_dir=package)
    git_revision.cache_clear()


def test_a_publication_prunes_the_files_it_no_longer_makes(tmp_path):
    from intruders.files import prune

    for name in ("table.md", "compare_old.png", "compare_new.png"):
        (tmp_path / name).write_text(name)
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "kept.nc").write_text("a sub-study's file")
    removed = prune(tmp_path, [tmp_path / "table.md", str(tmp_path / "compare_new.png")])
    assert removed == [tmp_path / "compare_old.png"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["compare_new.png", "sub", "table.md"]
    assert (tmp_path / "sub" / "kept.nc").exists()
