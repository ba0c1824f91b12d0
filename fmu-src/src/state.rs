//! FMU state: in-memory snapshots and the versioned, self-checking serialised form.
//!
//! Blob layout (little endian):
//! `magic "RSFMUST\0"` · `format u32` · `guid length u16` · `guid bytes` ·
//! `payload length u64` · `payload (postcard)` · `FNV-1a 64 checksum of all before`.
//! A blob of another model or interface (GUID), another format version, a truncated or
//! altered blob is refused with a message saying which.
use crate::instance::{Clock, FmiState};
use crate::model::FmuModel;
use serde::{Deserialize, Serialize};

pub const MAGIC: &[u8; 8] = b"RSFMUST\0";
pub const FORMAT_VERSION: u32 = 1;

/// A saved instance state (what fmi2GetFMUstate hands out, boxed).
#[derive(Clone, Serialize, Deserialize)]
#[repr(C)]
pub struct Snapshot<M> {
    /// Identifies the model type, so a snapshot of another FMU is refused.
    pub tag: [u8; 16],
    pub model: M,
    pub clock: Clock,
    pub state: FmiState,
    pub init_dirty: bool,
    pub terminate_requested: bool,
}

/// A per-model, per-interface tag derived from the GUID.
pub fn tag_of(g: &str) -> [u8; 16] {
    let mut t = [0u8; 16];
    let h1 = fnv1a(g.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let h2 = fnv1a(g.as_bytes(), 0x8422_2325_cbf2_9ce4);
    t[..8].copy_from_slice(&h1.to_le_bytes());
    t[8..].copy_from_slice(&h2.to_le_bytes());
    t
}

pub fn fnv1a(bytes: &[u8], seed: u64) -> u64 {
    let mut h = seed;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

pub fn serialize<M: FmuModel>(s: &Snapshot<M>, g: &str) -> Result<Vec<u8>, String> {
    let payload =
        postcard::to_allocvec(s).map_err(|e| format!("cannot serialise the state: {e}"))?;
    let mut out = Vec::with_capacity(payload.len() + g.len() + 40);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(g.len() as u16).to_le_bytes());
    out.extend_from_slice(g.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let sum = fnv1a(&out, 0xcbf2_9ce4_8422_2325);
    out.extend_from_slice(&sum.to_le_bytes());
    Ok(out)
}

fn take<'a>(b: &mut &'a [u8], n: usize) -> Result<&'a [u8], String> {
    if b.len() < n {
        return Err(format!(
            "the state blob is truncated ({} bytes missing)",
            n - b.len()
        ));
    }
    let (h, t) = b.split_at(n);
    *b = t;
    Ok(h)
}

/// Decodes a blob for the model whose GUID is `own`.
pub fn deserialize<M: FmuModel>(blob: &[u8], own: &str) -> Result<Snapshot<M>, String> {
    let mut b = blob;
    if take(&mut b, 8)? != MAGIC {
        return Err("not a serialised FMU state of this exporter (bad magic)".into());
    }
    let fmt = u32::from_le_bytes(take(&mut b, 4)?.try_into().expect("4 bytes"));
    if fmt != FORMAT_VERSION {
        return Err(format!(
            "state format version {fmt}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let glen = u16::from_le_bytes(take(&mut b, 2)?.try_into().expect("2 bytes")) as usize;
    let g = String::from_utf8_lossy(take(&mut b, glen)?).into_owned();
    if g != own {
        return Err(format!(
            "the state belongs to another model or interface version (GUID {g}); this is {} {own}",
            M::info().model_identifier
        ));
    }
    let plen = u64::from_le_bytes(take(&mut b, 8)?.try_into().expect("8 bytes"));
    if plen > b.len() as u64 {
        return Err(format!(
            "the state blob is truncated (payload of {plen} bytes announced)"
        ));
    }
    let payload = take(&mut b, plen as usize)?;
    let sum = u64::from_le_bytes(take(&mut b, 8)?.try_into().expect("8 bytes"));
    let body_len = blob.len() - b.len() - 8;
    if fnv1a(&blob[..body_len], 0xcbf2_9ce4_8422_2325) != sum {
        return Err("the state blob is corrupt (checksum mismatch)".into());
    }
    if !b.is_empty() {
        return Err(format!("the state blob has {} trailing bytes", b.len()));
    }
    let s: Snapshot<M> = postcard::from_bytes(payload)
        .map_err(|e| format!("the state payload does not decode: {e}"))?;
    if s.tag != tag_of(own) {
        return Err("the state payload belongs to another model".into());
    }
    Ok(s)
}
