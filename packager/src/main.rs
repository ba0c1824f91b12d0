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
        _ => packager::entries()
            .into_iter()
            .chain(packager::test_entries())
            .collect(),
    };
    match argv.as_slice() {
        ["fmu" | "test-fmu", lib_dir, out] => {
            for e in &entries {
                let lib = Path::new(lib_dir).join(format!("lib{}.so", e.identifier));
                match packager::package(e, &lib, Path::new(out)) {
                    Ok(p) => println!("wrote {}", p.display()),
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
            eprintln!("usage: packager fmu|test-fmu <lib-dir> <out-dir> | packager xml <model-identifier>");
            ExitCode::from(2)
        }
    }
}
