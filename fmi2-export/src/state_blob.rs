//! The byte layout of a serialized FMU state (`fmi2SerializeFMUstate`), and the checks that
//! a blob read back is one this FMU wrote, whole and unchanged:
//!
//! | bytes | content |
//! | --- | --- |
//! | 8 | magic `FMI2RSST` |
//! | 4 | layout version (little-endian) |
//! | 4 + n | GUID length and GUID |
//! | 8 + m | body length and body (bincode of the saved state) |
//! | 8 | FNV-1a 64 checksum of everything before it |
//!
//! Every length is checked against the bytes actually there before anything is allocated,
//! and the body is decoded with a size limit equal to its length, so a corrupted length can
//! neither allocate nor read past the blob. Any single changed byte changes the checksum.

use bincode::Options;
use serde::Serialize;
use serde::de::DeserializeOwned;

/// Magic bytes at the start of a serialized FMU state.
const MAGIC: &[u8; 8] = b"FMI2RSST";
/// Version of the layout.
const FORMAT: u32 = 2;

/// Why bytes are not a state this FMU can take.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BlobError {
    /// Not a serialized state of this export layer at all.
    #[error("the bytes are not a serialized FMU state of this layer")]
    NotAState,
    /// Another layout version.
    #[error("the serialized state has layout version {0}, this FMU reads version {FORMAT}")]
    Format(u32),
    /// Another FMU's state.
    #[error("the serialized state belongs to another FMU (GUID mismatch)")]
    Foreign,
    /// Shorter or longer than its own lengths say.
    #[error(
        "the serialized state is truncated or has trailing bytes ({have} bytes, its lengths say {expected})"
    )]
    Length {
        /// Bytes given.
        have: usize,
        /// Bytes the header announces.
        expected: u128,
    },
    /// The checksum does not match: bytes were changed.
    #[error("the serialized state is corrupted (checksum mismatch)")]
    Checksum,
    /// The body does not decode into a state.
    #[error("the serialized state is corrupted: {0}")]
    Body(String),
}

/// FNV-1a, 64 bit: every single-byte change of the input changes the hash, since each step
/// (xor a byte, multiply by an odd prime modulo 2^64) is a bijection of the running state.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        hash ^= u64::from(b);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

fn options() -> impl Options {
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .reject_trailing_bytes()
}

/// The blob of `state` for the FMU with `guid`.
pub fn encode<T: Serialize>(guid: &str, state: &T) -> Result<Vec<u8>, String> {
    let body = options().serialize(state).map_err(|e| e.to_string())?;
    let guid = guid.as_bytes();
    let mut bytes = Vec::with_capacity(32 + guid.len() + body.len());
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT.to_le_bytes());
    let guid_len = u32::try_from(guid.len()).map_err(|e| e.to_string())?;
    bytes.extend_from_slice(&guid_len.to_le_bytes());
    bytes.extend_from_slice(guid);
    bytes.extend_from_slice(&(body.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&body);
    let sum = fnv1a(&bytes);
    bytes.extend_from_slice(&sum.to_le_bytes());
    Ok(bytes)
}

/// Reads `n` bytes at `*at`, or fails as truncated.
fn take<'a>(bytes: &'a [u8], at: &mut usize, n: usize) -> Result<&'a [u8], BlobError> {
    let end = at.checked_add(n).filter(|&e| e <= bytes.len());
    let Some(end) = end else {
        return Err(BlobError::Length {
            have: bytes.len(),
            expected: *at as u128 + n as u128,
        });
    };
    let slice = &bytes[*at..end];
    *at = end;
    Ok(slice)
}

fn le_u32(b: &[u8]) -> u32 {
    u32::from_le_bytes([b[0], b[1], b[2], b[3]])
}

fn le_u64(b: &[u8]) -> u64 {
    u64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]])
}

/// The state in `bytes`, written by the FMU with `guid`.
pub fn decode<T: DeserializeOwned>(guid: &str, bytes: &[u8]) -> Result<T, BlobError> {
    if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
        return Err(BlobError::NotAState);
    }
    let mut at = MAGIC.len();
    let format = le_u32(take(bytes, &mut at, 4)?);
    if format != FORMAT {
        return Err(BlobError::Format(format));
    }
    let guid_len = le_u32(take(bytes, &mut at, 4)?) as usize;
    if guid_len != guid.len() {
        return Err(BlobError::Foreign);
    }
    if take(bytes, &mut at, guid_len)? != guid.as_bytes() {
        return Err(BlobError::Foreign);
    }
    let body_len = le_u64(take(bytes, &mut at, 8)?);
    let expected = at as u128 + u128::from(body_len) + 8;
    if expected != bytes.len() as u128 {
        return Err(BlobError::Length {
            have: bytes.len(),
            expected,
        });
    }
    let body_len = body_len as usize;
    let body = take(bytes, &mut at, body_len)?;
    let sum = le_u64(take(bytes, &mut at, 8)?);
    if fnv1a(&bytes[..bytes.len() - 8]) != sum {
        return Err(BlobError::Checksum);
    }
    options()
        .with_limit(body_len as u64)
        .deserialize(body)
        .map_err(|e| BlobError::Body(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    const GUID: &str = "{test}";

    fn blob() -> Vec<u8> {
        encode(GUID, &(vec![1.5f64, 2.5, 3.5], String::from("state"), 7u64)).expect("encode")
    }

    type Body = (Vec<f64>, String, u64);

    #[test]
    fn a_state_reads_back_and_every_single_byte_change_is_refused() {
        let bytes = blob();
        let back: Body = decode(GUID, &bytes).expect("decode");
        assert_eq!(back, (vec![1.5, 2.5, 3.5], "state".into(), 7));
        for i in 0..bytes.len() {
            for flip in [0x01u8, 0x80, 0xff] {
                let mut b = bytes.clone();
                b[i] ^= flip;
                assert!(
                    decode::<Body>(GUID, &b).is_err(),
                    "byte {i} ^ {flip:#x} accepted"
                );
            }
        }
    }

    #[test]
    fn truncated_extended_and_foreign_blobs_are_refused() {
        let bytes = blob();
        for n in 0..bytes.len() {
            assert!(
                decode::<Body>(GUID, &bytes[..n]).is_err(),
                "truncated to {n}"
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(matches!(
            decode::<Body>(GUID, &longer),
            Err(BlobError::Length { .. })
        ));
        assert_eq!(decode::<Body>("{other}", &bytes), Err(BlobError::Foreign));
        assert_eq!(
            decode::<Body>(GUID, b"not a state"),
            Err(BlobError::NotAState)
        );
    }

    #[test]
    fn a_huge_length_inside_a_valid_checksum_is_refused_without_allocating() {
        // A forged body claiming a vector of 2^61 elements, with a correct checksum.
        let mut body = Vec::new();
        body.extend_from_slice(&(1u64 << 61).to_le_bytes());
        let mut bytes = Vec::new();
        bytes.extend_from_slice(MAGIC);
        bytes.extend_from_slice(&FORMAT.to_le_bytes());
        bytes.extend_from_slice(&(GUID.len() as u32).to_le_bytes());
        bytes.extend_from_slice(GUID.as_bytes());
        bytes.extend_from_slice(&(body.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&body);
        let sum = fnv1a(&bytes);
        bytes.extend_from_slice(&sum.to_le_bytes());
        assert!(matches!(
            decode::<Vec<f64>>(GUID, &bytes),
            Err(BlobError::Body(_))
        ));
    }
}
