//! One FMU carrying the binaries of several platforms (what a build matrix packages, see
//! docs/platforms.md): the FMI 2.0 folder and file name per platform, a deterministic archive
//! whatever order the platforms are given in, and clean errors for what cannot be packaged.
use clog_contact::ClogContact;
use fmu_package::{built_library, entry, package_platforms};
use std::io::Read;
use std::path::{Path, PathBuf};

fn fake_libraries(dir: &Path) -> Vec<(&'static str, PathBuf)> {
    let mut out = Vec::new();
    for (plat, folder) in [
        ("linux64", "linux"),
        ("win64", "windows"),
        ("darwin64", "mac"),
    ] {
        let d = dir.join(folder);
        std::fs::create_dir_all(&d).unwrap();
        let lib = built_library(&d, plat, "ClogContact").unwrap();
        std::fs::write(&lib, format!("{plat} library bytes")).unwrap();
        out.push((plat, lib));
    }
    out
}

fn listing(fmu: &Path) -> Vec<(String, Option<u32>, Vec<u8>)> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes).unwrap();
            (f.name().unwrap().to_string(), f.unix_mode(), bytes)
        })
        .collect()
}

#[test]
fn each_platform_gets_its_folder_and_library_name() {
    let tmp = tempfile::tempdir().unwrap();
    let libs = fake_libraries(tmp.path());
    assert!(libs[0].1.ends_with("linux/libClogContact.so"));
    assert!(libs[1].1.ends_with("windows/ClogContact.dll"));
    assert!(libs[2].1.ends_with("mac/libClogContact.dylib"));
    let clog = entry::<ClogContact>();
    let fmu = package_platforms(&clog, &libs, &tmp.path().join("out")).unwrap();
    let files: Vec<_> = listing(&fmu)
        .into_iter()
        .filter(|(n, _, _)| n.starts_with("binaries/") && !n.ends_with('/'))
        .map(|(n, mode, bytes)| {
            (
                n,
                mode.map(|m| m & 0o777),
                String::from_utf8(bytes).unwrap(),
            )
        })
        .collect();
    assert_eq!(
        files,
        [
            ("binaries/darwin64/ClogContact.dylib", "darwin64"),
            ("binaries/linux64/ClogContact.so", "linux64"),
            ("binaries/win64/ClogContact.dll", "win64"),
        ]
        .map(|(n, p)| (n.to_string(), Some(0o755), format!("{p} library bytes")))
    );
}

#[test]
fn the_archive_does_not_depend_on_the_order_of_the_platforms() {
    let tmp = tempfile::tempdir().unwrap();
    let libs = fake_libraries(tmp.path());
    let clog = entry::<ClogContact>();
    let a = package_platforms(&clog, &libs, &tmp.path().join("a")).unwrap();
    let reversed: Vec<_> = libs.iter().rev().cloned().collect();
    let b = package_platforms(&clog, &reversed, &tmp.path().join("b")).unwrap();
    assert_eq!(std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
}

#[test]
fn unknown_and_repeated_platforms_and_missing_libraries_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let libs = fake_libraries(tmp.path());
    let clog = entry::<ClogContact>();
    let out = tmp.path().join("out");
    let e = package_platforms(&clog, &[("aarch64-linux", libs[0].1.clone())], &out).unwrap_err();
    assert!(
        e.contains("unknown FMI 2.0 platform 'aarch64-linux'") && e.contains("linux64"),
        "{e}"
    );
    let e = package_platforms(&clog, &[libs[0].clone(), libs[0].clone()], &out).unwrap_err();
    assert!(e.contains("linux64 is given twice"), "{e}");
    let e =
        package_platforms(&clog, &[("win64", tmp.path().join("nowhere.dll"))], &out).unwrap_err();
    assert!(
        e.contains("cannot read") && e.contains("nowhere.dll"),
        "{e}"
    );
    assert!(package_platforms(&clog, &[], &out).is_err());
    assert!(
        !out.join("ClogContact.fmu").exists(),
        "nothing is written when packaging fails"
    );
    assert!(built_library(tmp.path(), "win65", "X").is_err());
}
