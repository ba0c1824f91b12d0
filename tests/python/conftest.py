import pathlib
import tomllib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
# the shipped FMUs of the registry ([[workspace.metadata.fmus]] in the root Cargo.toml)
with open(ROOT / "Cargo.toml", "rb") as _f:
    REGISTRY = tomllib.load(_f)["workspace"]["metadata"]["fmus"]
SHIPPED = [e["id"] for e in REGISTRY if e["role"] == "shipped"]


def fmu_path(name: str) -> str:
    p = FMU_DIR / f"{name}.fmu"
    if not p.exists():
        pytest.fail(f"{p} is missing: run `make fmu` first")
    return str(p)


@pytest.fixture(scope="session")
def cargo_target(tmp_path_factory):
    """One CARGO_TARGET_DIR for the crates the tests create in fresh folders, outside the
    checkout: a later build reuses what an earlier one compiled (the dependencies, the glue,
    cargo fmu's helper), as a user's own target directory would."""
    return tmp_path_factory.mktemp("cargo-target")


@pytest.fixture(params=SHIPPED)
def any_fmu(request):
    return fmu_path(request.param)


@pytest.fixture
def clog_fmu():
    return fmu_path("ClogContact")


@pytest.fixture
def robot_fmu():
    return fmu_path("LeachateRobot")
