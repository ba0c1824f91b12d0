"""A user without this checkout: the exporter's nine crates packaged with `cargo package`,
served with the third-party crates they need from a directory source that replaces crates.io
(no network, nothing else reachable), `cargo install cargo-fmu` from it, and a model made
with `cargo fmu new` in a folder outside the repository exported, checked and simulated.

Nothing of the checkout may leak into what the user gets: the installed binary, the new
crate's manifest and the helper `cargo fmu build` generates name no path of it."""
import hashlib
import json
import os
import shutil
import subprocess
import tarfile
import tomllib

import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import ROOT

CRATES = ["fmu-units", "model-description", "fmu-derive", "fmu-params", "fmu-src", "fmu-platform",
          "fmu-package", "fmu-check", "cargo-fmu"]


def run(cmd, cwd, env=None, timeout=1200):
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert out.returncode == 0, f"{cmd} failed:\n{out.stdout[-3000:]}\n{out.stderr[-6000:]}"
    return out


def workspace_version():
    return tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]["version"]


@pytest.fixture(scope="module")
def registry(tmp_path_factory):
    """The directory source: the packaged crates beside the vendored third-party ones."""
    base = tmp_path_factory.mktemp("registry")
    assert ROOT not in base.parents, "the registry must lie outside the checkout"
    env = dict(os.environ)
    env.pop("CARGO_TARGET_DIR", None)
    pkg_target = base / "package-target"
    run(["cargo", "package", "--no-verify", "--allow-dirty", "--target-dir", str(pkg_target),
         *sum((["-p", c] for c in CRATES), [])], cwd=ROOT, env=env)
    version = workspace_version()
    vendor = base / "vendor"
    vendor.mkdir()
    ours = {}
    for c in CRATES:
        crate = pkg_target / "package" / f"{c}-{version}.crate"
        with tarfile.open(crate) as t:
            t.extractall(vendor, filter="data")
        d = vendor / f"{c}-{version}"
        (d / ".cargo-checksum.json").write_text(json.dumps(
            {"files": {}, "package": hashlib.sha256(crate.read_bytes()).hexdigest()}))
        ours[c] = d
    # the third-party crates: what the packaged manifests ask for (every platform's, build
    # dependencies too) and what `cargo fmu new`'s template adds, vendored at the versions of
    # this repository's lockfile
    deps, n = {}, 0
    for c, d in ours.items():
        m = tomllib.loads((d / "Cargo.toml").read_text())
        tables = [m.get("dependencies", {}), m.get("build-dependencies", {})]
        tables += [t.get(k, {}) for t in m.get("target", {}).values()
                   for k in ("dependencies", "build-dependencies")]
        for table in tables:
            for name, spec in table.items():
                spec = {"version": spec} if isinstance(spec, str) else dict(spec)
                package = spec.pop("package", name)
                if package in ours:
                    continue
                spec.pop("optional", None)
                n += 1
                deps[f"dep{n}"] = dict(spec, package=package)
    deps["serde_template"] = {"package": "serde", "version": "1", "features": ["derive"]}
    scratch = base / "scratch"
    (scratch / "src").mkdir(parents=True)
    (scratch / "src" / "lib.rs").write_text("")
    lines = ['[package]\nname = "scratch"\nversion = "0.0.0"\nedition = "2021"\n\n[dependencies]']
    lines += [f"{k} = {toml_inline(v)}" for k, v in deps.items()]
    lines += ["\n[workspace]"]
    (scratch / "Cargo.toml").write_text("\n".join(lines) + "\n")
    shutil.copy(ROOT / "Cargo.lock", scratch / "Cargo.lock")
    run(["cargo", "vendor", "--versioned-dirs", "--quiet", str(base / "third-party")],
        cwd=scratch, env=env)
    for d in (base / "third-party").iterdir():
        if not (vendor / d.name).exists():
            d.rename(vendor / d.name)
    # a cargo home of the user's own (`cargo install` reads no project configuration)
    (base / "home").mkdir()
    (base / "home" / "config.toml").write_text(
        '[source.crates-io]\nreplace-with = "local"\n\n'
        f'[source.local]\ndirectory = "{vendor}"\n\n[net]\noffline = true\n')
    return base


def toml_inline(spec):
    def val(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, list):
            return "[" + ", ".join(val(x) for x in v) + "]"
        return json.dumps(v)
    return "{ " + ", ".join(f"{k} = {val(v)}" for k, v in spec.items()) + " }"


def test_a_user_without_the_checkout_installs_cargo_fmu_and_exports_a_model(registry, cargo_target):
    env = dict(os.environ)
    # the target folder the other fresh-folder builds filled (outside the checkout): what they
    # compiled from crates.io is reused; the packaged crates are the registry's, built anew
    env["CARGO_TARGET_DIR"] = str(cargo_target)
    env.pop("CARGO_FMU_TARGET_CARGO", None)
    env["CARGO_HOME"] = str(registry / "home")
    root = registry / "root"
    # --locked: the dependency versions of the Cargo.lock packaged with cargo-fmu, the tested ones
    run(["cargo", "install", "cargo-fmu", "--locked", "--root", str(root), "--quiet"], cwd=registry, env=env)
    binary = root / "bin" / "cargo-fmu"
    assert str(ROOT).encode() not in binary.read_bytes(), "the installed cargo-fmu names the checkout"
    env["PATH"] = f"{root / 'bin'}{os.pathsep}{env['PATH']}"
    work = registry / "work"
    work.mkdir()
    run(["cargo", "fmu", "new", "room"], cwd=work, env=env)
    manifest = (work / "room" / "Cargo.toml").read_text()
    assert f'fmu-src = "{workspace_version()}"' in manifest, manifest
    out = run(["cargo", "fmu", "build"], cwd=work / "room", env=env)
    helper = (cargo_target / "cargo-fmu" / "room" / "Cargo.toml").read_text()
    assert f'fmu-package = "={workspace_version()}"' in helper, helper
    for f in (manifest, helper, (work / "room" / "Cargo.lock").read_text()):
        assert str(ROOT) not in f
    fmu2 = cargo_target / "fmu" / "room.fmu"
    fmu3 = cargo_target / "fmu" / "fmi3" / "room.fmu"
    assert fmu2.exists() and fmu3.exists(), out.stdout
    assert validate_fmu(str(fmu2)) == []
    run(["cargo", "fmu", "check", str(fmu3), "--sequences", "100"], cwd=work / "room", env=env)
    r = simulate_fmu(str(fmu2), stop_time=2.0)
    assert len(r) > 10 and r["time"][-1] == pytest.approx(2.0)
