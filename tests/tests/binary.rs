//! What the shared libraries inside the FMUs export and need: the FMI 2.0 and 3.0 functions only, glibc's
//! libraries only (Windows' own DLLs only for win64), and no glibc symbol newer than 2.17
//! (docs/platforms.md).
use integration_tests::*;
use std::path::Path;

/// The functions `fmi2Functions.h` (the FMI 2.0 standard's header, shipped with the fmi-rs
/// crate) declares, in its order: the common ones, Model Exchange's, Co-Simulation's.
fn fmi2_header_functions() -> Vec<String> {
    let h = std::fs::read_to_string(fmi2_headers().join("fmi2Functions.h")).unwrap();
    let names: Vec<String> = h
        .lines()
        .filter_map(|l| l.trim().strip_prefix("FMI2_Export fmi2"))
        .filter_map(|rest| rest.split_whitespace().nth(1))
        .map(|n| n.trim_end_matches(';').to_string())
        .collect();
    assert_eq!(names.len(), 44, "{names:?}");
    names
}

/// The packager's lists of the functions every binary must export (fmu-platform) are the
/// standard's: FMI 2.0's from its header, FMI 3.0's from the list below.
#[test]
fn the_packagers_function_lists_are_the_standards() {
    use fmu_platform::*;
    let h = fmi2_header_functions();
    let sorted = |v: &[&str]| {
        let mut v: Vec<String> = v.iter().map(|s| s.to_string()).collect();
        v.sort_unstable();
        v
    };
    let part = |r: std::ops::Range<usize>| {
        let mut v = h[r].to_vec();
        v.sort_unstable();
        v
    };
    assert_eq!(sorted(&FMI2_COMMON), part(0..25));
    assert_eq!(sorted(&FMI2_ME), part(25..35));
    assert_eq!(sorted(&FMI2_CS), part(35..44));
    let mut all3: Vec<&str> = fmi3_functions(Interfaces {
        co_simulation: true,
        model_exchange: true,
    });
    all3.extend([
        "fmi3InstantiateScheduledExecution",
        "fmi3ActivateModelPartition",
    ]);
    all3.sort_unstable();
    assert_eq!(all3, FMI3.to_vec());
}

/// FMI 3.0's functions (the fmi3FunctionTypes.h of FMI 3.0): every FMU of this exporter
/// exports them too, the same binary serving the FMI 3.0 FMU (target/fmu/fmi3/).
const FMI3: [&str; 75] = [
    "fmi3ActivateModelPartition",
    "fmi3CompletedIntegratorStep",
    "fmi3DeserializeFMUState",
    "fmi3DoStep",
    "fmi3EnterConfigurationMode",
    "fmi3EnterContinuousTimeMode",
    "fmi3EnterEventMode",
    "fmi3EnterInitializationMode",
    "fmi3EnterStepMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3ExitConfigurationMode",
    "fmi3ExitInitializationMode",
    "fmi3FreeFMUState",
    "fmi3FreeInstance",
    "fmi3GetAdjointDerivative",
    "fmi3GetBinary",
    "fmi3GetBoolean",
    "fmi3GetClock",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetContinuousStates",
    "fmi3GetDirectionalDerivative",
    "fmi3GetEventIndicators",
    "fmi3GetFMUState",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt16",
    "fmi3GetInt32",
    "fmi3GetInt64",
    "fmi3GetInt8",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetOutputDerivatives",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3GetString",
    "fmi3GetUInt16",
    "fmi3GetUInt32",
    "fmi3GetUInt64",
    "fmi3GetUInt8",
    "fmi3GetVariableDependencies",
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateScheduledExecution",
    "fmi3Reset",
    "fmi3SerializeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SetBinary",
    "fmi3SetBoolean",
    "fmi3SetClock",
    "fmi3SetContinuousStates",
    "fmi3SetDebugLogging",
    "fmi3SetFMUState",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt16",
    "fmi3SetInt32",
    "fmi3SetInt64",
    "fmi3SetInt8",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3SetString",
    "fmi3SetTime",
    "fmi3SetUInt16",
    "fmi3SetUInt32",
    "fmi3SetUInt64",
    "fmi3SetUInt8",
    "fmi3Terminate",
    "fmi3UpdateDiscreteStates",
];

fn tool(cmd: &str, args: &[&str], file: &std::path::Path) -> String {
    let out = std::process::Command::new(cmd)
        .args(args)
        .arg(file)
        .output()
        .unwrap_or_else(|e| panic!("{cmd}: {e}"));
    assert!(out.status.success(), "{cmd} failed");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn only_the_fmi_functions_are_exported_and_only_libc_is_needed() {
    for id in &integration_tests::shipped() {
        let u = Unpacked::new(id);
        let nm = tool("nm", &["-D", "--defined-only"], &u.library());
        let mut exported: Vec<&str> = nm
            .lines()
            .filter_map(|l| {
                let f: Vec<&str> = l.split_whitespace().collect();
                (f.len() == 3 && matches!(f[1], "T" | "D" | "B" | "R" | "W")).then_some(f[2])
            })
            .collect();
        exported.sort_unstable();
        let mut want = fmi2_header_functions();
        want.extend(FMI3.iter().map(|s| s.to_string()));
        want.sort_unstable();
        assert_eq!(exported, want, "{id}: exported symbols");
        let dynamic = tool("readelf", &["-d"], &u.library());
        for line in dynamic.lines().filter(|l| l.contains("(NEEDED)")) {
            let lib = line
                .split('[')
                .nth(1)
                .and_then(|s| s.split(']').next())
                .unwrap_or("");
            assert!(
                // libpthread and libdl: where glibc < 2.34 keeps what the 2.17 link needs
                // (stubs in newer ones); the unwinder is linked in by zig (no libgcc_s)
                [
                    "libc.so.6",
                    "libm.so.6",
                    "libpthread.so.0",
                    "libdl.so.2",
                    "ld-linux-x86-64.so.2"
                ]
                .contains(&lib),
                "{id}: unexpected runtime dependency {lib}"
            );
        }
    }
}

#[test]
fn the_fmu_archives_hold_what_fmi_requires() {
    for id in &integration_tests::shipped() {
        let f = std::fs::File::open(fmu_path(id)).unwrap();
        let z = zip::ZipArchive::new(f).unwrap();
        let names: Vec<String> = (0..z.len())
            .filter_map(|i| {
                z.name_for_index(i)
                    .and_then(|r| r.ok())
                    .map(|n| n.to_string())
            })
            .collect();
        for want in [
            "modelDescription.xml".to_string(),
            format!("binaries/linux64/{id}.so"),
            "documentation/index.html".to_string(),
        ] {
            assert!(names.contains(&want), "{id}: {want} missing from {names:?}");
        }
        let u = Unpacked::new(id);
        let html = std::fs::read_to_string(u.dir.path().join("documentation/index.html")).unwrap();
        assert!(html.contains("<table") && html.contains(id));
        let md = u.description();
        assert_eq!(&md.co_simulation.model_identifier, id);
    }
}

/// The newest `GLIBC_x.y` symbol version `lib` needs, from `objdump -T`.
fn newest_glibc(lib: &Path) -> (u32, u32) {
    newest_glibc_by("objdump", lib)
}

fn newest_glibc_by(objdump: &str, lib: &Path) -> (u32, u32) {
    tool(objdump, &["-T"], lib)
        .split("GLIBC_")
        .skip(1)
        .filter_map(|rest| {
            let v: String = rest
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            let mut it = v.split('.').map(|x| x.parse::<u32>().ok());
            Some((it.next()??, it.next().flatten().unwrap_or(0)))
        })
        .max()
        .expect("a glibc-linked library")
}

#[test]
fn the_binaries_need_nothing_newer_than_glibc_2_17() {
    for id in &integration_tests::shipped() {
        let v = newest_glibc(&Unpacked::new(id).library());
        assert!(v <= (2, 17), "{id} needs GLIBC_{}.{}", v.0, v.1);
    }
    // a crate outside the workspace, built with `cargo fmu build --portable` by make fmu
    let cylinder = root().join("tests/cargo-fmu/cylinder/target/fmu/HydraulicCylinder.fmu");
    let v = newest_glibc(&Unpacked::from_file(&cylinder, "HydraulicCylinder").library());
    assert!(
        v <= (2, 17),
        "HydraulicCylinder needs GLIBC_{}.{}",
        v.0,
        v.1
    );
    // GlueProbe drives the panic-firewall tests: they test the zig-linked unwinder only if the
    // fixture is linked like the shipped binaries
    let probe = Unpacked::from_file(&test_fmu_path("GlueProbe"), "GlueProbe");
    assert!(newest_glibc(&probe.library()) <= (2, 17));
    // the control: the same reading sees this machine's newer glibc in the native build
    let native = root().join("target/release/libGlueProbe.so");
    assert!(
        native.exists(),
        "{} is missing: run `make fmu`",
        native.display()
    );
    let ldd = std::process::Command::new("ldd")
        .arg("--version")
        .output()
        .unwrap();
    let first = String::from_utf8_lossy(&ldd.stdout)
        .lines()
        .next()
        .unwrap_or("")
        .to_string();
    let host: Vec<u32> = first
        .rsplit(' ')
        .next()
        .unwrap_or("")
        .split('.')
        .filter_map(|x| x.parse().ok())
        .collect();
    let v = newest_glibc(&native);
    assert!(
        v > (2, 17) && v <= (host[0], host[1]),
        "native {v:?}, host {host:?}"
    );
}

/// The exports and the imported libraries (the PE import table; ELF's imports name no library,
/// readelf's NEEDED entries do) of a binary, read with the object crate directly, not through
/// the packager's check (fmu-platform).
fn exports_and_imports(bytes: &[u8]) -> (Vec<String>, Vec<String>) {
    use object::Object;
    let f = object::File::parse(bytes).expect("an object file");
    let mut exports: Vec<String> = f
        .exports()
        .unwrap()
        .iter()
        .map(|e| String::from_utf8_lossy(e.name()).into_owned())
        .collect();
    exports.sort_unstable();
    let mut imports: Vec<String> = f
        .imports()
        .unwrap()
        .iter()
        .map(|i| String::from_utf8_lossy(i.library()).into_owned())
        .filter(|l| !l.is_empty())
        .collect();
    imports.sort_unstable();
    imports.dedup();
    (exports, imports)
}

/// The win64 and aarch64 binaries export exactly the FMI functions too; the DLL needs only
/// libraries every Windows 10 and later has (no mingw runtime DLL: libgcc and winpthreads
/// are linked in), the aarch64 library only glibc's; the FMI 3.0 FMU and the aarch64 FMI 2.0
/// FMU carry the very same bytes as the FMI 2.0 FMU.
#[test]
fn the_other_platforms_binaries_export_the_fmi_functions_and_need_only_system_libraries() {
    let mut want = fmi2_header_functions();
    want.extend(FMI3.iter().map(|s| s.to_string()));
    want.sort_unstable();
    for id in &integration_tests::shipped() {
        let fmu2 = fmu_path(id);
        let dir = fmu2.parent().unwrap();
        let dll = fmu_member(&fmu2, &format!("binaries/win64/{id}.dll"));
        let (exports, imports) = exports_and_imports(&dll);
        assert_eq!(exports, want, "{id}.dll: exported symbols");
        for lib in &imports {
            let l = lib.to_ascii_lowercase();
            assert!(
                [
                    "kernel32.dll",
                    "ntdll.dll",
                    "msvcrt.dll",
                    "userenv.dll",
                    "ws2_32.dll",
                    "bcryptprimitives.dll",
                    "advapi32.dll",
                ]
                .contains(&l.as_str())
                    || l.starts_with("api-ms-win-core-"),
                "{id}.dll imports {lib}"
            );
        }
        assert!(imports
            .iter()
            .any(|l| l.eq_ignore_ascii_case("kernel32.dll")));
        let fmi3 = dir.join("fmi3").join(format!("{id}.fmu"));
        assert_eq!(
            fmu_member(&fmi3, &format!("binaries/x86_64-windows/{id}.dll")),
            dll
        );
        assert_eq!(
            fmu_member(&fmi3, &format!("binaries/x86_64-linux/{id}.so")),
            fmu_member(&fmu2, &format!("binaries/linux64/{id}.so"))
        );
        let arm = fmu_member(&fmi3, &format!("binaries/aarch64-linux/{id}.so"));
        let f = object::File::parse(&*arm).unwrap();
        use object::Object;
        assert_eq!(f.architecture(), object::Architecture::Aarch64);
        let (exports, _) = exports_and_imports(&arm);
        assert_eq!(exports, want, "aarch64 {id}.so: exported symbols");
        let arm2 = dir.join("aarch64-linux").join(format!("{id}.fmu"));
        assert_eq!(fmu_member(&arm2, &format!("binaries/linux64/{id}.so")), arm);
        let tmp = tempfile::tempdir().unwrap();
        let so = tmp.path().join("arm.so");
        std::fs::write(&so, &arm).unwrap();
        // linked by zig against glibc 2.17 like linux64 (--portable)
        let v = newest_glibc_by("aarch64-linux-gnu-objdump", &so);
        assert!(v <= (2, 17), "aarch64 {id} needs GLIBC_{}.{}", v.0, v.1);
        let dynamic = tool("aarch64-linux-gnu-readelf", &["-d"], &so);
        for line in dynamic.lines().filter(|l| l.contains("(NEEDED)")) {
            assert!(
                [
                    "[libc.so.6]",
                    "[libm.so.6]",
                    "[libpthread.so.0]",
                    "[libdl.so.2]",
                    "[ld-linux-aarch64.so.1]"
                ]
                .iter()
                .any(|l| line.contains(l)),
                "aarch64 {id}: unexpected runtime dependency: {line}"
            );
        }
    }
}
