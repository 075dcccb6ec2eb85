//! What identifies a run: digests of the system and of the run's scenario, the run id made
//! of them, and the per-run seed made of the campaign seed and the run's place in it.

use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use super::CampaignError;
use crate::ssp;

/// Lower-case hex of a SHA-256 digest.
fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// SHA-256 of `parts`, each prefixed by its length (so that ("ab", "c") ≠ ("a", "bc")).
pub fn digest(parts: &[&[u8]]) -> String {
    let mut h = Sha256::new();
    for p in parts {
        h.update((p.len() as u64).to_le_bytes());
        h.update(p);
    }
    hex(&h.finalize())
}

fn read(path: &Path) -> Result<Vec<u8>, CampaignError> {
    std::fs::read(path).map_err(|e| CampaignError::Read {
        path: path.to_owned(),
        message: e.to_string(),
    })
}

/// The digest of a system as it will run: an `.ssp` archive's bytes (its FMUs are inside),
/// or an `.ssd` file with the bytes of every FMU its components resolve to (beside it or in
/// `search`).
pub fn system_digest(system: &Path, search: &[PathBuf]) -> Result<String, CampaignError> {
    let is_archive = system
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ssp"));
    if is_archive {
        return Ok(digest(&[&read(system)?]));
    }
    let (files, structure) = ssp::read_system(system).map_err(|e| CampaignError::Invalid {
        path: system.to_owned(),
        message: e.to_string(),
    })?;
    let mut parts = vec![read(system)?];
    for c in &structure.system.components {
        let fmu = files
            .resolve(&c.source, search)
            .ok_or_else(|| CampaignError::Invalid {
                path: system.to_owned(),
                message: format!("component {}: FMU \"{}\" not found", c.name, c.source),
            })?;
        parts.push(c.name.as_bytes().to_vec());
        parts.push(read(&fmu)?);
    }
    let refs: Vec<&[u8]> = parts.iter().map(Vec::as_slice).collect();
    Ok(digest(&refs))
}

/// A run's id: the first 16 hex digits of the digest of the cosim version, the system's
/// digest and the run's scenario as rendered (its parameters and seed are in it).
pub fn run_id(system_digest: &str, scenario_text: &str) -> String {
    let d = digest(&[
        env!("CARGO_PKG_VERSION").as_bytes(),
        system_digest.as_bytes(),
        scenario_text.as_bytes(),
    ]);
    d[..16].to_owned()
}

/// A run's seed, within 0..2^31 (an FMI Integer that is never negative): a digest of the
/// campaign seed and the run's place (scenario, grid point, sample, replicate), so it does
/// not depend on where or in which order the run is made.
pub fn run_seed(campaign_seed: u64, place: &str) -> u64 {
    let d = digest(&[&campaign_seed.to_le_bytes(), place.as_bytes()]);
    u64::from_str_radix(&d[..8], 16).unwrap_or(0) & 0x7fff_ffff
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_and_seeds_are_stable_and_separate_their_parts() {
        assert_ne!(digest(&[b"ab", b"c"]), digest(&[b"a", b"bc"]));
        assert_eq!(run_seed(1, "x"), run_seed(1, "x"));
        assert_ne!(run_seed(1, "x"), run_seed(2, "x"));
        assert!(run_seed(9, "y") < 1 << 31);
        assert_eq!(run_id("s", "t").len(), 16);
        // SHA-256 of the empty message with an 8-byte zero length prefix, fixed here so
        // that a change of hashing shows as a test failure, not as silently new run ids.
        assert_eq!(
            digest(&[b""]),
            "af5570f5a1810b7af78caf4bc70a660f0df51e42baf91d4de5b2328de0e83dfc"
        );
    }
}
