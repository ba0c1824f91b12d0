//! `packager fmu <lib-dir> <out-dir>`: package every FMU from the cdylibs in `lib-dir`.
//! `packager test-fmu <lib-dir> <out-dir>`: the same for the test fixtures.
//! `packager xml <model-identifier>`: print one modelDescription.xml.
use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    let entries = match argv.first() {
        Some(&"fmu") => packager::entries(),
        Some(&"test-fmu") => packager::test_entries(),
        Some(&"cross-check") => packager::entries(),
        _ => packager::entries()
            .into_iter()
            .chain(packager::test_entries())
            .collect(),
    };
    match argv.as_slice() {
        ["fmu" | "test-fmu", out, rest @ ..] if !rest.is_empty() && rest[0] == "--bin" => {
            // packager fmu <out> --bin linux64=<dir> --bin win64=<dir> ...: one FMU per model
            // with the library of each platform from the folder its build wrote it to
            let mut dirs = Vec::new();
            let mut it = rest.iter();
            while let Some(flag) = it.next() {
                match (*flag, it.next().and_then(|v| v.split_once('='))) {
                    ("--bin", Some((plat, dir))) => dirs.push((plat, dir)),
                    _ => {
                        eprintln!("packager: expected --bin <platform>=<folder>, got '{flag}'");
                        return ExitCode::from(2);
                    }
                }
            }
            package_all(&entries, &dirs, out)
        }
        // packager fmu <lib-dir> <out>: the same with linux64 only
        ["fmu" | "test-fmu", lib_dir, out] => package_all(&entries, &[("linux64", lib_dir)], out),
        ["cross-check", fmu_dir, out] => {
            // the FMI cross-check folders of the packaged FMUs in <fmu_dir>
            for e in &entries {
                let fmu = Path::new(fmu_dir).join(format!("{}.fmu", e.identifier));
                match packager::write_cross_check(e, &fmu, "linux64", Path::new(out)) {
                    Ok(Some(d)) => println!("wrote {}", d.display()),
                    Ok(None) => {}
                    Err(m) => {
                        eprintln!("packager: {}: {m}", e.identifier);
                        return ExitCode::FAILURE;
                    }
                }
            }
            ExitCode::SUCCESS
        }
        ["xml", id] => match entries.iter().find(|e| e.identifier == *id) {
            Some(e) => match (e.xml)() {
                Ok(x) => {
                    print!("{x}");
                    ExitCode::SUCCESS
                }
                Err(m) => {
                    eprintln!("packager: {id}: {m}");
                    ExitCode::FAILURE
                }
            },
            None => {
                let known: Vec<_> = entries.iter().map(|e| e.identifier).collect();
                eprintln!(
                    "packager: unknown model '{id}'; known: {}",
                    known.join(", ")
                );
                ExitCode::FAILURE
            }
        },
        _ => {
            eprintln!(
                "usage: packager fmu|test-fmu <lib-dir> <out-dir>          (linux64 from <lib-dir>/lib<id>.so)\n       \
                 packager fmu|test-fmu <out-dir> --bin <platform>=<dir>...  (win64: <dir>/<id>.dll, darwin64: <dir>/lib<id>.dylib, ...)\n       \
                 packager cross-check <fmu-dir> <out-dir>                  (FMI cross-check folders of the packaged FMUs)\n       \
                 packager xml <model-identifier>"
            );
            ExitCode::from(2)
        }
    }
}

/// One FMU per entry into `out`, with the library of each `(platform, build folder)`.
fn package_all(entries: &[packager::Entry], dirs: &[(&str, &str)], out: &str) -> ExitCode {
    for e in entries {
        let mut binaries = Vec::new();
        for (plat, dir) in dirs {
            match packager::built_library(Path::new(dir), plat, e.identifier) {
                Ok(lib) => binaries.push((*plat, lib)),
                Err(m) => {
                    eprintln!("packager: {m}");
                    return ExitCode::from(2);
                }
            }
        }
        match packager::package_platforms(e, &binaries, Path::new(out)) {
            Ok(p) => println!("wrote {}", p.display()),
            Err(m) => {
                eprintln!("packager: {}: {m}", e.identifier);
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}
