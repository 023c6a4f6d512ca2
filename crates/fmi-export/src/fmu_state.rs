//! FMU states and their serialized form (spec 2.1.8, "Getting and Setting the Complete FMU
//! State").
//!
//! An FMU state is a boxed [`SavedState`]: a clone of the model and the layer's own state
//! (FSM state, clock with its compensation term and step count, experiment, terminate flag).
//! The instance that made it keeps it in its [`crate::saved_states::SavedStates`], which is
//! what makes a pointer of another instance or FMU, or a freed one, refused, not misread.
//!
//! Serialized form (all integers little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `FMI2RsSt` |
//! | 4 | format version, u32 ([`FORMAT_VERSION`]) |
//! | 4 | GUID length n, u32 |
//! | n | GUID, UTF-8 |
//! | 8 | payload length m, u64 |
//! | 8 | FNV-1a 64 checksum of the payload, u64 |
//! | m | payload: bincode 1.3 (fixed-width integers, little-endian) of (layer state, model) |
//!
//! Deserialization refuses, with a message, a wrong magic or version, another GUID, a buffer
//! shorter than the header says (truncated), a checksum mismatch (corrupted) and a payload
//! that does not decode. Bytes after the payload are ignored (an importer may pass a larger
//! buffer than fmi2SerializedFMUstateSize said).

use bincode::Options;
use fmu_model::FmuModel;

use crate::fsm::State;
use crate::instance::LayerState;

/// Magic of a serialized FMU state.
pub const MAGIC: [u8; 8] = *b"FMI2RsSt";

/// Version of the serialized format; a change of the layout or of the layer state gives a
/// new one.
pub const FORMAT_VERSION: u32 = 1;

/// Why a state does not serialize, or a serialized one is refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StateError {
    #[error("the model state does not serialize: {0}")]
    Serialize(String),
    #[error("the payload does not decode as a {model} state: {reason}")]
    Decode { model: &'static str, reason: String },
    #[error(
        "the buffer has {given} bytes, the serialized state needs {needed} (see \
         fmi2SerializedFMUstateSize)"
    )]
    BufferTooSmall { given: usize, needed: usize },
    #[error("the serialized state is truncated: {len} bytes, too short for its {part}")]
    Truncated { len: usize, part: &'static str },
    #[error("not a serialized state of this FMU layer (magic {found:02x?}, expected {MAGIC:02x?})")]
    Magic { found: Vec<u8> },
    #[error("serialized state format version {0}, this FMU reads version {FORMAT_VERSION}")]
    Version(u32),
    #[error(
        "the serialized state belongs to the FMU with GUID {stored:?}, not to this one ({ours:?})"
    )]
    OtherFmu { stored: String, ours: String },
    #[error("the {0} of the serialized state is too large")]
    TooLarge(&'static str),
    #[error("the serialized state is corrupted (payload checksum mismatch)")]
    Corrupted,
    #[error("the serialized state is in state {0}, which can not be restored")]
    NotRestorable(&'static str),
}

/// An FMU state (what an `fmi2FMUstate` points to).
#[derive(Clone)]
pub struct SavedState<M> {
    pub model: M,
    pub layer: LayerState,
}

/// FNV-1a, 64 bits (Fowler, Noll, Vo): the checksum of serialized payloads.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    bytes.iter().fold(OFFSET_BASIS, |hash, &b| (hash ^ u64::from(b)).wrapping_mul(PRIME))
}

fn options() -> impl Options {
    bincode::DefaultOptions::new().with_fixint_encoding().with_little_endian()
}

/// The payload of a state: bincode of (layer state, model).
pub fn encode_payload<M: FmuModel>(layer: &LayerState, model: &M) -> Result<Vec<u8>, StateError> {
    options().serialize(&(layer, model)).map_err(|e| StateError::Serialize(e.to_string()))
}

/// The state of a payload; allocations are limited by the payload's size.
pub fn decode_payload<M: FmuModel>(payload: &[u8]) -> Result<(LayerState, M), StateError> {
    options().with_limit(payload.len() as u64).deserialize(payload).map_err(|e| {
        StateError::Decode { model: std::any::type_name::<M>(), reason: e.to_string() }
    })
}

const VERSION_LEN: usize = 4;
const GUID_LEN_LEN: usize = 4;
const PAYLOAD_LEN_LEN: usize = 8;
const CHECKSUM_LEN: usize = 8;

/// The size of the header for `guid`.
pub fn header_len(guid: &str) -> usize {
    MAGIC.len() + VERSION_LEN + GUID_LEN_LEN + guid.len() + PAYLOAD_LEN_LEN + CHECKSUM_LEN
}

/// The serialized size of a state with `payload_len` bytes of payload.
pub fn framed_len(guid: &str, payload_len: usize) -> usize {
    header_len(guid) + payload_len
}

/// Writes header and payload to the start of `out` (at least [`framed_len`] bytes).
pub fn frame_into(guid: &str, payload: &[u8], out: &mut [u8]) -> Result<(), StateError> {
    let needed = framed_len(guid, payload.len());
    if out.len() < needed {
        return Err(StateError::BufferTooSmall { given: out.len(), needed });
    }
    let guid_len = u32::try_from(guid.len()).map_err(|_| StateError::TooLarge("GUID"))?;
    let mut at = 0;
    let mut put = |bytes: &[u8]| {
        out[at..at + bytes.len()].copy_from_slice(bytes);
        at += bytes.len();
    };
    put(&MAGIC);
    put(&FORMAT_VERSION.to_le_bytes());
    put(&guid_len.to_le_bytes());
    put(guid.as_bytes());
    put(&(payload.len() as u64).to_le_bytes());
    put(&fnv1a(payload).to_le_bytes());
    put(payload);
    Ok(())
}

/// The framed bytes of a state of the FMU with `guid`: what fmi2SerializeFMUstate writes.
pub fn serialize<M: FmuModel>(guid: &str, state: &SavedState<M>) -> Result<Vec<u8>, StateError> {
    Ok(frame(guid, &encode_payload(&state.layer, &state.model)?))
}

/// The state in framed bytes of the FMU with `guid`, if it can be restored: what
/// fmi2DeSerializeFMUstate accepts (a fatal state or a step in progress cannot be).
pub fn deserialize<M: FmuModel>(bytes: &[u8], guid: &str) -> Result<SavedState<M>, StateError> {
    let (layer, model) = decode_payload::<M>(unframe(bytes, guid)?)?;
    match layer.state {
        State::Fatal | State::StepInProgress => Err(StateError::NotRestorable(layer.state.name())),
        _ => Ok(SavedState { model, layer }),
    }
}

/// A header and payload in a vector (for tests and tools).
pub fn frame(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = vec![0; framed_len(guid, payload.len())];
    frame_into(guid, payload, &mut out).expect("sized to fit");
    out
}

/// Reads `bytes` as a serialized state of the FMU with `guid`; the payload, or why not.
pub fn unframe<'a>(bytes: &'a [u8], guid: &str) -> Result<&'a [u8], StateError> {
    let mut rest = bytes;
    let mut take = |n: usize, part: &'static str| -> Result<&'a [u8], StateError> {
        if rest.len() < n {
            return Err(StateError::Truncated { len: bytes.len(), part });
        }
        let (head, tail) = rest.split_at(n);
        rest = tail;
        Ok(head)
    };
    let magic = take(MAGIC.len(), "magic")?;
    if magic != MAGIC {
        return Err(StateError::Magic { found: magic.to_vec() });
    }
    let version = u32::from_le_bytes(take(VERSION_LEN, "version")?.try_into().expect("4 bytes"));
    if version != FORMAT_VERSION {
        return Err(StateError::Version(version));
    }
    let guid_len =
        u32::from_le_bytes(take(GUID_LEN_LEN, "GUID length")?.try_into().expect("4 bytes"));
    let stored_guid = take(guid_len as usize, "GUID")?;
    if stored_guid != guid.as_bytes() {
        return Err(StateError::OtherFmu {
            stored: String::from_utf8_lossy(stored_guid).into_owned(),
            ours: guid.to_string(),
        });
    }
    let payload_len =
        u64::from_le_bytes(take(PAYLOAD_LEN_LEN, "payload length")?.try_into().expect("8 bytes"));
    let checksum = u64::from_le_bytes(take(CHECKSUM_LEN, "checksum")?.try_into().expect("8 bytes"));
    let payload_len =
        usize::try_from(payload_len).map_err(|_| StateError::TooLarge("payload length"))?;
    let payload = take(payload_len, "payload")?;
    if fnv1a(payload) != checksum {
        return Err(StateError::Corrupted);
    }
    Ok(payload)
}

#[cfg(test)]
mod tests {
    use super::*;

    const GUID: &str = "{01234567-89ab-5cde-8f01-23456789abcd}";

    #[test]
    fn round_trip() {
        let payload = b"some payload bytes";
        let framed = frame(GUID, payload);
        assert_eq!(framed.len(), header_len(GUID) + payload.len());
        assert_eq!(&framed[..8], b"FMI2RsSt");
        assert_eq!(unframe(&framed, GUID).unwrap(), payload);
    }

    #[test]
    fn trailing_bytes_are_ignored() {
        let mut framed = frame(GUID, b"abc");
        framed.extend_from_slice(&[0xAA; 16]);
        assert_eq!(unframe(&framed, GUID).unwrap(), b"abc");
    }

    #[test]
    fn every_truncation_is_refused() {
        let framed = frame(GUID, b"0123456789");
        for len in 0..framed.len() {
            let err = unframe(&framed[..len], GUID).unwrap_err().to_string();
            assert!(err.contains("truncated"), "length {len}: {err}");
        }
    }

    #[test]
    fn other_guid_is_refused() {
        let framed = frame(GUID, b"abc");
        let other = "{11111111-89ab-5cde-8f01-23456789abcd}";
        let err = unframe(&framed, other).unwrap_err().to_string();
        assert!(err.contains("belongs to the FMU with GUID"), "{err}");
    }

    #[test]
    fn wrong_magic_and_version_are_refused() {
        let mut framed = frame(GUID, b"abc");
        framed[0] ^= 0xff;
        assert!(unframe(&framed, GUID).unwrap_err().to_string().contains("magic"));
        let mut framed = frame(GUID, b"abc");
        framed[8] = 99;
        assert!(unframe(&framed, GUID).unwrap_err().to_string().contains("version 99"));
    }

    #[test]
    fn corrupted_payload_is_refused() {
        let mut framed = frame(GUID, b"payload");
        let last = framed.len() - 1;
        framed[last] ^= 0x01;
        assert!(unframe(&framed, GUID).unwrap_err().to_string().contains("corrupted"));
    }

    #[test]
    fn small_buffer_is_refused() {
        let mut out = vec![0; framed_len(GUID, 3) - 1];
        assert!(frame_into(GUID, b"abc", &mut out).is_err());
    }

    #[test]
    fn fnv1a_reference_values() {
        // Published FNV-1a 64 test vectors (the empty string and "a").
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
    }
}
