//! Mutation fuzzing of `fmi2DeSerializeFMUstate` for any model of this layer: take a real
//! serialized state, damage it, and require that damage without a recomputed checksum is
//! always refused, and that a forged blob (damaged, then resealed) is refused or, when the
//! model accepts it, can be restored and stepped without a panic, an abort or a hang.

use std::time::{Duration, Instant};

use crate::instance::Instance;
use crate::model::Fmi2Model;
use crate::state_blob::fnv1a;
use crate::status::Status;

/// What a fuzzing run did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FuzzReport {
    /// Damaged blobs tried.
    pub cases: u64,
    /// Forged blobs (checksum recomputed) the model accepted and was then stepped from.
    pub forged_accepted: u64,
    /// Steps taken from accepted forged states.
    pub steps: u64,
}

/// A finding: damage that was not refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("case {case}: {what}")]
pub struct FuzzFinding {
    /// The case number.
    pub case: u64,
    /// What happened.
    pub what: String,
}

/// xorshift64*: a small deterministic generator for the mutations.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Recomputes a blob's checksum after it was changed (a forged state).
pub fn reseal(bytes: &mut [u8]) {
    if bytes.len() < 8 {
        return;
    }
    let n = bytes.len() - 8;
    let sum = fnv1a(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
}

fn damage(rng: &mut Rng, bytes: &[u8]) -> Vec<u8> {
    let mut b = bytes.to_vec();
    match rng.below(4) {
        // One to eight bytes replaced.
        0 | 1 => {
            for _ in 0..1 + rng.below(8) {
                let i = rng.below(b.len());
                let mut v = (rng.next() & 0xff) as u8;
                if v == b[i] {
                    v ^= 0x01;
                }
                b[i] = v;
            }
        }
        // One bit flipped.
        2 => {
            let i = rng.below(b.len());
            b[i] ^= 1 << rng.below(8);
        }
        // Truncated.
        _ => b.truncate(rng.below(b.len())),
    }
    b
}

/// Fuzzes `inst`'s deserializer from the blob `bytes` (a state of `inst` itself) for
/// `budget`, stepping accepted forged states `h` seconds at a time; `inst` ends in the
/// state `bytes` holds.
pub fn fuzz_deserialize<M: Fmi2Model>(
    inst: &mut Instance<M>,
    bytes: &[u8],
    h: f64,
    budget: Duration,
    seed: u64,
) -> Result<FuzzReport, FuzzFinding> {
    let mut rng = Rng(seed | 1);
    let mut report = FuzzReport::default();
    let started = Instant::now();
    let pristine = inst.deserialize_state(bytes).map_err(|_| FuzzFinding {
        case: 0,
        what: "the intact blob is refused".into(),
    })?;
    while started.elapsed() < budget {
        report.cases += 1;
        let case = report.cases;
        let damaged = damage(&mut rng, bytes);
        if damaged != bytes && inst.deserialize_state(&damaged).is_ok() {
            return Err(FuzzFinding {
                case,
                what: "a damaged blob with its old checksum was accepted".into(),
            });
        }
        let mut forged = damaged;
        reseal(&mut forged);
        if let Ok(state) = inst.deserialize_state(&forged) {
            report.forged_accepted += 1;
            if inst.set_fmu_state(&state) == Status::Ok {
                for _ in 0..3 {
                    let t = inst.time();
                    report.steps += 1;
                    if inst.do_step(t, h) != Status::Ok {
                        break;
                    }
                }
            }
        }
        if inst.set_fmu_state(&pristine) != Status::Ok {
            return Err(FuzzFinding {
                case,
                what: "the intact state cannot be restored after a case".into(),
            });
        }
    }
    Ok(report)
}
