//! One FMU carrying the binaries of several platforms, packaged from the real libraries `make
//! fmu` built (linux64, win64, aarch64 Linux): the FMI 2.0 folder, FMI 3.0 tuple and file name
//! per platform, the separate FMI 2.0 FMU for aarch64 hosts, a deterministic archive whatever
//! order the platforms are given in, the documentation page naming the platforms, and the
//! refusal of anything that is not a shared library of its platform exporting the FMI
//! functions (docs/platforms.md).
use clog_contact::ClogContact;
use fmu_package::{built_library, entry, package_platforms};
use integration_tests::*;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The real libraries of ClogContact, taken out of the FMUs `make fmu` wrote, under the names
/// a Rust build gives them.
fn real_libraries(dir: &Path) -> Vec<(&'static str, PathBuf)> {
    let fmu2 = fmu_path("ClogContact");
    let fmu3 = fmu2.parent().unwrap().join("fmi3/ClogContact.fmu");
    let mut out = Vec::new();
    for (plat, fmu, member) in [
        ("linux64", &fmu2, "binaries/linux64/ClogContact.so"),
        ("win64", &fmu2, "binaries/win64/ClogContact.dll"),
        (
            "aarch64-linux",
            &fmu3,
            "binaries/aarch64-linux/ClogContact.so",
        ),
    ] {
        let d = dir.join(plat);
        std::fs::create_dir_all(&d).unwrap();
        let lib = built_library(&d, plat, "ClogContact").unwrap();
        std::fs::write(&lib, fmu_member(fmu, member)).unwrap();
        out.push((plat, lib));
    }
    out
}

fn binaries(fmu: &Path) -> Vec<(String, Option<u32>, Vec<u8>)> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut v: Vec<_> = (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes).unwrap();
            (f.name().unwrap().to_string(), f.unix_mode(), bytes)
        })
        .filter(|(n, _, _)| n.starts_with("binaries/") && !n.ends_with('/'))
        .collect();
    v.sort();
    v
}

#[test]
fn each_platform_gets_its_folder_tuple_and_library_name() {
    let tmp = tempfile::tempdir().unwrap();
    let libs = real_libraries(tmp.path());
    assert!(libs[0].1.ends_with("linux64/libClogContact.so"));
    assert!(libs[1].1.ends_with("win64/ClogContact.dll"));
    assert!(libs[2].1.ends_with("aarch64-linux/libClogContact.so"));
    let bytes: Vec<Vec<u8>> = libs
        .iter()
        .map(|(_, p)| std::fs::read(p).unwrap())
        .collect();
    let clog = entry::<ClogContact>();
    let done = package_platforms(&clog, &libs, &tmp.path().join("out")).unwrap();
    let names = |fmu: &Option<PathBuf>| -> Vec<(String, Option<u32>, Vec<u8>)> {
        binaries(fmu.as_ref().expect("written"))
            .into_iter()
            .map(|(n, m, b)| (n, m.map(|m| m & 0o777), b))
            .collect()
    };
    let x = |n: &str, i: usize| (n.to_string(), Some(0o755), bytes[i].clone());
    // FMI 2.0: the folders it has; no ARM folder
    assert_eq!(
        names(&done.fmi2),
        [
            x("binaries/linux64/ClogContact.so", 0),
            x("binaries/win64/ClogContact.dll", 1)
        ]
    );
    // FMI 3.0: every binary under its tuple
    assert_eq!(
        names(&done.fmi3),
        [
            x("binaries/aarch64-linux/ClogContact.so", 2),
            x("binaries/x86_64-linux/ClogContact.so", 0),
            x("binaries/x86_64-windows/ClogContact.dll", 1)
        ]
    );
    // FMI 2.0 for aarch64 hosts: the aarch64 library where they look, and only it
    assert_eq!(
        names(&done.fmi2_aarch64),
        [x("binaries/linux64/ClogContact.so", 2)]
    );
    assert!(done
        .fmi2_aarch64
        .unwrap()
        .ends_with("aarch64-linux/ClogContact.fmu"));
    // the documentation page names the platforms of its own FMU
    let page = String::from_utf8(fmu_member(
        done.fmi2.as_ref().unwrap(),
        "documentation/index.html",
    ))
    .unwrap();
    assert!(page.contains("<h2>Platforms</h2>"), "{page}");
    assert!(page.contains("binaries/win64/ClogContact.dll</code></td><td>Windows</td><td>x86_64"));
    assert!(page.contains("binaries/linux64/ClogContact.so</code></td><td>Linux</td><td>x86_64"));
    assert!(
        !page.contains("aarch64"),
        "the FMI 2.0 FMU carries no ARM binary"
    );
    let page3 = String::from_utf8(fmu_member(
        done.fmi3.as_ref().unwrap(),
        "documentation/index.html",
    ))
    .unwrap();
    assert!(page3
        .contains("binaries/aarch64-linux/ClogContact.so</code></td><td>Linux</td><td>aarch64"));
}

#[test]
fn the_archive_does_not_depend_on_the_order_of_the_platforms() {
    let tmp = tempfile::tempdir().unwrap();
    let libs = real_libraries(tmp.path());
    let clog = entry::<ClogContact>();
    let a = package_platforms(&clog, &libs, &tmp.path().join("a")).unwrap();
    let reversed: Vec<_> = libs.iter().rev().cloned().collect();
    let b = package_platforms(&clog, &reversed, &tmp.path().join("b")).unwrap();
    for (x, y) in [
        (a.fmi2, b.fmi2),
        (a.fmi3, b.fmi3),
        (a.fmi2_aarch64, b.fmi2_aarch64),
    ] {
        assert_eq!(
            std::fs::read(x.unwrap()).unwrap(),
            std::fs::read(y.unwrap()).unwrap()
        );
    }
}

#[test]
fn what_is_not_a_library_of_its_platform_is_refused_and_nothing_written() {
    let tmp = tempfile::tempdir().unwrap();
    let libs = real_libraries(tmp.path());
    let (linux, win, arm) = (&libs[0].1, &libs[1].1, &libs[2].1);
    let clog = entry::<ClogContact>();
    let out = tmp.path().join("out");
    let text = tmp.path().join("hostname");
    std::fs::write(&text, "a-machine\n").unwrap();
    let refused = |plat: &str, file: &Path| -> String {
        package_platforms(&clog, &[(plat, file.to_path_buf())], &out).unwrap_err()
    };
    let e = refused("win64", &text);
    assert!(
        e.contains("not an object file") && e.contains("win64") && e.contains("PE"),
        "{e}"
    );
    let e = refused("win64", linux);
    assert!(
        e.contains("ELF x86_64 shared library") && e.contains("PE"),
        "{e}"
    );
    let e = refused("linux64", win);
    assert!(
        e.contains("PE x86_64 shared library") && e.contains("ELF"),
        "{e}"
    );
    let e = refused("linux64", arm);
    assert!(e.contains("ELF aarch64 shared library"), "{e}");
    let e = refused("aarch64-linux", linux);
    assert!(
        e.contains("ELF x86_64 shared library") && e.contains("aarch64"),
        "{e}"
    );
    // an executable of the right platform (the C master, position-independent)
    let e = refused("linux64", &c_master());
    assert!(e.contains("executable"), "{e}");
    // a shared library of the right platform that is no FMU's: glibc's libm, mingw's libgcc
    let e = refused("linux64", Path::new("/lib/x86_64-linux-gnu/libm.so.6"));
    assert!(
        e.contains("does not export") && e.contains("fmi2GetTypesPlatform"),
        "{e}"
    );
    let gcc_dll = std::fs::read_dir("/usr/lib/gcc/x86_64-w64-mingw32")
        .expect("mingw-w64 (make cross-tools)")
        .flatten()
        .map(|d| d.path().join("libgcc_s_seh-1.dll"))
        .find(|p| p.exists())
        .expect("mingw's libgcc_s_seh-1.dll");
    let e = refused("win64", &gcc_dll);
    assert!(
        e.contains("does not export 117 of the 117") && e.contains("fmi2Instantiate"),
        "{e}"
    );
    // names and sets
    let e = refused("win65", win);
    assert!(
        e.contains("unknown platform 'win65'") && e.contains("aarch64-linux"),
        "{e}"
    );
    let e = package_platforms(
        &clog,
        &[("linux64", linux.clone()), ("x86_64-linux", linux.clone())],
        &out,
    )
    .unwrap_err();
    assert!(e.contains("linux64 is given twice"), "{e}");
    let e = refused("win64", &tmp.path().join("nowhere.dll"));
    assert!(
        e.contains("cannot read") && e.contains("nowhere.dll"),
        "{e}"
    );
    assert!(package_platforms(&clog, &[], &out).is_err());
    // one bad binary among good ones: nothing is written
    let e = package_platforms(
        &clog,
        &[("linux64", linux.clone()), ("win64", text.clone())],
        &out,
    )
    .unwrap_err();
    assert!(e.contains("win64"), "{e}");
    assert!(
        !out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(),
        "nothing is written when packaging fails"
    );
    assert!(built_library(tmp.path(), "win65", "X").is_err());
}

/// macOS, which nothing here can build a real library for or run: Mach-O files made by
/// `fmu_platform::synthetic` with every FMI function. With both Mac builds the FMI 2.0 FMU's one
/// macOS folder holds a universal library of the two; the FMI 3.0 FMU keeps each under its tuple.
#[test]
fn both_mac_builds_become_one_universal_darwin64_library() {
    use fmu_platform::{describe, synthetic::macho, MACHO_ARM64, MACHO_X86_64};
    let tmp = tempfile::tempdir().unwrap();
    let clog = entry::<ClogContact>();
    let names = fmu_package::required_functions(&clog);
    let intel = macho(MACHO_X86_64, 6, &names);
    let arm = macho(MACHO_ARM64, 6, &names);
    let (a, b) = (tmp.path().join("intel.dylib"), tmp.path().join("arm.dylib"));
    std::fs::write(&a, &intel).unwrap();
    std::fs::write(&b, &arm).unwrap();
    let done = package_platforms(
        &clog,
        &[("aarch64-darwin", b.clone()), ("x86_64-darwin", a.clone())],
        &tmp.path().join("out"),
    )
    .unwrap();
    let fmi2 = binaries(done.fmi2.as_ref().unwrap());
    assert_eq!(fmi2.len(), 1);
    assert_eq!(fmi2[0].0, "binaries/darwin64/ClogContact.dylib");
    assert_eq!(
        describe(&fmi2[0].2),
        "universal Mach-O [Mach-O x86_64 shared library; Mach-O aarch64 shared library]"
    );
    let fmi3 = binaries(done.fmi3.as_ref().unwrap());
    let names3: Vec<&str> = fmi3.iter().map(|f| f.0.as_str()).collect();
    assert_eq!(
        names3,
        [
            "binaries/aarch64-darwin/ClogContact.dylib",
            "binaries/x86_64-darwin/ClogContact.dylib"
        ]
    );
    assert_eq!((&fmi3[0].2, &fmi3[1].2), (&arm, &intel));
    assert!(done.fmi2_aarch64.is_none());
    // the Intel build alone: darwin64 holds it as it is
    let done = package_platforms(&clog, &[("darwin64", a)], &tmp.path().join("one")).unwrap();
    assert_eq!(binaries(done.fmi2.as_ref().unwrap())[0].2, intel);
    // a Mac library without one FMI function is refused like any other
    let short = tmp.path().join("short.dylib");
    std::fs::write(&short, macho(MACHO_ARM64, 6, &names[1..])).unwrap();
    let e =
        package_platforms(&clog, &[("aarch64-darwin", short)], &tmp.path().join("x")).unwrap_err();
    assert!(
        e.contains("does not export 1 of") && e.contains(names[0]),
        "{e}"
    );
}

/// A platform dropped from one packaging to the next takes its FMUs with it: no FMU of an
/// earlier build stays beside the new ones.
#[test]
fn the_fmus_of_a_dropped_platform_are_removed() {
    let tmp = tempfile::tempdir().unwrap();
    let libs = real_libraries(tmp.path());
    let clog = entry::<ClogContact>();
    let out = tmp.path().join("out");
    let all = package_platforms(&clog, &libs, &out).unwrap();
    let arm = all.fmi2_aarch64.unwrap();
    assert!(arm.exists());
    let linux_only = package_platforms(&clog, &libs[..1], &out).unwrap();
    assert!(linux_only.fmi2_aarch64.is_none());
    assert!(
        !arm.exists(),
        "{} was left from the earlier build",
        arm.display()
    );
    // aarch64 alone: no FMI 2.0 FMU for x86_64 hosts any more
    let arm_only = package_platforms(&clog, &libs[2..], &out).unwrap();
    assert!(arm_only.fmi2.is_none());
    assert!(!out.join("ClogContact.fmu").exists());
    assert!(out.join("fmi3/ClogContact.fmu").exists() && arm.exists());
}
