"""The packaged reference data (reference.py): every file is package data with its provenance
header, found through importlib.resources, and a config's reference entry resolves to a packaged
file or an existing path, else a ConfigError naming the key."""
import re
import tomllib
from fnmatch import fnmatch
from pathlib import Path

import pytest

from scoursph import reference
from scoursph.errors import ConfigError

from scenes import REPO

PACKAGE = REPO / "python" / "scoursph"


def test_every_reference_file_names_its_source():
    """Each header names a publication with its year and says where the numbers were read."""
    assert reference.names(), "no packaged reference data"
    for name in reference.names():
        head = reference.path(name).read_text().splitlines()[:25]
        text = "\n".join(head)
        assert re.search(r"\((19|20)\d\d\)", text), f"{name}: no publication year in its header"
        assert re.search(r"Obtained from|Source:", text), f"{name}: its header does not say where from"


def test_reference_files_are_declared_package_data():
    """pyproject.toml's package-data globs take every reference file and schema into a wheel."""
    globs = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    declared = [(pkg.replace(".", "/"), g) for pkg, gs in globs.items() for g in gs]
    files = [p for d in ("data/reference", "schemas") for p in (PACKAGE / d).iterdir() if p.is_file()]
    for f in files:
        rel = f.relative_to(PACKAGE.parent)
        assert any(fnmatch(str(rel.relative_to(pkg)), g) for pkg, g in declared
                   if rel.is_relative_to(pkg)), f"{rel} is not package data"


def test_resolve_packaged_name_or_path(tmp_path):
    assert reference.resolve(reference.DAM_BREAK_FRONT) == reference.path(reference.DAM_BREAK_FRONT)
    own = tmp_path / "own.csv"
    own.write_text("T,Z\n1,1\n")
    assert reference.resolve("own.csv", tmp_path) == own.resolve()
    assert reference.resolve(str(own)) == own.resolve()
    with pytest.raises(ConfigError, match=r"^measure\.reference: 'nope\.csv' is neither"):
        reference.resolve("nope.csv", tmp_path, key="measure.reference")
    with pytest.raises(ConfigError, match="no packaged reference data"):
        reference.path("nope.csv")


def test_packaged_path_is_inside_the_package():
    assert Path(reference.path(reference.DAM_BREAK_FRONT)).parent == Path(reference.__file__).parent / "data" / "reference"
