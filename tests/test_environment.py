"""CI installs every optional extra; a missing one must fail, not skip tests."""

import importlib.util
import os

import pytest

OPTIONAL = [
    "shapely", "matplotlib", "defusedxml", "ezdxf", "rich", "jsonschema",
    "trimesh", "scipy", "networkx", "lxml", "skimage", "PIL", "mapbox_earcut", "rtree",
    "svgelements", "cascadio", "pyogrio", "pyarrow",
]


@pytest.mark.skipif(not os.environ.get("CI"), reason="only enforced in CI")
@pytest.mark.parametrize("module", OPTIONAL)
def test_optional_dependency_installed(module):
    assert importlib.util.find_spec(module) is not None, (
        f"{module} is missing: install the test extra, pip install -e '.[test]'"
    )
