"""A malformed study config stops the workflow before any job runs, naming the key."""
import pytest

from .conftest import REPO, snakemake, study_config


@pytest.mark.parametrize("axes, key", [
    ({"spacing": [0.04], "depth": [1.0]}, "study.axes.depth"),
    ({"spacing": [0.04, -0.01]}, "study.axes.spacing[1]"),
    ({"spacing": [0.04], "countermeasure": ["none", "moat"]}, "study.axes.countermeasure[1]"),
    # a valid countermeasure, but the dam break has no scour scene keys
    ({"spacing": [0.04], "countermeasure": ["none"]}, "study.axes.countermeasure"),
], ids=["unknown_axis", "negative_spacing", "unknown_countermeasure", "axis_not_in_scene"])
def test_bad_study_config_fails_naming_the_key(need_snakemake, tmp_path, axes, key):
    cfg = study_config()
    cfg["study"].update(design="full_factorial", axes=axes)
    cfg["study"].pop("base", None)
    r = snakemake(tmp_path, cfg)
    assert r.returncode != 0
    err = r.stdout + r.stderr
    assert "config error: " + key in err, err[-2000:]
    assert not (tmp_path / "results").exists(), "nothing may run"


def test_bad_scene_override_names_the_study_key(need_snakemake, tmp_path):
    cfg = study_config()
    cfg["study"]["set"]["time.end"] = -1.0
    r = snakemake(tmp_path, cfg, "-n")
    assert r.returncode != 0
    assert "config error: study.set.time.end: " in r.stdout + r.stderr


@pytest.mark.parametrize("study, measure, key", [
    ("smoke_scour.yaml", {"quantity": "scour", "reference": "martin_moyce_1952_front.csv"}, "measure.reference"),
    ("smoke.yaml", {"quantity": "dam_break_front", "bed_neighbours": 3}, "measure.bed_neighbours"),
    ("smoke.yaml", {"quantity": "dam_break_front", "reference": "no_such_data.csv"}, "measure.reference"),
], ids=["scour_with_reference", "dam_break_with_bed_neighbours", "missing_reference"])
def test_bad_measure_section_fails_naming_the_key(need_snakemake, tmp_path, study, measure, key):
    """A measure key of another quantity, or a reference that is neither packaged nor a file."""
    cfg = study_config(REPO / "config" / study, measure=measure)
    r = snakemake(tmp_path, cfg, "-n")
    assert r.returncode != 0
    err = r.stdout + r.stderr
    assert "config error: " + key in err, err[-2000:]
