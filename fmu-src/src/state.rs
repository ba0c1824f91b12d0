//! FMU state: in-memory snapshots and the versioned, self-checking serialised form.
//!
//! Blob layout (little endian):
//! `magic "RSFMUST\0"` · `format u32` · `guid length u16` · `guid bytes` ·
//! `payload length u64` · `payload (postcard)` · `SHA-256 of all before (32 bytes)`.
//! A blob of another model or interface (GUID), another format version, a truncated or
//! altered blob, or one larger than [`MAX_STATE_BYTES`], is refused with a message
//! saying which.
//!
//! The digest proves integrity, not authenticity: anyone can recompute it for a forged
//! payload. What protects an instance from a forged state is the validation that every
//! decoded state passes before it replaces anything ([`crate::Instance::check_snapshot`]).
use crate::lifecycle::{Clock, FmiState};
use crate::model::FmuModel;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

pub const MAGIC: &[u8; 8] = b"RSFMUST\0";
/// Version 1 ended in an FNV-1a 64 checksum; version 2 in a SHA-256 digest.
pub const FORMAT_VERSION: u32 = 2;
/// The largest serialised state written or read (bytes). A model's blob is its fixed
/// part plus its Strings, each at most [`crate::instance::MAX_STRING_BYTES`].
pub const MAX_STATE_BYTES: usize = 16 * 1024 * 1024;
const DIGEST_BYTES: usize = 32;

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

/// A per-model, per-interface tag derived from the GUID (its SHA-256, first 16 bytes).
pub fn tag_of(g: &str) -> [u8; 16] {
    let d = Sha256::digest(g.as_bytes());
    let mut t = [0u8; 16];
    t.copy_from_slice(&d[..16]);
    t
}

pub fn serialize<M: FmuModel>(s: &Snapshot<M>, g: &str) -> Result<Vec<u8>, String> {
    let payload =
        postcard::to_allocvec(s).map_err(|e| format!("cannot serialise the state: {e}"))?;
    let mut out = Vec::with_capacity(payload.len() + g.len() + 54);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(g.len() as u16).to_le_bytes());
    out.extend_from_slice(g.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let sum = Sha256::digest(&out);
    out.extend_from_slice(&sum);
    if out.len() > MAX_STATE_BYTES {
        return Err(format!(
            "the state needs {} bytes, more than the {MAX_STATE_BYTES} bytes a state may have",
            out.len()
        ));
    }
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
    if blob.len() > MAX_STATE_BYTES {
        return Err(format!(
            "the state blob of {} bytes is larger than the {MAX_STATE_BYTES} bytes a state may have",
            blob.len()
        ));
    }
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
    let sum = take(&mut b, DIGEST_BYTES)?;
    let body_len = blob.len() - b.len() - DIGEST_BYTES;
    if Sha256::digest(&blob[..body_len]).as_slice() != sum {
        return Err("the state blob is corrupt (SHA-256 checksum mismatch)".into());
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
