# Two commands do everything on a fresh machine:
#   make demo   build the FMUs, run the paper's scenario through fmpy, print Table 6, write plots
#   make test   the whole test suite (lint, Rust unit + integration tests, fmpy tests)
# Nothing is installed system-wide: Python packages go into .venv from requirements.txt.
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
CARGO ?= cargo
PYTHON ?= python3
# Every FMU of the registry ([[workspace.metadata.fmus]] in Cargo.toml) is exported with
# `cargo fmu build --portable`: linked with zig against glibc 2.17 (cargo-zigbuild and ziglang
# come from PyPI into .venv), so it loads on RHEL/CentOS 7 and later, Ubuntu 14.04 and later.
# GlueProbe (the panic/NaN test fixture) is linked the same way, so the C-ABI tests check the
# panic firewall of the zig-linked binary; its native build is the glibc test's control.
HOST_CRATES := -p glue-probe -p fmu-check -p cargo-fmu

.PHONY: all fmu fmu-host cross-tools doc-tools demo demo-fmu test lint rust-test py-test venv clean studies studies-quick memcheck bench forged-states conformance-full check-fmus mutants mutants-diff paper

all: fmu

# The shipped FMUs and the GlueProbe fixture carry three binaries: linux64 (the host, linked
# with zig for glibc 2.17), win64 (x86_64-pc-windows-gnu, linked by mingw-w64) and aarch64 Linux
# (linked with zig for glibc 2.17 too; in the FMI 3.0 FMU and in a separate FMI 2.0 FMU for ARM
# hosts, <out>/aarch64-linux/<id>.fmu). The cross targets build with tools/cross-cargo (Debian's
# rustc 1.96, std compiled from its sources); `make cross-tools` installs the Debian packages
# they and the emulators that run them in the tests (wine, qemu-user) need. docs/platforms.md.
CROSS_TARGETS := x86_64-pc-windows-gnu aarch64-unknown-linux-gnu
CROSS_PACKAGES := rustc-web cargo-web rust-web-src rust-web-llvm gcc-mingw-w64-x86-64 wine64 \
  gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user-static

## fmu: every FMU of the registry: shipped ones into target/fmu/<modelIdentifier>.fmu (linux64 + win64; target/fmu/fmi3/: x86_64-linux, x86_64-windows, aarch64-linux; target/fmu/aarch64-linux/: FMI 2.0 for ARM hosts; with cross-check folders), test fixtures into target/fmu-test, example crates into their own target/fmu
fmu: venv cross-tools
	$(CARGO) build --release $(HOST_CRATES)
	set -eo pipefail; target/release/cargo-fmu fmu list | while IFS=$$'\t' read -r id role manifest; do \
	  targets=(); case "$$role" in shipped|fixture) targets=(--target host $(foreach t,$(CROSS_TARGETS),--target $(t)));; esac; \
	  case "$$role" in shipped) out=(--out target/fmu);; fixture) out=(--out target/fmu-test);; *) out=();; esac; \
	  PATH="$(CURDIR)/target/release:$(CURDIR)/$(VENV)/bin:$$PATH" CARGO_FMU_TARGET_CARGO="$(CURDIR)/tools/cross-cargo" \
	    $(CARGO) fmu build --manifest-path "$$manifest" --release --portable "$${targets[@]}" "$${out[@]}" < /dev/null; \
	done

## fmu-host: the same FMUs with the host's binary only (linux64; what the studies, benches and memcheck need)
fmu-host: venv
	$(CARGO) build --release $(HOST_CRATES)
	set -eo pipefail; target/release/cargo-fmu fmu list | while IFS=$$'\t' read -r id role manifest; do \
	  case "$$role" in shipped) out=(--out target/fmu);; fixture) out=(--out target/fmu-test);; *) out=();; esac; \
	  PATH="$(CURDIR)/target/release:$(CURDIR)/$(VENV)/bin:$$PATH" \
	    $(CARGO) fmu build --manifest-path "$$manifest" --release --portable "$${out[@]}" < /dev/null; \
	done

# $(call apt-install,PACKAGES,OPTIONS): installs those of the Debian PACKAGES that are missing (apt-get; root or sudo)
define apt-install
@missing=$$(for p in $(1); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q "ok installed" || echo $$p; done); \
if [ -n "$$missing" ]; then \
  echo "installing from Debian: "$$missing; \
  if [ "$$(id -u)" = 0 ]; then sudo=; else sudo=sudo; fi; \
  $$sudo apt-get update -q && DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -q $(2) $$missing; \
fi
endef

## cross-tools: the Debian packages of the cross builds and their emulators, installed when missing (apt-get; root or sudo)
cross-tools:
	$(call apt-install,$(CROSS_PACKAGES),)

## doc-tools: headless Chromium, which renders the FMUs' documentation pages in the tests (Debian's chromium; root or sudo)
DOC_PACKAGES := chromium
doc-tools:
	$(call apt-install,$(DOC_PACKAGES),--no-install-recommends)

$(VENV)/.ready: requirements.txt studies/pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --disable-pip-version-check -r requirements.txt
	$(PY) -m pip install -q --disable-pip-version-check --no-build-isolation --no-deps -e studies
	touch $@

## venv: the Python virtual environment with pinned fmpy and the study package (editable)
venv: $(VENV)/.ready

## demo: the paper's scenario through fmpy: builds only what it needs (LeachateRobot.fmu with the host's binary) while the virtual environment installs
demo:
	$(MAKE) --no-print-directory -j2 demo-fmu venv
	$(PY) examples/paper_scenario.py

## demo-fmu: target/fmu/LeachateRobot.fmu with the host's binary, linked by the host's linker, packaged by fmu-package as cargo fmu build's helper does, in one build (make fmu runs cargo fmu build: zig for glibc 2.17, win64 and aarch64 beside)
demo-fmu:
	$(CARGO) build --release -p leachate-robot-fmu --lib --example package
	target/release/examples/package package target/fmu linux64=target/release/libLeachateRobot.so < /dev/null

## studies-quick: the Table 7 grid on a 2-worker LocalCluster → target/studies/sensitivity.csv
studies-quick: fmu-host venv
	$(VENV)/bin/leachate-studies table7 --workers 2 --no-progress

## studies: every study at full size (Table 7, Monte Carlo 1000, calibration/temperature, Table 8 in both presets, the error budget, the identification in both presets, clog coupling + SSP)
studies: fmu-host venv
	$(VENV)/bin/leachate-studies table7 --workers 2
	$(VENV)/bin/leachate-studies montecarlo --workers 2 --samples 1000
	$(VENV)/bin/leachate-studies montecarlo --workers 2 --samples 1000 --hydraulics --out target/studies/hydraulic
	$(VENV)/bin/leachate-studies calibration --workers 2
	$(VENV)/bin/leachate-studies calibration --workers 2 --hydraulics --out target/studies/hydraulic
	$(VENV)/bin/leachate-studies table8 --workers 2
	$(VENV)/bin/leachate-studies table8 --workers 2 --preset realistic
	$(VENV)/bin/leachate-studies error-budget --workers 2
	$(VENV)/bin/leachate-studies identify --workers 2 --seeds 20
	$(VENV)/bin/leachate-studies identify --workers 2 --preset realistic --out target/studies/realistic
	$(VENV)/bin/leachate-studies clog --ssp

lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets --release -- -D warnings

# The unit, integration and doc tests. The examples are not all built here: clippy
# --all-targets has compiled them in lint; the one a test loads (probe_fmu) is built first,
# and long_run (which asserts) is run after the tests. paper_statics only draws the paper's
# figures (its numbers are checked by manipulator's paper tests): `make paper`
rust-test: fmu
	$(CARGO) build --release -q -p fmu-src --example probe_fmu
	$(CARGO) test --workspace --release --no-fail-fast --lib --bins --tests
	$(CARGO) test --workspace --release --no-fail-fast --doc
	$(CARGO) run --release -q -p integration-tests --example long_run

## paper: the paper's static Table 6 and its Fig 11 / Fig 13 curves from the compliant statics → target/paper
paper:
	$(CARGO) run --release -q -p manipulator --example paper_statics target/paper

## memcheck: valgrind over 1000 instantiate/step/serialise/free cycles per FMU (~1 min)
memcheck: fmu-host
	MEMCHECK_CYCLES=1000 $(CARGO) test --release -p integration-tests --test conformance valgrind

## check-fmus: fmu-check on every shipped FMU of the registry (text report; JSON with --json)
check-fmus: fmu-host
	set -eo pipefail; target/release/cargo-fmu fmu list | while IFS=$$'\t' read -r id role manifest; do \
	  [ "$$role" = shipped ] || continue; target/release/fmu-check target/fmu/$$id.fmu --sequences 2000 --strict < /dev/null; \
	done

## mutants: cargo-mutants on the glue and the physics (MUTANT_CRATES; installs cargo-mutants 27.1.0 if missing); fails when a mutant survives that .cargo/mutants.toml does not list with its reason (timeouts count as caught; cargo-mutants' exit code alone does not say: it is 3 when there are timeouts, survivors or not); reports in target/mutants/<crate>
MUTANT_CRATES ?= model-description integrator hydraulics manipulator fmu-src
mutants:
	@command -v cargo-mutants >/dev/null || $(CARGO) install cargo-mutants --version 27.1.0 --locked
	@fail=""; for p in $(MUTANT_CRATES); do \
	  mkdir -p target/mutants/$$p; \
	  $(CARGO) mutants -p $$p --output target/mutants/$$p; rc=$$?; \
	  case $$rc in 0|2|3) ;; *) fail="$$fail $$p(exit $$rc)";; esac; \
	  if [ -s target/mutants/$$p/mutants.out/missed.txt ]; then fail="$$fail $$p(missed: target/mutants/$$p/mutants.out/missed.txt)"; fi; \
	done; \
	if [ -n "$$fail" ]; then echo "make mutants: survivors not listed in .cargo/mutants.toml, or a failure:$$fail"; exit 1; fi

## mutants-diff BASE=<commit>: cargo-mutants on the lines of MUTANT_CRATES changed since BASE (the commit your work started from, e.g. the last one that landed; on a branch, its merge base with main), committed or not; same gate. Run it before stopping.
mutants-diff:
	@if [ -z "$(BASE)" ] || [ "$$(git rev-parse $(BASE))" = "$$(git rev-parse HEAD)" -a -z "$$(git status --porcelain -- $(addsuffix /src,$(MUTANT_CRATES)))" ]; then \
	  echo "make mutants-diff: say where your work started, BASE=<commit> (not HEAD, unless the change is uncommitted)"; exit 2; fi
	@command -v cargo-mutants >/dev/null || $(CARGO) install cargo-mutants --version 27.1.0 --locked
	@mkdir -p target/mutants/diff && git diff $(BASE) -- $(addsuffix /src,$(MUTANT_CRATES)) > target/mutants/diff/changes.diff
	@if [ ! -s target/mutants/diff/changes.diff ]; then echo "make mutants-diff: no change under $(MUTANT_CRATES) since $(BASE)"; exit 0; fi; \
	$(CARGO) mutants --in-diff target/mutants/diff/changes.diff $(addprefix -p ,$(MUTANT_CRATES)) --output target/mutants/diff; rc=$$?; \
	case $$rc in 0|2|3) ;; *) echo "make mutants-diff: cargo-mutants exit $$rc"; exit 1;; esac; \
	if [ -s target/mutants/diff/mutants.out/missed.txt ]; then echo "make mutants-diff: survivors in target/mutants/diff/mutants.out/missed.txt"; exit 1; fi

## conformance-full: 100 000 oracle-checked random call sequences (~15 min)
conformance-full: fmu-host
	CONFORMANCE_SEQUENCES=100000 $(CARGO) test --release -p integration-tests --test conformance random_call -- --nocapture

## forged-states: 20 000 forged FMU states per FMU (payload damaged, SHA-256 recomputed), ~20 s
forged-states: fmu-host
	FORGED_MUTANTS=20000 $(CARGO) test --release -p integration-tests --test forged_state -- --nocapture

## bench: criterion benches and the speed/footprint examples
bench: fmu-host venv
	$(CARGO) bench -p manipulator --bench mechanics
	$(CARGO) bench -p hydraulics --bench actuator
	$(CARGO) bench -p leachate-robot --bench scenario
	$(CARGO) run --release -p leachate-robot --example footprint
	$(CARGO) run --release -p integration-tests --example state_cost
	$(CARGO) run --release -p integration-tests --example step_cost
	$(PY) examples/speed_fmpy.py
	$(PY) examples/speed_coupling.py
	$(CARGO) run --release -p leachate-robot --example moving_inputs
	$(PY) examples/speed_moving_inputs.py
	$(PY) examples/speed_power_unit.py
	$(PY) examples/speed_1khz.py

py-test: fmu venv doc-tools
	$(PY) -m pytest tests/python -q

## test: everything CI runs
# -k: a stage that fails does not hide the others' results (lint, the Rust tests, the fmpy
# tests each run to their end; make test fails if any did)
test:
	$(MAKE) --no-print-directory -k lint rust-test py-test

clean:
	rm -rf target/fmu target/fmu-test $(VENV)
