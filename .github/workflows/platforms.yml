# Build matrix for GitHub's hosted runners: win64 (MSVC) and a universal darwin64 library,
# then one FMU per shipped model with those and linux64 (glibc 2.17, zig), checked on Linux.
# Not run by this project's CI (.ci/run on one Linux machine); see docs/platforms.md.
name: platforms
on: [workflow_dispatch]  # by hand: it has never run (see docs/platforms.md)
jobs:
  win64:
    runs-on: windows-2022
    steps:
      - uses: actions/checkout@v4
      - run: rustup target add x86_64-pc-windows-msvc
      - run: cargo build --release --target x86_64-pc-windows-msvc -p leachate-robot-fmu -p clog-contact-fmu
      - uses: actions/upload-artifact@v4
        with: { name: win64, path: "target/x86_64-pc-windows-msvc/release/*.dll" }
  darwin64:
    runs-on: macos-14
    steps:
      - uses: actions/checkout@v4
      - run: rustup target add x86_64-apple-darwin aarch64-apple-darwin
      - run: MACOSX_DEPLOYMENT_TARGET=10.13 cargo build --release --target x86_64-apple-darwin -p leachate-robot-fmu -p clog-contact-fmu
      - run: MACOSX_DEPLOYMENT_TARGET=11.0 cargo build --release --target aarch64-apple-darwin -p leachate-robot-fmu -p clog-contact-fmu
      - run: |
          mkdir -p target/universal
          for id in LeachateRobot ClogContact; do
            lipo -create -output target/universal/lib$id.dylib \
              target/x86_64-apple-darwin/release/lib$id.dylib target/aarch64-apple-darwin/release/lib$id.dylib
          done
      - uses: actions/upload-artifact@v4
        with: { name: darwin64, path: "target/universal/*.dylib" }
  package:
    # linux64 is built here (glibc 2.17, zig) by cargo fmu build --portable, which packages
    # each registered shipped FMU with the other platforms' libraries given by --bin
    needs: [win64, darwin64]
    runs-on: ubuntu-22.04
    steps:
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4
        with: { path: bins }
      - run: python3 -m venv .venv && .venv/bin/pip install ziglang==0.15.2 cargo-zigbuild==0.24.1
      - run: cargo build --release -p cargo-fmu -p fmu-check
      - run: |
          set -eo pipefail
          export PATH="$PWD/target/release:$PWD/.venv/bin:$PATH"
          cargo fmu list | while IFS=$'\t' read -r id role manifest; do
            [ "$role" = shipped ] || continue
            cargo fmu build --manifest-path "$manifest" --release --portable --out target/fmu \
              --bin win64=bins/win64/$id.dll --bin darwin64=bins/darwin64/lib$id.dylib < /dev/null
          done
      - run: |
          for f in target/fmu/*.fmu; do target/release/fmu-check "$f" --sequences 2000; done
      - uses: actions/upload-artifact@v4
        with: { name: fmus, path: target/fmu/*.fmu }
