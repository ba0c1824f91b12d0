//! The test harness: the raw FMI 2.0 host of fmu-check (re-exported), where the
//! workspace's FMUs are, and the C master used by the host-agreement tests.
pub use fmu_check::host::*;
pub use fmu_check::{fuzz, oracle};
use std::path::{Path, PathBuf};

pub mod monolithic;

/// The workspace root (tests run with the crate directory as cwd).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .to_path_buf()
}

/// One FMU of the repository's registry (`[[workspace.metadata.fmus]]` in the root
/// Cargo.toml, which `make fmu` exports).
#[derive(Debug, Clone)]
pub struct Registered {
    pub id: String,
    pub role: String,
    /// The folder of its crate, relative to the workspace root.
    pub crate_dir: String,
}

impl Registered {
    /// Where `make fmu` writes it: target/fmu (shipped), target/fmu-test (fixture), or the
    /// example crate's own target/fmu.
    pub fn packaged(&self) -> PathBuf {
        let dir = match self.role.as_str() {
            "shipped" => root().join("target/fmu"),
            "fixture" => root().join("target/fmu-test"),
            _ => root().join(&self.crate_dir).join("target/fmu"),
        };
        let p = dir.join(format!("{}.fmu", self.id));
        assert!(
            p.exists(),
            "{} is missing: run `make fmu` first",
            p.display()
        );
        p
    }
}

/// The registry, in its order.
pub fn registry() -> Vec<Registered> {
    let path = root().join("Cargo.toml");
    let doc: toml::Table = std::fs::read_to_string(&path)
        .expect("the root manifest")
        .parse()
        .expect("the root manifest is TOML");
    let list = doc["workspace"]["metadata"]["fmus"]
        .as_array()
        .expect("[[workspace.metadata.fmus]] in the root Cargo.toml");
    list.iter()
        .map(|e| {
            let f = |k: &str| e[k].as_str().expect("id, crate and role").to_string();
            Registered {
                id: f("id"),
                role: f("role"),
                crate_dir: f("crate"),
            }
        })
        .collect()
}

/// The identifiers of the shipped FMUs (role `shipped` in the registry).
pub fn shipped() -> Vec<String> {
    registry()
        .into_iter()
        .filter(|r| r.role == "shipped")
        .map(|r| r.id)
        .collect()
}

/// `target/fmu/<id>.fmu`, or a panic telling how to build it.
pub fn fmu_path(id: &str) -> PathBuf {
    let p = root().join("target/fmu").join(format!("{id}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run `make fmu` first",
        p.display()
    );
    p
}

/// `Unpacked::new("LeachateRobot")`: a workspace FMU, unpacked.
pub trait UnpackedExt {
    fn new(id: &str) -> Self;
}

impl UnpackedExt for Unpacked {
    fn new(id: &str) -> Self {
        Self::from_file(&fmu_path(id), id)
    }
}

/// The bytes of the member `name` of the FMU (a zip) at `fmu`.
pub fn fmu_member(fmu: &Path, name: &str) -> Vec<u8> {
    use std::io::Read;
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut f = z
        .by_name(name)
        .unwrap_or_else(|_| panic!("{} has no {name}", fmu.display()));
    let mut b = Vec::new();
    f.read_to_end(&mut b).unwrap();
    b
}

/// `target/fmu-test/<id>.fmu` (test fixtures).
pub fn test_fmu_path(id: &str) -> PathBuf {
    let p = root().join("target/fmu-test").join(format!("{id}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run `make fmu` first",
        p.display()
    );
    p
}

/// The FMI 2.0 headers shipped with the fmi-rs crate (found through `cargo metadata`).
pub fn fmi2_headers() -> PathBuf {
    let out = std::process::Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1"])
        .current_dir(root())
        .output()
        .expect("cargo metadata");
    let text = String::from_utf8_lossy(&out.stdout);
    let key = "\"manifest_path\":\"";
    for part in text.split(key).skip(1) {
        let path = &part[..part.find('"').expect("closing quote")];
        if path.contains("/fmi-rs-") {
            let dir = Path::new(path)
                .parent()
                .expect("crate dir")
                .join("src/c/include");
            if dir.join("fmi2Functions.h").exists() {
                return dir;
            }
        }
    }
    panic!("fmi2Functions.h not found in the fmi-rs crate sources");
}

/// Compiles `tests/c/c_master.c` (once per test binary) and returns its path.
pub fn c_master() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let exe = root().join("target/c_master");
            let status = std::process::Command::new("cc")
                .args(["-O2", "-g", "-Wall", "-o"])
                .arg(&exe)
                .arg(root().join("tests/c/c_master.c"))
                .arg("-I")
                .arg(fmi2_headers())
                .arg("-ldl")
                .status()
                .expect("run cc");
            assert!(status.success(), "compiling c_master.c failed");
            exe
        })
        .clone()
}

/// The layout of a serialised FMU state of this exporter (fmu-src/src/state.rs): magic,
/// format, GUID, payload length, payload, SHA-256. Tests forge blobs with these.
pub mod state_blob {
    use sha2::{Digest, Sha256};

    /// Where the payload sits in a blob: (start, end).
    pub fn payload_span(blob: &[u8]) -> (usize, usize) {
        let glen = u16::from_le_bytes([blob[12], blob[13]]) as usize;
        (14 + glen + 8, blob.len() - 32)
    }

    /// Re-seals a blob after its payload changed (in content or length): the length
    /// field and the SHA-256 recomputed, so only the FMU's validation can refuse it.
    pub fn reseal(mut blob: Vec<u8>) -> Vec<u8> {
        let glen = u16::from_le_bytes([blob[12], blob[13]]) as usize;
        let len_at = 14 + glen;
        let body = blob.len() - 32;
        let plen = (body - len_at - 8) as u64;
        blob[len_at..len_at + 8].copy_from_slice(&plen.to_le_bytes());
        let d = Sha256::digest(&blob[..body]);
        blob[body..].copy_from_slice(&d);
        blob
    }
}
