"""`cargo fmu`, as a user outside this repository runs it: the hydraulic-cylinder crate under
tests/cargo-fmu (its own Cargo.toml and lockfile, fmu-src by path), exported by `make fmu`
with `cargo fmu build`, validated by fmpy, checked by `cargo fmu check`, inspected, and
simulated in fmpy against its own reference results and its steady state; and `cargo fmu new`
→ `cargo fmu build` → `cargo fmu check` in a fresh folder."""
import os
import shutil
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.util import read_csv
from fmpy.validation import validate_fmu

from conftest import ROOT

CYLINDER = ROOT / "tests" / "cargo-fmu" / "cylinder"
FMU = CYLINDER / "target" / "fmu" / "HydraulicCylinder.fmu"
# inside this repository a new crate takes fmu-src from this checkout (a user gets the release;
# test_local_registry.py builds that way, from the packaged crates)
FMU_SRC = ["--fmu-src", str(ROOT / "fmu-src")]
REFS = CYLINDER / "target" / "fmu" / "cross-check" / "fmus" / "2.0" / "cs" / "linux64" / "fmu-src"


def cargo_fmu(args, cwd, timeout=900, target=None):
    """`cargo fmu …` through cargo's subcommand lookup, cargo-fmu found on PATH; `target`, if
    given, is the CARGO_TARGET_DIR (else the crate's own target folder)."""
    env = dict(os.environ, PATH=f"{ROOT / 'target' / 'release'}{os.pathsep}{os.environ['PATH']}")
    env.pop("CARGO_TARGET_DIR", None)
    if target is not None:
        env["CARGO_TARGET_DIR"] = str(target)
    return subprocess.run(["cargo", "fmu", *args], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)


@pytest.fixture(scope="module")
def cylinder():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run `make fmu` first")
    return str(FMU)


def test_fmpy_validates_the_exported_cylinder(cylinder):
    assert validate_fmu(cylinder) == []


def test_cargo_fmu_check_and_inspect_the_cylinder(cylinder):
    out = cargo_fmu(["check", cylinder, "--sequences", "300", "--strict"], cwd=CYLINDER)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "0 deviations from the standard, 0 robustness findings" in out.stdout
    out = cargo_fmu(["inspect", cylinder], cwd=CYLINDER)
    assert out.returncode == 0, out.stderr
    lines = {ln.split()[1]: ln for ln in out.stdout.splitlines() if ln[:5].strip().isdigit()}
    assert len(lines) == 25  # 14 Real + 3 other parameters, 2 inputs, 6 outputs
    assert "Pa/s" in lines["dp_L"]  # the model's own unit
    assert "m [mm]" in lines["stroke"] and "Integer" in lines["substeps"] and "String" in lines["label"]
    assert "reference results (FMI-LS-REF)" in out.stdout
    assert "FMI 2.0 Co-Simulation," in out.stdout  # the cylinder has no Model Exchange
    # its FMI 3.0 twin: the same variables (and FMI 3.0's independent time), its own types
    out = cargo_fmu(["inspect", str(FMU.parent / "fmi3" / FMU.name)], cwd=CYLINDER)
    assert out.returncode == 0, out.stderr
    assert "FMI 3.0 Co-Simulation, model identifier HydraulicCylinder" in out.stdout
    lines3 = {ln.split()[1]: ln for ln in out.stdout.splitlines() if ln[:5].strip().isdigit()}
    assert set(lines3) - set(lines) == {"time"}, set(lines3) ^ set(lines)
    assert "Pa/s" in lines3["dp_L"] and "m [mm]" in lines3["stroke"]
    assert "Int32" in lines3["substeps"] and "String" in lines3["label"]
    assert lines3["label"].split()[5] == lines["label"].split()[5]  # the start, an element in 3.0


def test_inspect_names_every_interface():
    out = cargo_fmu(["inspect", str(ROOT / "target" / "fmu" / "ClogContact.fmu")], cwd=ROOT)
    assert "FMI 2.0 Co-Simulation and Model Exchange," in out.stdout, out.stdout + out.stderr
    out = cargo_fmu(["inspect", str(ROOT / "target" / "fmu" / "fmi3" / "ClogContact.fmu")], cwd=ROOT)
    assert "FMI 3.0 Model Exchange and Co-Simulation," in out.stdout, out.stdout + out.stderr


def test_fmpy_simulates_the_cylinder_as_its_reference_and_its_physics_say(cylinder):
    d = next(REFS.glob("*/HydraulicCylinder"))
    ref = read_csv(str(d / "HydraulicCylinder_ref.csv"))
    inputs = read_csv(str(d / "HydraulicCylinder_in.csv"))
    res = simulate_fmu(cylinder, stop_time=4.0, output_interval=0.01, input=inputs,
                       output=["x", "v", "p_L", "at_stop", "stop_hits"])
    assert validate_result(res, ref, 0.0, 4.0) is None
    for n in ("x", "v", "p_L"):
        assert np.abs(res[n] - ref[n]).max() <= 1e-12 * np.abs(ref[n]).max() + 1e-13, n
    # extending at u = 0.3 against 500 N: A·v = Q − C_l·p_L and A·p_L = F_ext + b·v
    t, v, p = res["time"], res["v"], res["p_L"]
    k = np.searchsorted(t, 0.9)
    q = 1e-4 * 0.3 * np.sqrt((2.1e7 - p[k]) / 3.5e6)
    assert abs(2e-3 * v[k] - (q - 1e-12 * p[k])) < 1e-6 * q
    assert abs(2e-3 * p[k] - (500.0 + 2000.0 * v[k])) < 1e-3 * 2e-3 * p[k]
    # retracting at u = -0.5 it meets the lower stop once and stays there
    assert res["stop_hits"][-1] == 1 and res["at_stop"][-1]
    assert -2e-3 < res["x"][-1] < 0.0


def test_cargo_fmu_new_builds_and_checks_in_a_fresh_folder(tmp_path, cargo_target):
    out = cargo_fmu(["new", "demo", *FMU_SRC], cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    demo = tmp_path / "demo"
    out = cargo_fmu(["build"], cwd=demo, target=cargo_target)
    assert out.returncode == 0, out.stdout + out.stderr
    fmu = cargo_target / "fmu" / "demo.fmu"
    assert fmu.exists(), out.stdout
    out = cargo_fmu(["check", str(fmu), "--sequences", "200"], cwd=demo)
    assert out.returncode == 0, out.stdout + out.stderr
    assert validate_fmu(str(fmu)) == []
    # the template's lag: y follows K·u with time constant T after the step of u at 1 s
    r = simulate_fmu(str(fmu), stop_time=5.0, output_interval=0.01,
                     input=read_csv(str(next((cargo_target / "fmu" / "cross-check" / "fmus" / "2.0" / "cs" /
                                         "linux64" / "fmu-src").glob("*/demo/demo_in.csv")))))
    t, y = r["time"], r["y"]
    k = np.searchsorted(t, 3.0 - 1e-9)
    # the step from t_k sees u(t_k) (fmpy's order): u = 1 from the step that starts at 1 s, so
    # y(3 s) = K(1 − e^{−(3 − 1)/T}), exactly (the template integrates the lag exactly)
    assert abs(y[k] - 2.0 * (1 - np.exp(-(3.0 - 1.0) / 0.5))) < 1e-12
    # Model Exchange from the template's #[fmu(state)] / #[fmu(derivative_of = y)] alone:
    # fmpy's CVode integrates y' = (K·u − y)/T; the unit step of u at 1 s (an event for fmpy)
    ins = np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (5.0, 1.0)], dtype=[("time", float), ("u", float)])
    r = simulate_fmu(str(fmu), fmi_type="ModelExchange", stop_time=5.0, output_interval=0.01,
                     input=ins, relative_tolerance=1e-8)
    exact = np.where(r["time"] < 1.0, 0.0, 2.0 * (1 - np.exp(-(r["time"] - 1.0) / 0.5)))
    assert abs(r["y"] - exact).max() < 1e-6, abs(r["y"] - exact).max()
    assert abs(r["y"][-1] - 2.0) < 1e-3  # it moved: not frozen at its start value


def test_help_and_version_create_nothing(tmp_path):
    for args in (["new", "--help"], ["build", "--help"], ["new", "mymodel", "-h"], ["list", "--help"]):
        out = cargo_fmu(args, cwd=tmp_path)
        assert out.returncode == 0 and "usage: cargo fmu new NAME" in out.stdout, (args, out)
    assert list(tmp_path.iterdir()) == [], "a --help created something"
    out = cargo_fmu(["--version"], cwd=tmp_path)
    assert out.returncode == 0 and out.stdout.startswith("cargo-fmu 0."), out


def test_cargo_fmu_refuses_what_it_cannot_build(tmp_path):
    out = cargo_fmu(["new", "9lives", *FMU_SRC], cwd=tmp_path)
    assert out.returncode != 0 and "not a crate name" in out.stderr
    (tmp_path / "plain").mkdir()
    (tmp_path / "plain" / "Cargo.toml").write_text('[package]\nname = "plain"\nversion = "0.1.0"\nedition = "2021"\n[lib]\npath = "lib.rs"\n[workspace]\n')
    (tmp_path / "plain" / "lib.rs").write_text("")
    out = cargo_fmu(["build"], cwd=tmp_path / "plain")
    assert out.returncode != 0 and "no cdylib target" in out.stderr, out.stderr
    out = cargo_fmu(["inspect", str(tmp_path / "plain" / "lib.rs")], cwd=tmp_path)
    assert out.returncode != 0 and "not a zip" in out.stderr, out.stderr


def test_the_registry_lists_every_fmu_and_make_fmu_exported_each(tmp_path):
    from conftest import REGISTRY
    out = cargo_fmu(["list"], cwd=ROOT)
    assert out.returncode == 0, out.stderr
    rows = [ln.split("\t") for ln in out.stdout.splitlines()]
    assert [(r[0], r[1]) for r in rows] == [(e["id"], e["role"]) for e in REGISTRY]
    where = {"shipped": ROOT / "target" / "fmu", "fixture": ROOT / "target" / "fmu-test"}
    for (fmu_id, role, manifest), e in zip(rows, REGISTRY):
        assert manifest == str(ROOT / e["crate"] / "Cargo.toml")
        folder = where.get(role, ROOT / e["crate"] / "target" / "fmu")
        assert (folder / f"{fmu_id}.fmu").exists(), (fmu_id, folder)
    # a workspace without a registry says so
    bare = tmp_path / "bare"
    bare.mkdir()
    (bare / "Cargo.toml").write_text('[workspace]\nmembers = []\n')
    out = cargo_fmu(["list", "--manifest-path", str(bare / "Cargo.toml")], cwd=bare)
    assert out.returncode != 0 and "no [[workspace.metadata.fmus]]" in out.stderr, out.stderr


def test_other_platforms_binaries_join_the_fmu_with_bin(tmp_path):
    """--bin takes a library built elsewhere, after checking that it is a shared library of that
    platform exporting the FMI functions (the check cannot tell which model a library is: the
    ClogContact DLL stands in for the cylinder's here); anything else is refused before the build."""
    import zipfile
    with zipfile.ZipFile(ROOT / "target" / "fmu" / "ClogContact.fmu") as z:
        dll_bytes = z.read("binaries/win64/ClogContact.dll")
        so_bytes = z.read("binaries/linux64/ClogContact.so")
    dll = tmp_path / "HydraulicCylinder.dll"
    dll.write_bytes(dll_bytes)
    so = tmp_path / "libHydraulicCylinder.so"
    so.write_bytes(so_bytes)
    text = tmp_path / "hostname"
    text.write_text("a-machine\n")
    out = cargo_fmu(["build", "--manifest-path", str(CYLINDER / "Cargo.toml"), "--release", "--out",
                     str(tmp_path / "out"), "--bin", f"win64={dll}"], cwd=CYLINDER)
    assert out.returncode == 0, out.stdout + out.stderr
    with zipfile.ZipFile(tmp_path / "out" / "HydraulicCylinder.fmu") as z:
        assert z.read("binaries/win64/HydraulicCylinder.dll") == dll_bytes
        assert "binaries/linux64/HydraulicCylinder.so" in z.namelist()
    with zipfile.ZipFile(tmp_path / "out" / "fmi3" / "HydraulicCylinder.fmu") as z:
        assert z.read("binaries/x86_64-windows/HydraulicCylinder.dll") == dll_bytes
    for args, says in [(["--bin", f"win64={text}"], "not an object file"),
                       (["--bin", f"win64={so}"], "found ELF x86_64 shared library; win64 needs PE"),
                       (["--bin", f"aarch64-linux={so}"], "aarch64-linux needs ELF aarch64 shared library"),
                       (["--bin", f"linux64={so}"], "two binaries for linux64"),
                       (["--bin", f"win64={tmp_path / 'nowhere.dll'}"], "nowhere.dll"),
                       (["--bin", f"win65={dll}"], "unknown platform 'win65'"),
                       (["--bin", "win64"], "expected PLATFORM=LIBRARY"),
                       (["--target", "riscv64gc-unknown-linux-gnu"], "no FMI platform for processor 'riscv64gc'"),
                       (["--target", "x86_64-pc-windows-gnu", "--bin", f"win64={dll}"], "two binaries for win64"),
                       (["--target", "host", "--target", "riscv64gc-unknown-linux-gnu"], "no FMI platform for processor"),
                       (["--target", "host", "--target", "x86_64-pc-windows-gnu", "--target", "x86_64-pc-windows-msvc"],
                        "two binaries for win64"),
                       (["--bin", f"win64={dll}", "--bin", f"x86_64-windows={dll}"], "two binaries for win64"),
                       (["--target", "x86_64-pc-windows-gnu.2.17"], "is for --portable Linux builds")]:
        out = cargo_fmu(["build", "--manifest-path", str(CYLINDER / "Cargo.toml"), "--release", "--out",
                         str(tmp_path / "bad"), *args], cwd=CYLINDER, timeout=60)
        assert out.returncode != 0 and says in out.stderr, (args, out.stderr)
        assert "Compiling" not in out.stderr and "Finished" not in out.stderr, (args, "refused before building")
    assert not (tmp_path / "bad" / "HydraulicCylinder.fmu").exists()


def test_a_model_exchange_fmu_that_would_be_frozen_is_not_packaged(tmp_path, cargo_target):
    # the template's lag, started away from its target so that its output moves, still
    # declared Model Exchange but with its state attributes taken away: fmpy would
    # "simulate" it frozen at its start value
    out = cargo_fmu(["new", "frozen", *FMU_SRC], cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    lib = tmp_path / "frozen" / "src" / "lib.rs"
    src = lib.read_text()
    for old, new in [("            y: 0.0,", "            y: 1.0,"),
                     ("#[fmu(vr = 4, output, state)]", "#[fmu(vr = 4, output)]"),
                     ("derivative_of = y, depends_on = [y, u]", "output"),
                     ("const MODEL_EXCHANGE: bool = true;", "const MODEL_EXCHANGE: bool = true;")]:
        assert old in src, old
        src = src.replace(old, new)
    lib.write_text(src)
    out = cargo_fmu(["build"], cwd=tmp_path / "frozen", target=cargo_target)
    assert out.returncode != 0, out.stdout
    said = out.stdout + out.stderr
    assert "the trial run before packaging failed" in said and "frozen" in said, said
    # the failure in one line, the internal command only with --verbose
    assert "packaging the FMU failed" in said and "CARGO_TARGET_DIR" not in said, said
    out = cargo_fmu(["build", "--verbose"], cwd=tmp_path / "frozen", target=cargo_target)
    assert out.returncode != 0 and "CARGO_TARGET_DIR" in out.stderr, out.stderr
    assert not (cargo_target / "fmu" / "frozen.fmu").exists()
    # a table that cannot be built (a name used twice): the panic in one line, where it was
    src = src.replace("VariableTable::new(Frozen::variables(&Block::new(\"\", 0, |m| m, |m| m)))",
                      "VariableTable::new({ let mut v = Frozen::variables(&Block::new(\"\", 0, |m| m, |m| m)); "
                      "v.push(fmu_src::Variable::real(9, \"y\", |m: &Frozen| m.y).output()); v })")
    assert "v.push(" in src
    lib.write_text(src)
    out = cargo_fmu(["build"], cwd=tmp_path / "frozen", target=cargo_target)
    assert out.returncode != 0, out.stdout
    assert ("frozen: the model panicked while it was described or packaged: a consistent table: "
            "\"variable name 'y' is used twice\" (at ") in out.stderr, out.stderr
    assert "frozen/src/lib.rs:" in out.stderr, out.stderr
    assert "backtrace" not in out.stderr and "panicked at" not in out.stderr, out.stderr


def test_portable_without_zig_says_how_to_get_it(tmp_path):
    out = cargo_fmu(["new", "nozig", *FMU_SRC], cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    # a PATH with cargo but without the virtual environment's cargo-zigbuild
    cargo_dir = os.path.dirname(shutil.which("cargo"))
    env = dict(os.environ, PATH=os.pathsep.join([str(ROOT / "target" / "release"), cargo_dir, "/usr/bin", "/bin"]))
    env.pop("CARGO_TARGET_DIR", None)
    out = subprocess.run(["cargo", "fmu", "build", "--portable"], cwd=tmp_path / "nozig", env=env,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode != 0
    assert "pip install ziglang cargo-zigbuild" in out.stderr, out.stderr
    assert "no such command" not in out.stderr, out.stderr
