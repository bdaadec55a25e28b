"""The import stack of the Python package (scripts/check_python_imports.py): python/scoursph
imports one way (scene -> engine -> measure -> study -> bench -> cli, leaves errors, reference,
constants, kernel), with no cycle and no private name of another module; and the check finds
each kind of offence planted in a small package of the same shape."""
import subprocess
import sys

import pytest

from scenes import REPO

CHECK = REPO / "scripts" / "check_python_imports.py"


def check(*args):
    return subprocess.run([sys.executable, str(CHECK), *map(str, args)], capture_output=True, text=True,
                          timeout=120, stdin=subprocess.DEVNULL)


def test_the_package_imports_one_way():
    r = check("--graph")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "no cycle, no private name of another module" in r.stdout
    graph = {line.split(": ", 1)[1].split(" -> ")[0]: line.split(" -> ")[1]
             for line in r.stdout.splitlines() if " -> " in line and ": scoursph" in line}
    assert "scoursph.scene.breakwater" not in graph["scoursph.scene.config"]     # config knows no breakwater
    assert set(graph) >= {f"scoursph.{m}" for m in ("scene.config", "scene.builder", "scene.breakwater",
                                                    "engine.simulation", "engine.reader", "measure.dam_break",
                                                    "measure.seepage", "measure.scour", "measure.bearing",
                                                    "study.design", "study.reduce", "study.plots", "study.report",
                                                    "bench.common", "cli", "kernel", "constants")}


FAKE = {  # a clean package of the same shape: every layer imports only to its left
    "__init__.py": "from .engine.simulation import run\n",
    "__main__.py": "from .cli import main\n",
    "errors.py": "class ConfigError(ValueError):\n    pass\n",
    "reference.py": "from .errors import ConfigError\n",
    "scene/__init__.py": "",
    "scene/config.py": "from ..errors import ConfigError\n\n\ndef load():\n    return {}\n",
    "engine/__init__.py": "",
    "engine/simulation.py": "from ..scene.config import load\n\n\ndef run():\n    return load()\n",
    "measure/__init__.py": "",
    "measure/front.py": "from ..engine.simulation import run\n\n\ndef _helper():\n    return 1\n",
    "study/__init__.py": "",
    "study/reduce.py": "import scoursph.measure.front\nfrom scoursph.engine import simulation\n",
    "bench/__init__.py": "",
    "bench/common.py": "from ..study import reduce\n",
    "cli.py": "from .bench import common\n\n\ndef main():\n    pass\n",
}

PLANTED = {  # file -> (what to append, words the offence must name)
    "right": ("scene/config.py", "from ..engine.simulation import run\n",
              ["scene/config.py:", "scoursph.scene.config imports scoursph.engine.simulation to its right"]),
    "lazy_right": ("measure/front.py", "def late():\n    from ..study import reduce\n",
                   ["measure/front.py:", "scoursph.study.reduce to its right"]),
    "absolute_right": ("engine/simulation.py", "import scoursph.bench.common\n",
                       ["scoursph.engine.simulation imports scoursph.bench.common to its right"]),
    "private": ("study/reduce.py", "from ..measure.front import _helper\n",
                ["study/reduce.py:3:", "imports the private name _helper of scoursph.measure.front"]),
    "cycle": ("measure/other.py", "from .front import run\n",
              ["cycle between scoursph.measure.front, scoursph.measure.other"]),
    "leaf": ("errors.py", "from .scene import config\n",
             ["scoursph.errors is a leaf", "imports scoursph.scene.config (scene)"]),
    "top": ("bench/common.py", "import scoursph\n", ["imports scoursph, the package's top"]),
    "no_layer": ("helpers.py", "x = 1\n", ["scoursph.helpers belongs to no layer"]),
    "missing": ("cli.py", "from .bench import nothing_here\nfrom .nowhere import x\n",
                ["from scoursph.nowhere import ...: no such module"]),
}


def fake_package(root):
    pkg = root / "scoursph"
    for name, text in FAKE.items():
        (pkg / name).parent.mkdir(parents=True, exist_ok=True)
        (pkg / name).write_text(text)
    return pkg


def test_a_clean_fake_package_passes(tmp_path):
    r = check("--package-dir", fake_package(tmp_path))
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.parametrize("kind", sorted(PLANTED))
def test_a_planted_offence_is_found_and_named(tmp_path, kind):
    pkg = fake_package(tmp_path)
    name, text, words = PLANTED[kind]
    if kind == "cycle":
        (pkg / "measure" / "front.py").write_text(FAKE["measure/front.py"] + "from . import other\n")
    path = pkg / name
    path.write_text((path.read_text() if path.exists() else "") + text)
    r = check("--package-dir", pkg)
    assert r.returncode == 1, r.stdout + r.stderr
    for w in words:
        assert w in r.stdout, (w, r.stdout)
    assert "offence(s)" in r.stderr
