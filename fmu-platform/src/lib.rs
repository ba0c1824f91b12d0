//! The platforms an FMU can carry binaries for, and the check that a file is what its platform
//! folder says it is.
//!
//! A platform has an FMI 2.0 folder (`binaries/linux64`, FMI 2.0 §2.4; FMI 2.0 has none for
//! ARM), an FMI 3.0 tuple (`binaries/aarch64-linux`, FMI 3.0 §2.5.1.1) or both, and the Rust
//! targets that build for it ([`Platform::of_triple`]). [`check_library`] reads a file's
//! header (ELF, PE or Mach-O, a universal Mach-O included) and refuses anything but a shared
//! library of the platform's operating system and processor that exports the FMI functions
//! the FMU's interfaces need: a text file, an executable, an x86_64 library in an ARM folder,
//! (Which model a library belongs to cannot be told from its exports: that stays the
//! packager's word.)
#![forbid(unsafe_code)]

use object::{Object, ObjectKind};

/// The operating system a platform's binaries are built for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Os {
    Linux,
    Windows,
    Darwin,
}

/// The processor a platform's binaries are built for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arch {
    X86,
    X86_64,
    Aarch64,
}

impl Arch {
    fn of(a: object::Architecture) -> Option<Arch> {
        match a {
            object::Architecture::X86_64 => Some(Arch::X86_64),
            object::Architecture::I386 => Some(Arch::X86),
            object::Architecture::Aarch64 => Some(Arch::Aarch64),
            _ => None,
        }
    }
    pub fn as_str(self) -> &'static str {
        match self {
            Arch::X86 => "x86",
            Arch::X86_64 => "x86_64",
            Arch::Aarch64 => "aarch64",
        }
    }
}

impl Os {
    fn format(self) -> &'static str {
        match self {
            Os::Linux => "ELF",
            Os::Windows => "PE (Windows DLL)",
            Os::Darwin => "Mach-O",
        }
    }
}

/// One platform an FMU may carry a binary for.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// What `cargo fmu build --bin` and messages call it: the FMI 2.0 folder where there is
    /// one, else the FMI 3.0 tuple.
    pub name: &'static str,
    /// The FMI 2.0 platform folder.
    pub fmi2: Option<&'static str>,
    /// The FMI 3.0 platform tuple.
    pub fmi3: Option<&'static str>,
    pub os: Os,
    pub arch: Arch,
}

/// Every platform this exporter packages. `darwin64` holds an x86_64 or a universal
/// (x86_64 + arm64) library; in the FMI 3.0 FMU it goes to `x86_64-darwin`.
pub const PLATFORMS: [Platform; 9] = [
    p(
        "linux64",
        Some("linux64"),
        Some("x86_64-linux"),
        Os::Linux,
        Arch::X86_64,
    ),
    p(
        "linux32",
        Some("linux32"),
        Some("x86-linux"),
        Os::Linux,
        Arch::X86,
    ),
    p(
        "aarch64-linux",
        None,
        Some("aarch64-linux"),
        Os::Linux,
        Arch::Aarch64,
    ),
    p(
        "win64",
        Some("win64"),
        Some("x86_64-windows"),
        Os::Windows,
        Arch::X86_64,
    ),
    p(
        "win32",
        Some("win32"),
        Some("x86-windows"),
        Os::Windows,
        Arch::X86,
    ),
    p(
        "aarch64-windows",
        None,
        Some("aarch64-windows"),
        Os::Windows,
        Arch::Aarch64,
    ),
    p(
        "darwin64",
        Some("darwin64"),
        Some("x86_64-darwin"),
        Os::Darwin,
        Arch::X86_64,
    ),
    p("darwin32", Some("darwin32"), None, Os::Darwin, Arch::X86),
    p(
        "aarch64-darwin",
        None,
        Some("aarch64-darwin"),
        Os::Darwin,
        Arch::Aarch64,
    ),
];

const fn p(
    name: &'static str,
    fmi2: Option<&'static str>,
    fmi3: Option<&'static str>,
    os: Os,
    arch: Arch,
) -> Platform {
    Platform {
        name,
        fmi2,
        fmi3,
        os,
        arch,
    }
}

impl Platform {
    /// The platform of a name: an FMI 2.0 folder (`win64`) or an FMI 3.0 tuple
    /// (`x86_64-windows`, `aarch64-linux`).
    pub fn by_name(name: &str) -> Result<&'static Platform, String> {
        PLATFORMS
            .iter()
            .find(|p| p.name == name || p.fmi2 == Some(name) || p.fmi3 == Some(name))
            .ok_or_else(|| {
                let known: Vec<_> = PLATFORMS.iter().map(|p| p.name).collect();
                format!(
                    "unknown platform '{name}' (known: {}, or an FMI 3.0 tuple such as x86_64-windows)",
                    known.join(", ")
                )
            })
    }

    /// The platform a Rust target triple builds for: `x86_64-pc-windows-gnu` → win64,
    /// `aarch64-unknown-linux-gnu` → aarch64-linux; zig's glibc suffix
    /// (`x86_64-unknown-linux-gnu.2.17`) is allowed.
    pub fn of_triple(triple: &str) -> Result<&'static Platform, String> {
        let t = triple.split_once('.').map_or(triple, |(t, _)| t);
        let arch = match t.split('-').next().unwrap_or("") {
            "x86_64" => Arch::X86_64,
            "i686" | "i586" | "i386" => Arch::X86,
            "aarch64" | "arm64" => Arch::Aarch64,
            a => {
                return Err(format!(
                    "target {triple}: no FMI platform for processor '{a}' (x86_64, i686 and aarch64 have one)"
                ))
            }
        };
        let os = if t.contains("-linux") {
            Os::Linux
        } else if t.contains("-windows") {
            Os::Windows
        } else if t.contains("-apple-darwin") {
            Os::Darwin
        } else {
            return Err(format!(
                "target {triple}: no FMI platform for its operating system (Linux, Windows and macOS have one)"
            ));
        };
        PLATFORMS
            .iter()
            .filter(|p| p.name != "darwin32")
            .find(|p| p.os == os && p.arch == arch)
            .ok_or_else(|| format!("target {triple}: no FMI platform"))
    }

    /// What its binaries must be, in words: "a PE (Windows DLL) x86_64 shared library".
    pub fn wanted(&self) -> String {
        format!("{} {} shared library", self.os.format(), self.arch.as_str())
    }

    /// The library's file name inside the FMU: `{id}.so`, `{id}.dll`, `{id}.dylib`.
    pub fn file_name(&self, id: &str) -> String {
        match self.os {
            Os::Linux => format!("{id}.so"),
            Os::Windows => format!("{id}.dll"),
            Os::Darwin => format!("{id}.dylib"),
        }
    }

    /// The file name a Rust build writes for the cdylib `id`: `lib{id}.so`, `{id}.dll`,
    /// `lib{id}.dylib`.
    pub fn built_name(&self, id: &str) -> String {
        match self.os {
            Os::Windows => format!("{id}.dll"),
            _ => format!("lib{}", self.file_name(id)),
        }
    }
}

/// The interfaces an FMU's description declares; they decide which functions its binaries
/// must export.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Interfaces {
    pub co_simulation: bool,
    pub model_exchange: bool,
}

/// FMI 2.0's functions common to both interfaces (fmi2Functions.h).
pub const FMI2_COMMON: [&str; 25] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
];

/// FMI 2.0 Co-Simulation's own functions.
pub const FMI2_CS: [&str; 9] = [
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// FMI 2.0 Model Exchange's own functions.
pub const FMI2_ME: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetNominalsOfContinuousStates",
];

/// FMI 3.0's functions every FMU exports, whatever its interfaces (fmi3FunctionTypes.h).
pub const FMI3_COMMON: [&str; 58] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
];

/// FMI 3.0 Co-Simulation's own functions.
pub const FMI3_CS: [&str; 4] = [
    "fmi3InstantiateCoSimulation",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
];

/// FMI 3.0 Model Exchange's own functions.
pub const FMI3_ME: [&str; 11] = [
    "fmi3InstantiateModelExchange",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
];

/// The FMI 2.0 functions a binary of an FMU with these interfaces must export.
pub fn fmi2_functions(i: Interfaces) -> Vec<&'static str> {
    select(i, &FMI2_COMMON, &FMI2_CS, &FMI2_ME)
}

/// The FMI 3.0 functions a binary of an FMU with these interfaces must export.
pub fn fmi3_functions(i: Interfaces) -> Vec<&'static str> {
    select(i, &FMI3_COMMON, &FMI3_CS, &FMI3_ME)
}

fn select(
    i: Interfaces,
    common: &[&'static str],
    cs: &[&'static str],
    me: &[&'static str],
) -> Vec<&'static str> {
    let mut f = common.to_vec();
    if i.co_simulation {
        f.extend(cs);
    }
    if i.model_exchange {
        f.extend(me);
    }
    f
}

/// What a file is, in a few words: "ELF x86_64 shared library", "PE aarch64 executable",
/// "universal Mach-O (x86_64, aarch64)", "not an object file".
pub fn describe(bytes: &[u8]) -> String {
    match object::FileKind::parse(bytes) {
        Ok(object::FileKind::MachOFat32) | Ok(object::FileKind::MachOFat64) => {
            let arches: Vec<String> = fat_slices(bytes)
                .unwrap_or_default()
                .iter()
                .map(|s| describe(s))
                .collect();
            format!("universal Mach-O [{}]", arches.join("; "))
        }
        Ok(_) => match object::File::parse(bytes) {
            Ok(f) => {
                let format = match f.format() {
                    object::BinaryFormat::Elf => "ELF",
                    object::BinaryFormat::Pe => "PE",
                    object::BinaryFormat::MachO => "Mach-O",
                    _ => "object",
                };
                let arch = Arch::of(f.architecture())
                    .map(Arch::as_str)
                    .map_or_else(|| format!("{:?}", f.architecture()), str::to_string);
                let kind = match f.kind() {
                    ObjectKind::Dynamic if is_pie(&f) => "executable",
                    ObjectKind::Dynamic => "shared library",
                    ObjectKind::Executable => "executable",
                    ObjectKind::Relocatable => "relocatable object",
                    _ => "file",
                };
                format!("{format} {arch} {kind}")
            }
            Err(e) => format!("unreadable object file ({e})"),
        },
        Err(_) => {
            let head: String = bytes
                .iter()
                .take(8)
                .map(|b| format!("{b:02x}"))
                .collect::<Vec<_>>()
                .join(" ");
            format!("not an object file (it starts with {head})")
        }
    }
}

fn fat_slices(bytes: &[u8]) -> Result<Vec<&[u8]>, String> {
    use object::read::macho::{FatArch, MachOFatFile32, MachOFatFile64};
    let e = |e: object::Error| format!("unreadable universal Mach-O: {e}");
    match object::FileKind::parse(bytes).map_err(e)? {
        object::FileKind::MachOFat32 => {
            let f = MachOFatFile32::parse(bytes).map_err(e)?;
            f.arches()
                .iter()
                .map(|a| a.data(bytes).map_err(e))
                .collect()
        }
        object::FileKind::MachOFat64 => {
            let f = MachOFatFile64::parse(bytes).map_err(e)?;
            f.arches()
                .iter()
                .map(|a| a.data(bytes).map_err(e))
                .collect()
        }
        _ => Err("not a universal Mach-O".into()),
    }
}

/// Checks that `bytes` is a shared library of `platform` exporting every function of
/// `required`; the error says what the file is instead and what is missing.
/// A universal Mach-O passes for a darwin platform when it holds a slice of the platform's
/// processor and every slice passes.
pub fn check_library(bytes: &[u8], platform: &Platform, required: &[&str]) -> Result<(), String> {
    let fat = matches!(
        object::FileKind::parse(bytes),
        Ok(object::FileKind::MachOFat32 | object::FileKind::MachOFat64)
    );
    if fat {
        if platform.os != Os::Darwin {
            return Err(format!(
                "found {}; {} needs {}",
                describe(bytes),
                platform.name,
                platform.wanted()
            ));
        }
        let slices = fat_slices(bytes)?;
        let mut has_own = false;
        for s in &slices {
            let f = object::File::parse(*s).map_err(|e| format!("a slice is unreadable: {e}"))?;
            let arch = Arch::of(f.architecture());
            has_own |= arch == Some(platform.arch);
            check_one(&f, s, platform.os, arch, required)?;
        }
        if !has_own {
            return Err(format!(
                "found {}, with no {} slice; {} needs {}",
                describe(bytes),
                platform.arch.as_str(),
                platform.name,
                platform.wanted()
            ));
        }
        return Ok(());
    }
    let wrong = || {
        format!(
            "found {}; {} needs {}",
            describe(bytes),
            platform.name,
            platform.wanted()
        )
    };
    let f = object::File::parse(bytes).map_err(|_| wrong())?;
    let arch = Arch::of(f.architecture());
    if arch != Some(platform.arch) || !format_matches(&f, platform.os) {
        return Err(wrong());
    }
    check_one(&f, bytes, platform.os, arch, required)
}

/// A position-independent executable is an ELF shared object too; it has a program
/// interpreter (a PT_INTERP program header, which stripping the sections leaves), a library
/// has none.
fn is_pie(f: &object::File) -> bool {
    use object::read::elf::{FileHeader, ProgramHeader};
    fn interp<E: FileHeader>(f: &object::read::elf::ElfFile<E>) -> bool {
        let e = f.endian();
        f.elf_program_headers()
            .iter()
            .any(|p| p.p_type(e) == object::elf::PT_INTERP)
    }
    match f {
        object::File::Elf32(f) => interp(f),
        object::File::Elf64(f) => interp(f),
        _ => false,
    }
}

fn format_matches(f: &object::File, os: Os) -> bool {
    matches!(
        (f.format(), os),
        (object::BinaryFormat::Elf, Os::Linux)
            | (object::BinaryFormat::Pe, Os::Windows)
            | (object::BinaryFormat::MachO, Os::Darwin)
    )
}

fn check_one(
    f: &object::File,
    bytes: &[u8],
    os: Os,
    arch: Option<Arch>,
    required: &[&str],
) -> Result<(), String> {
    if !format_matches(f, os) {
        return Err(format!(
            "found {} in it, not a {} library",
            describe(bytes),
            os.format()
        ));
    }
    if arch.is_none() {
        return Err(format!(
            "found {}: a processor no FMI platform names",
            describe(bytes)
        ));
    }
    if f.kind() != ObjectKind::Dynamic || is_pie(f) {
        return Err(format!("found {}, not a shared library", describe(bytes)));
    }
    let exports = f
        .exports()
        .map_err(|e| format!("the exports of the {} are unreadable: {e}", describe(bytes)))?;
    let names: std::collections::HashSet<&[u8]> = exports
        .iter()
        .map(|e| {
            let n = e.name();
            // Mach-O prefixes C symbols with an underscore
            match (os, n.first()) {
                (Os::Darwin, Some(b'_')) => &n[1..],
                _ => n,
            }
        })
        .collect();
    let missing: Vec<&str> = required
        .iter()
        .copied()
        .filter(|r| !names.contains(r.as_bytes()))
        .collect();
    if !missing.is_empty() {
        let shown: Vec<&str> = missing.iter().copied().take(6).collect();
        return Err(format!(
            "found {} that does not export {} of the {} FMI functions it must: {}{}",
            describe(bytes),
            missing.len(),
            required.len(),
            shown.join(", "),
            if missing.len() > shown.len() {
                ", …"
            } else {
                ""
            }
        ));
    }
    Ok(())
}

/// The processor types of Mach-O headers (`CPU_TYPE_X86_64`, `CPU_TYPE_ARM64`).
pub const MACHO_X86_64: u32 = 0x0100_0007;
pub const MACHO_ARM64: u32 = 0x0100_000c;

/// A universal (fat) Mach-O of thin 64-bit Mach-O libraries, each slice at a 16 KiB boundary
/// (what `lipo -create` writes): the `darwin64` library of an FMI 2.0 FMU that serves Intel and
/// Apple-silicon Macs from the `x86_64-darwin` and `aarch64-darwin` builds.
pub fn universal(slices: &[&[u8]]) -> Result<Vec<u8>, String> {
    const ALIGN: u32 = 14;
    let mut v = Vec::new();
    v.extend_from_slice(&0xcafe_babe_u32.to_be_bytes());
    v.extend_from_slice(&(slices.len() as u32).to_be_bytes());
    let mut at = 1usize << ALIGN;
    let mut body = Vec::new();
    for b in slices {
        if b.len() < 12 || b[..4] != 0xfeed_facf_u32.to_le_bytes() {
            return Err(format!(
                "a universal Mach-O is made of thin 64-bit Mach-O files, not of {}",
                describe(b)
            ));
        }
        let word = |o: usize| u32::from_le_bytes([b[o], b[o + 1], b[o + 2], b[o + 3]]);
        let (Ok(offset), Ok(size)) = (u32::try_from(at), u32::try_from(b.len())) else {
            return Err("a universal Mach-O of 32-bit offsets holds at most 4 GiB".into());
        };
        for x in [word(4), word(8), offset, size, ALIGN] {
            v.extend_from_slice(&x.to_be_bytes());
        }
        let padded = b.len().div_ceil(1 << ALIGN) << ALIGN;
        body.extend_from_slice(b);
        body.resize(body.len() + padded - b.len(), 0);
        at += padded;
    }
    v.resize(1 << ALIGN, 0);
    v.extend_from_slice(&body);
    Ok(v)
}

/// Minimal binaries for tests of the checks and the packaging (no platform's toolchain makes
/// them here).
#[doc(hidden)]
pub mod synthetic {
    /// A minimal Mach-O 64 file: one __TEXT segment with one section, a symbol table whose
    /// external definitions (LC_DYSYMTAB) are `names` with the underscore C symbols get, of
    /// the file type `filetype` (6: a dylib, 2: an executable).
    pub fn macho(cpu: u32, filetype: u32, names: &[&str]) -> Vec<u8> {
        let w = |v: &mut Vec<u8>, x: u32| v.extend_from_slice(&x.to_le_bytes());
        let w64 = |v: &mut Vec<u8>, x: u64| v.extend_from_slice(&x.to_le_bytes());
        let name16 = |v: &mut Vec<u8>, n: &str| {
            let mut b = [0u8; 16];
            b[..n.len()].copy_from_slice(n.as_bytes());
            v.extend_from_slice(&b);
        };
        let cmds = 152 + 24 + 80;
        let text = 32 + cmds;
        let symoff = text + 16;
        let mut strtab = vec![0u8];
        let mut strx = Vec::new();
        for n in names {
            strx.push(strtab.len() as u32);
            strtab.extend_from_slice(format!("_{n}\0").as_bytes());
        }
        let stroff = symoff + 16 * names.len() as u32;
        let total = stroff as u64 + strtab.len() as u64;
        let mut v = Vec::new();
        for x in [0xfeed_facf, cpu, 3, filetype, 3, cmds, 0, 0] {
            w(&mut v, x);
        }
        // LC_SEGMENT_64 __TEXT with one section __text
        w(&mut v, 0x19);
        w(&mut v, 152);
        name16(&mut v, "__TEXT");
        for x in [0, total, 0, total] {
            w64(&mut v, x);
        }
        for x in [5, 5, 1, 0] {
            w(&mut v, x);
        }
        name16(&mut v, "__text");
        name16(&mut v, "__TEXT");
        w64(&mut v, text as u64);
        w64(&mut v, 16);
        for x in [text, 0, 0, 0, 0x8000_0400, 0, 0, 0] {
            w(&mut v, x);
        }
        // LC_SYMTAB, LC_DYSYMTAB: every symbol an external definition
        for x in [
            0x2,
            24,
            symoff,
            names.len() as u32,
            stroff,
            strtab.len() as u32,
        ] {
            w(&mut v, x);
        }
        w(&mut v, 0xb);
        w(&mut v, 80);
        for x in [0, 0, 0, names.len() as u32, names.len() as u32, 0] {
            w(&mut v, x);
        }
        for _ in 0..12 {
            w(&mut v, 0);
        }
        v.extend_from_slice(&[0u8; 16]); // the section's bytes
        for x in strx {
            w(&mut v, x);
            v.extend_from_slice(&[0x0f, 1, 0, 0]); // N_SECT | N_EXT, section 1
            w64(&mut v, text as u64);
        }
        v.extend_from_slice(&strtab);
        assert_eq!(v.len() as u64, total);
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triples_map_to_their_platform_folders_and_tuples() {
        let t = |s| Platform::of_triple(s).map(|p| (p.fmi2, p.fmi3));
        assert_eq!(
            t("x86_64-unknown-linux-gnu.2.17"),
            Ok((Some("linux64"), Some("x86_64-linux")))
        );
        assert_eq!(
            t("x86_64-pc-windows-gnu"),
            Ok((Some("win64"), Some("x86_64-windows")))
        );
        assert_eq!(
            t("x86_64-pc-windows-msvc"),
            Ok((Some("win64"), Some("x86_64-windows")))
        );
        assert_eq!(
            t("aarch64-unknown-linux-gnu"),
            Ok((None, Some("aarch64-linux")))
        );
        assert_eq!(
            t("aarch64-apple-darwin"),
            Ok((None, Some("aarch64-darwin")))
        );
        assert_eq!(
            t("x86_64-apple-darwin"),
            Ok((Some("darwin64"), Some("x86_64-darwin")))
        );
        assert_eq!(
            t("i686-pc-windows-gnu"),
            Ok((Some("win32"), Some("x86-windows")))
        );
        assert!(t("riscv64gc-unknown-linux-gnu").is_err());
        assert!(t("x86_64-unknown-freebsd").is_err());
        assert!(t("wasm32-wasip2").is_err());
    }

    #[test]
    fn names_are_folders_or_tuples() {
        assert_eq!(Platform::by_name("win64").unwrap().name, "win64");
        assert_eq!(Platform::by_name("x86_64-windows").unwrap().name, "win64");
        assert_eq!(
            Platform::by_name("aarch64-linux").unwrap().fmi3,
            Some("aarch64-linux")
        );
        let e = Platform::by_name("win65").unwrap_err();
        assert!(e.contains("win64") && e.contains("aarch64-linux"), "{e}");
        let w = Platform::by_name("win64").unwrap();
        assert_eq!(w.file_name("M"), "M.dll");
        assert_eq!(w.built_name("M"), "M.dll");
        let l = Platform::by_name("linux64").unwrap();
        assert_eq!(l.built_name("M"), "libM.so");
        let d = Platform::by_name("aarch64-darwin").unwrap();
        assert_eq!(d.built_name("M"), "libM.dylib");
    }

    #[test]
    fn the_interfaces_decide_the_functions() {
        let cs = Interfaces {
            co_simulation: true,
            model_exchange: false,
        };
        let both = Interfaces {
            co_simulation: true,
            model_exchange: true,
        };
        assert_eq!(fmi2_functions(cs).len(), 34);
        assert_eq!(fmi2_functions(both).len(), 44);
        assert_eq!(fmi3_functions(both).len(), 73);
        assert!(!fmi2_functions(cs).contains(&"fmi2GetDerivatives"));
    }

    #[test]
    fn text_and_truncated_headers_are_not_libraries() {
        let linux = Platform::by_name("linux64").unwrap();
        let win = Platform::by_name("win64").unwrap();
        let e = check_library(b"a text file\n", win, &["fmi2DoStep"]).unwrap_err();
        assert!(
            e.contains("not an object file") && e.contains("win64"),
            "{e}"
        );
        // an ELF magic and nothing else
        let e = check_library(b"\x7fELF\x02\x01\x01\0", linux, &[]).unwrap_err();
        assert!(e.contains("linux64"), "{e}");
        assert!(check_library(&[], linux, &[]).is_err());
    }

    /// This test program itself: an executable of the host, not a library.
    #[test]
    fn an_executable_is_refused_and_named() {
        let exe = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        let host = if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
            Platform::by_name("linux64").unwrap()
        } else {
            return; // the check of real libraries runs in tests/tests/binary.rs
        };
        let e = check_library(&exe, host, &[]).unwrap_err();
        assert!(e.contains("executable"), "{e}");
        let e = check_library(&exe, Platform::by_name("win64").unwrap(), &[]).unwrap_err();
        assert!(e.contains("ELF x86_64") && e.contains("PE"), "{e}");
        let e = check_library(&exe, Platform::by_name("aarch64-linux").unwrap(), &[]).unwrap_err();
        assert!(e.contains("aarch64"), "{e}");
    }

    use super::synthetic::macho;
    const X86_64: u32 = MACHO_X86_64;
    const ARM64: u32 = MACHO_ARM64;
    fn fat(slices: &[(u32, &[u8])]) -> Vec<u8> {
        universal(&slices.iter().map(|s| s.1).collect::<Vec<_>>()).unwrap()
    }

    #[test]
    fn mach_o_libraries_are_read_with_their_underscores_and_slices() {
        let by = |n| Platform::by_name(n).unwrap();
        let want = ["fmi2GetVersion", "fmi3GetVersion", "fmi2DoStep"];
        let intel = macho(X86_64, 6, &want);
        let arm = macho(ARM64, 6, &want);
        assert_eq!(describe(&intel), "Mach-O x86_64 shared library");
        assert_eq!(check_library(&intel, by("darwin64"), &want), Ok(()));
        assert_eq!(check_library(&arm, by("aarch64-darwin"), &want), Ok(()));
        // the bytes at an odd address (a file's bytes may sit anywhere: zig's dylibs did not
        // parse until the reader stopped asking for aligned headers)
        let mut odd = vec![0u8];
        odd.extend_from_slice(&intel);
        assert_eq!(check_library(&odd[1..], by("darwin64"), &want), Ok(()));
        let mut odd = vec![0u8];
        odd.extend_from_slice(&std::fs::read(std::env::current_exe().unwrap()).unwrap());
        assert!(
            !describe(&odd[1..]).starts_with("unreadable"),
            "{}",
            describe(&odd[1..])
        );
        let e = check_library(&intel, by("aarch64-darwin"), &want).unwrap_err();
        assert!(e.contains("found Mach-O x86_64 shared library"), "{e}");
        let e = check_library(&intel, by("linux64"), &want).unwrap_err();
        assert!(e.contains("Mach-O") && e.contains("ELF"), "{e}");
        let e = check_library(&macho(X86_64, 6, &want[..2]), by("darwin64"), &want).unwrap_err();
        assert!(
            e.contains("does not export 1 of the 3") && e.contains("fmi2DoStep"),
            "{e}"
        );
        let e = check_library(&macho(X86_64, 2, &want), by("darwin64"), &want).unwrap_err();
        assert!(e.contains("executable"), "{e}");
        // universal: both processors serve darwin64 (x86_64) and aarch64-darwin
        let both = fat(&[(X86_64, &intel), (ARM64, &arm)]);
        assert!(describe(&both).starts_with("universal Mach-O"));
        assert_eq!(check_library(&both, by("darwin64"), &want), Ok(()));
        assert_eq!(check_library(&both, by("aarch64-darwin"), &want), Ok(()));
        let e = check_library(&fat(&[(ARM64, &arm)]), by("darwin64"), &want).unwrap_err();
        assert!(e.contains("no x86_64 slice"), "{e}");
        // every slice must pass, not only the platform's own
        let half = fat(&[(X86_64, &intel), (ARM64, &macho(ARM64, 6, &want[..1]))]);
        let e = check_library(&half, by("darwin64"), &want).unwrap_err();
        assert!(e.contains("does not export 2 of the 3"), "{e}");
        let e = check_library(&both, by("win64"), &want).unwrap_err();
        assert!(e.contains("universal Mach-O") && e.contains("PE"), "{e}");
    }
}
